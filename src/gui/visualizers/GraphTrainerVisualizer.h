#pragma once

#include "gui/commands/TrainingCommand.h"
#include "gui/jobs/JobRunner.h"
#include "gui/views/BasicSerializableVisualizer.h"
#include "gui/views/ErrorLine.h"
#include "trainers/GraphTrainer.h"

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
// Training is a job (JobRunner) on a copy of the setup (ids kept): the
// copy's trainer trains one round per step on the worker, and after each
// round — on the GUI thread, while the worker is idle — the trained factor
// tables and the trainers' parameters (steps done, log-likelihood history,
// learning-rate state, ...) are copied back into the setup, which then
// notifies its views as usual. Meanwhile the graph and the trainer are
// busy. Stop sets the cancel flag the trainer checks between data points:
// the round in progress stops before any update. An FWError from a round
// is shown here and in the status bar; the rounds already done stay. The
// whole run is one undo step (TrainingCommand).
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
    QString lastError() const { return errorLabel_->message(); }
    QString shownLogLikelihood() const;
    QSpinBox* stepsBox() const { return steps_; }
    LogLikelihoodPlotVisualizer* plot() const { return plot_; }

signals:
    void trainingFinished(bool ok, const QString& message);

private:
    // GUI thread, after each round: counts it and copies it back.
    void roundDelivered(const GraphTrainer::RoundReport& report);
    void finish(bool ok, const QString& message);
    void copyBack();
    void showError(const QString& message);
    void updateControls();
    GraphTrainer* trainer() const;
    QString roundsText(int rounds) const;  // "1 round", "5 rounds"
    QString totalText() const;             // the trainer's rounds over all runs

    QLabel* title_;
    QPushButton* startButton_;
    QPushButton* stopButton_;
    QSpinBox* steps_;
    QPushButton* trainN_;
    QProgressBar* progress_;
    QLabel* lastLL_;
    QLabel* state_;
    ErrorLine* errorLabel_;
    LogLikelihoodPlotVisualizer* plot_;

    JobRunner* jobs_;
    std::shared_ptr<FWRoot> copy_;  // the worker's setup
    TrainedState before_;           // for the run's undo step
    GraphTrainer* copyTrainer_ = nullptr;
    bool running_ = false;
    bool stopRequested_ = false;
    bool roundStopped_ = false;  // the last round was cut short by Stop
    int roundsAsked_ = 0;        // 0: continuous
    int roundsDone_ = 0;
    qint64 trainerId_ = 0;
    double lastLogLikelihood_ = 0;
    bool haveLogLikelihood_ = false;
};
