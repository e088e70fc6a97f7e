#include "gui/dialogs/CreateTrainersDialog.h"

#include "factorgraph/FactorGraph.h"
#include "framework/FWRoot.h"
#include "framework/FWSerializableFactory.h"
#include "trainers/GraphTrainer.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QVBoxLayout>

CreateTrainersDialog::CreateTrainersDialog(FWRoot* root, FactorGraph* graph, const std::vector<qint64>& factorIds,
                                           QWidget* parent)
    : QDialog(parent), factorIds_(factorIds), type_(new QComboBox(this)), graphTrainer_(new QComboBox(this)),
      newName_(new QLineEdit(this)) {
    setWindowTitle(tr("Create trainers"));
    setObjectName(QStringLiteral("createTrainersDialog"));
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(new QLabel(tr("One trainer for each of these factors of '%1':").arg(graph ? graph->name() : QString()), this));
    auto* factors = new QListWidget(this);
    factors->setObjectName(QStringLiteral("factors"));
    for (qint64 id : factorIds_)
        if (FWSerializable* f = graph ? graph->findById(id) : nullptr) factors->addItem(f->name());
    factors->setSelectionMode(QAbstractItemView::NoSelection);
    layout->addWidget(factors, 1);

    auto* form = new QFormLayout;
    type_->setObjectName(QStringLiteral("trainerType"));
    type_->addItems(trainerTypes());
    // EM is the usual choice for graphs with hidden variables (§3.3).
    const int em = type_->findText(QStringLiteral("EMTrainer"));
    if (em >= 0) type_->setCurrentIndex(em);
    form->addRow(tr("Trainer type:"), type_);

    graphTrainer_->setObjectName(QStringLiteral("graphTrainer"));
    if (root)
        for (FWSerializable* o : root->findByType(QStringLiteral("GraphTrainer"))) {
            auto* t = static_cast<GraphTrainer*>(o);
            if (t->graph() == graph || !t->graph()) graphTrainer_->addItem(t->name(), t->id());
        }
    graphTrainer_->addItem(tr("New graph trainer"), qint64(0));
    form->addRow(tr("Graph trainer:"), graphTrainer_);
    newName_->setObjectName(QStringLiteral("graphTrainerName"));
    newName_->setText(graph ? tr("%1 trainer").arg(graph->name()) : tr("trainer"));
    form->addRow(tr("New graph trainer's name:"), newName_);
    layout->addLayout(form);
    auto updateName = [this] { newName_->setEnabled(graphTrainerId() == 0); };
    connect(graphTrainer_, QOverload<int>::of(&QComboBox::currentIndexChanged), this, updateName);
    updateName();

    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    buttons->button(QDialogButtonBox::Ok)->setObjectName(QStringLiteral("create"));
    buttons->button(QDialogButtonBox::Ok)->setText(tr("Create"));
    buttons->button(QDialogButtonBox::Ok)->setEnabled(type_->count() > 0 && !factorIds_.empty());
    layout->addWidget(buttons);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    resize(380, 360);
}

QStringList CreateTrainersDialog::trainerTypes() {
    QStringList types = FWSerializableFactory::instance().subclassesOf(QStringLiteral("AbstractTrainer"), true);
    types.removeAll(QStringLiteral("AbstractTrainer"));
    return types;
}

QString CreateTrainersDialog::trainerType() const { return type_->currentText(); }

qint64 CreateTrainersDialog::graphTrainerId() const { return graphTrainer_->currentData().toLongLong(); }

QString CreateTrainersDialog::newGraphTrainerName() const {
    const QString name = newName_->text().trimmed();
    return name.isEmpty() ? QStringLiteral("trainer") : name;
}
