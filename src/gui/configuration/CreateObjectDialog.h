#pragma once

#include <QDialog>
#include <QStringList>

class QLineEdit;
class QTreeWidget;

// "Create object" (§2.3.1): the instantiable classes the factory knows that
// derive from one of `bases`, grouped by what the objects are
// (ObjectGroups: factor graphs, data sources, trainers, ...), and a name.
class CreateObjectDialog : public QDialog {
    Q_OBJECT
public:
    // `excluded`: classes (and their subclasses) not offered here.
    CreateObjectDialog(const QStringList& bases, const QStringList& excluded, QWidget* parent = nullptr);

    QString chosenType() const;
    QString chosenName() const;
    // Selects a type (tests; scripted screenshots).
    bool selectType(const QString& type);
    void setName(const QString& name);
    QTreeWidget* classList() const { return list_; }

    // The types such a dialog offers, sorted.
    static QStringList offeredTypes(const QStringList& bases, const QStringList& excluded);

private:
    void suggestName();
    QTreeWidget* list_;
    QLineEdit* name_;
    bool nameEdited_ = false;
};
