#pragma once

#include "gui/commands/TrainingCommand.h"
#include "gui/views/BasicSerializableVisualizer.h"
#include "trainers/GraphTrainer.h"

#include <QFutureWatcher>

#include <atomic>
#include <memory>

class FWRoot;
class LogLikelihoodPlotVisualizer;
class QLabel;
class QProgressBar;
class QPushButton;
class QSpinBox;

// The GraphTrainer dock (§2.3.2, Fig. 2.5): Start (continuous training),
// Stop, "N steps" and Train N, a progress bar, the last round's
// log-likelihood and the log-likelihood plot.
//
// Training runs on a worker thread and never touches a model object the
// GUI thread sees: at the start the whole setup is copied (its XML and
// .data forms, ids kept), the copy's trainer trains one round at a time on
// the worker, and after each round — on the GUI thread, while the worker is
// idle — the trained factor tables and the trainers' parameters (steps
// done, log-likelihood history, learning-rate state, ...) are copied back
// into the setup, which then notifies its views as usual. Meanwhile the
// graph and the trainer are busy in the EditorContext, so structural edits
// of them are refused (as during inference). Stop sets the cancel flag the
// trainer checks between data points: the round in progress stops before
// any update. An FWError from a round is shown here and in the status bar;
// the rounds already done stay.
class GraphTrainerVisualizer : public BasicSerializableVisualizer {
    Q_OBJECT
public:
    GraphTrainerVisualizer(GraphTrainer* trainer, EditorContext* context, QWidget* parentWidget);
    ~GraphTrainerVisualizer() override;

    void serializableChanged(FWSerializable* serializable) override;

    // rounds <= 0: continuous until stop(). False (with the error shown)
    // when training cannot start.
    bool start(int rounds);
    bool startContinuous() { return start(0); }
    bool trainSteps();  // the spin box's N
    void stop();
    bool isRunning() const { return running_; }
    // Processes events until idle or timeoutMs passed (tests, --screenshot).
    bool waitUntilIdle(int timeoutMs = 60000);

    int roundsThisRun() const { return roundsDone_; }
    QString lastError() const { return error_; }
    QString shownLogLikelihood() const;
    QSpinBox* stepsBox() const { return steps_; }
    LogLikelihoodPlotVisualizer* plot() const { return plot_; }

signals:
    void trainingFinished(bool ok, const QString& message);

private:
    struct Outcome {
        GraphTrainer::RoundReport report;
        QString error;
    };
    void runNextRound();
    void roundFinished();
    void finish(bool ok, const QString& message);
    void copyBack();
    void showError(const QString& message);
    void updateControls();
    void releaseBusy();
    GraphTrainer* trainer() const;

    QLabel* title_;
    QPushButton* startButton_;
    QPushButton* stopButton_;
    QSpinBox* steps_;
    QPushButton* trainN_;
    QProgressBar* progress_;
    QLabel* lastLL_;
    QLabel* state_;
    QLabel* errorLabel_;
    LogLikelihoodPlotVisualizer* plot_;

    QFutureWatcher<Outcome> watcher_;
    std::unique_ptr<FWRoot> copy_;
    TrainedState before_;  // for the run's undo step
    GraphTrainer* copyTrainer_ = nullptr;
    std::shared_ptr<std::atomic<bool>> cancel_;
    bool running_ = false;
    bool stopRequested_ = false;
    int roundsAsked_ = 0;  // 0: continuous
    int roundsDone_ = 0;
    qint64 trainerId_ = 0;
    qint64 graphId_ = 0;      // marked busy by this dock (0: not marked)
    bool markedTrainer_ = false;
    double lastLogLikelihood_ = 0;
    bool haveLogLikelihood_ = false;
    QString error_;
};
