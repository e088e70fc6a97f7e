#include "gui/configuration/CreateObjectDialog.h"

#include "framework/FWSerializableFactory.h"
#include "gui/configuration/ObjectGroups.h"

#include <QDialogButtonBox>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QTreeWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <map>
#include <utility>
#include <vector>

CreateObjectDialog::CreateObjectDialog(const QStringList& bases, const QStringList& excluded, QWidget* parent)
    : QDialog(parent), list_(new QTreeWidget(this)), name_(new QLineEdit(this)) {
    setWindowTitle(tr("Create object"));
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(new QLabel(tr("Class (grouped by kind of object):"), this));
    list_->setHeaderHidden(true);
    layout->addWidget(list_);
    auto* form = new QFormLayout;
    form->addRow(tr("Name:"), name_);
    layout->addLayout(form);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    layout->addWidget(buttons);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);

    // Grouped by what the objects are (ObjectGroups), groups in their
    // fixed order; each class's tooltip shows its hierarchy.
    const FWSerializableFactory& factory = FWSerializableFactory::instance();
    const ObjectGroups& kinds = ObjectGroups::instance();
    std::map<std::pair<int, QString>, QStringList> grouped;
    for (const QString& type : offeredTypes(bases, excluded)) {
        const QString group = kinds.groupOf(type);
        grouped[{kinds.orderOf(group), group}] << type;
    }
    std::vector<QTreeWidgetItem*> groups;
    for (const auto& [key, types] : grouped) {
        auto* group = new QTreeWidgetItem(list_, {key.second});
        group->setFlags(Qt::ItemIsEnabled);
        QFont bold = group->font(0);
        bold.setBold(true);
        group->setFont(0, bold);
        groups.push_back(group);
        for (const QString& type : types) {
            auto* item = new QTreeWidgetItem(group, {type});
            item->setData(0, Qt::UserRole, type);
            QStringList chain = factory.hierarchyOf(type);
            std::reverse(chain.begin(), chain.end());
            item->setToolTip(0, chain.join(QStringLiteral(" \u2192 ")));
        }
    }
    list_->expandAll();
    connect(list_, &QTreeWidget::currentItemChanged, this, [this] { suggestName(); });
    connect(list_, &QTreeWidget::itemDoubleClicked, this, [this](QTreeWidgetItem* item) {
        if (!item->data(0, Qt::UserRole).toString().isEmpty()) accept();
    });
    connect(name_, &QLineEdit::textEdited, this, [this] { nameEdited_ = true; });
    for (QTreeWidgetItem* g : groups)
        if (g->childCount() > 0) {
            list_->setCurrentItem(g->child(0));
            break;
        }
    resize(360, 420);
}

QStringList CreateObjectDialog::offeredTypes(const QStringList& bases, const QStringList& excluded) {
    const FWSerializableFactory& factory = FWSerializableFactory::instance();
    QStringList types;
    for (const QString& base : bases)
        for (const QString& t : factory.subclassesOf(base, true)) {
            bool skip = types.contains(t);
            for (const QString& e : excluded) skip = skip || factory.isA(t, e);
            if (!skip) types << t;
        }
    types.sort();
    return types;
}

QString CreateObjectDialog::chosenType() const {
    QTreeWidgetItem* item = list_->currentItem();
    return item ? item->data(0, Qt::UserRole).toString() : QString();
}

QString CreateObjectDialog::chosenName() const { return name_->text().trimmed(); }

bool CreateObjectDialog::selectType(const QString& type) {
    const auto found = list_->findItems(type, Qt::MatchExactly | Qt::MatchRecursive);
    if (found.isEmpty()) return false;
    list_->setCurrentItem(found.first());
    return true;
}

void CreateObjectDialog::setName(const QString& name) {
    name_->setText(name);
    nameEdited_ = true;
}

void CreateObjectDialog::suggestName() {
    if (nameEdited_) return;
    const QString type = chosenType();
    name_->setText(type.isEmpty() ? QString() : type.left(1).toLower() + type.mid(1));
}
