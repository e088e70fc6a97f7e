#include "gui/properties/PropertiesWindow.h"

#include "factorgraph/VariableNode.h"
#include "framework/FWPropertiesModel.h"
#include "gui/app/EditorContext.h"
#include "gui/properties/PropertyDelegate.h"
#include "gui/commands/PropertyChangeCommand.h"
#include "gui/commands/RenameCommand.h"
#include "gui/commands/ResizeVariableCommand.h"

#include <QHeaderView>
#include <QTreeView>
#include <QVBoxLayout>

PropertiesWindow::PropertiesWindow(EditorContext* context, bool followsSelection, QWidget* parent)
    : QWidget(parent), context_(context), model_(new FWPropertiesModel(this)), view_(new QTreeView(this)) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(view_);
    view_->setModel(model_);
    view_->setItemDelegate(new PropertyDelegate(view_));
    view_->setAlternatingRowColors(true);
    view_->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::SelectedClicked |
                           QAbstractItemView::EditKeyPressed);
    view_->header()->setSectionResizeMode(QHeaderView::Interactive);
    view_->setColumnWidth(0, 170);
    model_->setEditHandler([this](FWSerializable* object, const QString& section, const QString& parameter,
                                  const QVariant& value, QString* error) {
        return edit(object, section, parameter, value, error);
    });
    connect(model_, &QAbstractItemModel::modelReset, this, &PropertiesWindow::showAll);
    if (followsSelection) {
        connect(context_, &EditorContext::selectionChanged, this, &PropertiesWindow::setSerializable);
        connect(context_, &EditorContext::setupReplaced, this, [this] { setSerializable(nullptr); });
    }
}

void PropertiesWindow::setSerializable(FWSerializable* object) {
    model_->setSerializable(object);
    showAll();
}

void PropertiesWindow::showAll() {
    view_->expandAll();
    // Every parameter's name in full (the user may still drag the column).
    view_->resizeColumnToContents(0);
}

bool PropertiesWindow::edit(FWSerializable* object, const QString& section, const QString& parameter,
                            const QVariant& value, QString* error) {
    QUndoCommand* command = nullptr;
    if (section == QLatin1String(FWPropertiesModel::objectSection) && parameter == QLatin1String("name"))
        command = new RenameCommand(context_, object->id(), value.toString());
    else if (dynamic_cast<VariableNode*>(object) && section == QLatin1String("VariableNode") &&
             parameter == QLatin1String("states"))
        command = new ResizeVariableCommand(context_, object->id(), value.toInt());
    else
        command = new PropertyChangeCommand(context_, object->id(), section, parameter, value);
    if (context_->push(command)) return true;
    if (error) *error = QStringLiteral("refused (see the status bar)");
    return false;
}
