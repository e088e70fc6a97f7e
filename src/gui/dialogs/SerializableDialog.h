#pragma once

#include <QDialog>
#include <QVariant>

class ChangeCoalescer;
class EditorContext;
class FWSerializable;
class QBoxLayout;
class QUndoCommand;

// The base of every object dialog (double-click). Subclasses add their
// widgets in addControls() and apply them in evaluateControls() when OK is
// pressed (Listing 2.4). Everything a dialog changes goes through undo
// commands, grouped into one undo step per OK.
class SerializableDialog : public QDialog {
    Q_OBJECT
public:
    SerializableDialog(FWSerializable* serializable, QWidget* parentWidget);
    ~SerializableDialog() override;

    FWSerializable* getSerializable() const { return serializable_; }
    EditorContext* context() const { return context_; }
    void setContext(EditorContext* context) { context_ = context; }

    // Builds the controls once (called before the dialog is shown).
    void setUpControls();

public slots:
    void accept() override;

protected:
    virtual void addControls(QBoxLayout* layout);
    // Returns false to keep the dialog open (after telling the user why).
    virtual bool evaluateControls();

    // Applies one parameter through an undoable PropertyChangeCommand (or
    // directly without an editor context). Shows refusals in a message box.
    bool applyParameter(const QString& section, const QString& parameter, const QVariant& value);
    // Runs a command on the editor's undo stack (or just redo() without one).
    bool run(QUndoCommand* command);

    void showEvent(QShowEvent* event) override;
    // Tells the user why a change was refused: a message box while the
    // dialog is on screen, the status bar always.
    void reportProblem(const QString& message);

private:
    FWSerializable* serializable_;
    EditorContext* context_ = nullptr;
    ChangeCoalescer* lifetime_;
    bool controlsReady_ = false;
};
