#include "gui/properties/PropertyDelegate.h"

#include "framework/FWPropertiesModel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLineEdit>
#include <QSpinBox>

#include <limits>

namespace {
QString typeOf(const QModelIndex& index) { return index.data(FWPropertiesModel::TypeNameRole).toString(); }
}  // namespace

void PropertyDelegate::initStyleOption(QStyleOptionViewItem* option, const QModelIndex& index) const {
    QStyledItemDelegate::initStyleOption(option, index);
    if (index.data(FWPropertiesModel::IsSectionRole).toBool()) option->font.setBold(true);
}

QWidget* PropertyDelegate::createEditor(QWidget* parent, const QStyleOptionViewItem& option,
                                        const QModelIndex& index) const {
    const QString type = typeOf(index);
    if (type == QLatin1String("int") || type == QLatin1String("int64")) {
        auto* box = new QSpinBox(parent);
        box->setRange(std::numeric_limits<int>::min(), std::numeric_limits<int>::max());
        return box;
    }
    if (type == QLatin1String("double")) {
        auto* box = new QDoubleSpinBox(parent);
        box->setRange(-1e300, 1e300);
        box->setDecimals(9);
        return box;
    }
    if (type == QLatin1String("bool")) return new QCheckBox(parent);
    if (type == QLatin1String("enum")) {
        auto* box = new QComboBox(parent);
        box->addItems(index.data(FWPropertiesModel::EnumNamesRole).toStringList());
        return box;
    }
    return QStyledItemDelegate::createEditor(parent, option, index);
}

void PropertyDelegate::setEditorData(QWidget* editor, const QModelIndex& index) const {
    const QVariant value = index.data(Qt::EditRole);
    if (auto* box = qobject_cast<QSpinBox*>(editor))
        box->setValue(value.toInt());
    else if (auto* dbox = qobject_cast<QDoubleSpinBox*>(editor))
        dbox->setValue(value.toDouble());
    else if (auto* check = qobject_cast<QCheckBox*>(editor))
        check->setChecked(value.toBool());
    else if (auto* combo = qobject_cast<QComboBox*>(editor))
        combo->setCurrentText(value.toString());
    else
        QStyledItemDelegate::setEditorData(editor, index);
}

void PropertyDelegate::setModelData(QWidget* editor, QAbstractItemModel* model, const QModelIndex& index) const {
    if (auto* box = qobject_cast<QSpinBox*>(editor)) {
        box->interpretText();
        model->setData(index, box->value());
    } else if (auto* dbox = qobject_cast<QDoubleSpinBox*>(editor)) {
        dbox->interpretText();
        model->setData(index, dbox->value());
    } else if (auto* check = qobject_cast<QCheckBox*>(editor)) {
        model->setData(index, check->isChecked());
    } else if (auto* combo = qobject_cast<QComboBox*>(editor)) {
        model->setData(index, combo->currentText());
    } else {
        QStyledItemDelegate::setModelData(editor, model, index);
    }
}
