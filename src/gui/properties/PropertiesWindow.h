#pragma once

#include <QWidget>

class EditorContext;
class FWPropertiesModel;
class FWSerializable;
class QTreeView;

// The properties window (Fig. 2.4): the selected object's parameters, one
// bold section per class of its hierarchy, editable in place. Every edit
// becomes an undo command (FWPropertiesModel::setEditHandler): renames a
// RenameCommand, a variable's state count a ResizeVariableCommand (which
// restores the factors exactly), anything else a PropertyChangeCommand.
class PropertiesWindow : public QWidget {
    Q_OBJECT
public:
    // follows = true: shows whatever the context selects.
    PropertiesWindow(EditorContext* context, bool followsSelection, QWidget* parent = nullptr);

    void setSerializable(FWSerializable* object);
    FWPropertiesModel* model() const { return model_; }
    QTreeView* view() const { return view_; }

private:
    bool edit(FWSerializable* object, const QString& section, const QString& parameter, const QVariant& value,
              QString* error);

    EditorContext* context_;
    FWPropertiesModel* model_;
    // Expands every section and widens the name column to the longest name.
    void showAll();

    QTreeView* view_;
};
