#pragma once

#include "framework/FWRoot.h"

#include <QObject>
#include <QSet>
#include <QString>

#include <memory>

class FactorGraph;
class FWError;
class InferenceResults;
class QUndoCommand;
class QUndoStack;

// What every part of the editor shares: the current setup, its undo stack,
// the latest inference results, the selection and the set of objects a
// worker thread is using. Views talk to each other through its signals, so
// that no view needs to know another.
class EditorContext : public QObject {
    Q_OBJECT
public:
    explicit EditorContext(QObject* parent = nullptr);
    ~EditorContext() override;

    FWRoot* root() const { return root_.get(); }
    // Installs a new setup; the undo history and results of the old one go.
    void replaceRoot(std::unique_ptr<FWRoot> root);
    FWSerializable* findById(qint64 id) const;

    QUndoStack* undoStack() const { return undoStack_; }
    InferenceResults* results() const { return results_; }

    // Runs the command (QUndoStack::push calls redo) and keeps it for undo;
    // refused (false, status message) while a job uses an object it changes.
    // A command whose redo throws FWError is dropped; the message goes to
    // the status bar and false is returned.
    bool push(QUndoCommand* command);
    // Why the last refused command was refused.
    QString lastRefusal() const { return lastRefusal_; }

    FWSerializable* selected() const;
    void select(FWSerializable* object);

    /// @name Objects in use by a worker thread
    /// @{
    void setBusy(qint64 id, bool busy);
    // True when `object` or one of its ancestors is in use.
    bool isBusy(const FWSerializable* object) const;
    // Emits a status message and returns true when `object` may not change now.
    bool refuseIfBusy(const FWSerializable* object, const QString& what);
    // Undo and redo under the busy rule, the one place it is enforced for
    // them: refused (with a status message, returning false) while a job
    // uses an object the command changes, or, for a command that does not
    // say what it changes, while any job runs.
    bool undo();
    bool redo();
    /// @}

    // The graph the canvas edits (nullptr when the setup has none).
    FactorGraph* canvasGraph() const;
    void setCanvasGraph(FactorGraph* graph);

    void showStatus(const QString& message) { emit statusMessage(message); }
    // An error as the editor shows it: an object of this setup named by its
    // name (with its id only when another object has the same name), not by
    // id and class.
    QString errorText(const FWError& error) const;

    /// @name Requests other parts of the window carry out
    /// @{
    void requestDialog(FWSerializable* object) { emit dialogRequested(object); }
    void requestVisualizer(FWSerializable* object, const QString& kind) { emit visualizerRequested(object, kind); }
    void requestChildren(FWSerializable* object) { emit childrenRequested(object); }
    void requestInference(FactorGraph* graph) { emit inferenceRequested(graph); }
    /// @}

signals:
    void setupReplaced();
    // After every push, undo and redo: views bring themselves up to date.
    void modelEdited();
    void selectionChanged(FWSerializable* object);
    void canvasGraphChanged(FactorGraph* graph);
    void statusMessage(const QString& message);
    void busyChanged();
    void dialogRequested(FWSerializable* object);
    void visualizerRequested(FWSerializable* object, const QString& kind);
    void childrenRequested(FWSerializable* object);
    void inferenceRequested(FactorGraph* graph);

private:
    std::unique_ptr<FWRoot> root_;
    QUndoStack* undoStack_;
    InferenceResults* results_;
    qint64 selectedId_ = 0;
    qint64 canvasGraphId_ = 0;
    bool stepHistory(bool back);

    QSet<qint64> busy_;
    QString lastRefusal_;
};
