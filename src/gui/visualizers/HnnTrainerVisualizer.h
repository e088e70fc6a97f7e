#pragma once

#include "gui/commands/HnnTrainingCommand.h"
#include "gui/jobs/JobRunner.h"
#include "gui/views/BasicSerializableVisualizer.h"
#include "gui/views/ErrorLine.h"

#include <memory>
#include <vector>

class FWRoot;
class HnnPenaltyChart;
class HnnTrainer;
class QLabel;
class QProgressBar;
class QPushButton;
class QSpinBox;
struct HnnLiveState;

// The HnnTrainer dock (§4.5, Figs. 4.8/4.9): Train runs N steps of the
// exploration controller (N from the spin box, at first the trainer's
// trainingSteps), Stop ends the run, a progress bar counts the steps, the
// chart shows the path penalties per goal distance at every evaluation, live,
// and a label the last evaluation's mean penalty.
//
// Training is a job (JobRunner) on a copy of the setup: trainHnnGraph
// compiles the copy's graph and trains the compiled network on the worker.
// The agent's moves are recorded every step and reach the world views
// (HnnLiveRun) with the job's progress, about 30 times a second. When the
// run has finished, the trained network is written into the setup's graph
// on the GUI thread (HnnGraphBinding::store), the trainer counts the steps,
// and both are one undo step (HnnTrainingCommand). Stop sets the flag the
// run polls between steps: a stopped run stores nothing. While it runs the
// trainer, its graph and its world are busy.
class HnnTrainerVisualizer : public BasicSerializableVisualizer {
    Q_OBJECT
public:
    HnnTrainerVisualizer(HnnTrainer* trainer, EditorContext* context, QWidget* parentWidget);
    ~HnnTrainerVisualizer() override;

    void serializableChanged(FWSerializable* serializable) override;

    // Trains the spin box's N steps; false (with the error shown) when
    // training cannot start.
    bool train();
    bool train(long steps);
    void stop();
    bool isRunning() const { return running_; }
    bool waitUntilIdle(int timeoutMs = 60000);
    bool runAndWait(int timeoutMs) override;

    QString lastError() const { return errorLabel_->message(); }
    QString lastMessage() const { return message_; }
    QString shownMeanPenalty() const;
    double lastMeanPenalty() const { return lastMean_; }
    QSpinBox* stepsBox() const { return steps_; }
    QProgressBar* progressBar() const { return progress_; }
    HnnPenaltyChart* chart() const { return chart_; }
    // Live agent updates that reached the world views during the last run.
    int agentUpdates() const { return agentUpdates_; }

signals:
    void trainingFinished(bool ok, const QString& message);

private:
    struct Evaluation {
        double step;  // of the trainer's count
        double mean;
        std::vector<double> groups;
    };
    void showProgress(int step);
    void drainEvaluations();
    void showHistory();
    void delivered(const std::shared_ptr<struct HnnRunOutcome>& outcome);
    void finish(bool ok, const QString& message);
    void showError(const QString& message);
    void updateControls();
    HnnTrainer* trainer() const;

    QLabel* title_;
    QPushButton* trainButton_;
    QPushButton* stopButton_;
    QSpinBox* steps_;
    QProgressBar* progress_;
    QLabel* meanPenalty_;
    QLabel* state_;
    ErrorLine* errorLabel_;
    HnnPenaltyChart* chart_;

    JobRunner* jobs_;
    std::shared_ptr<HnnLiveState> live_;  // shared with the worker
    HnnTrainingCommand::State before_;
    bool running_ = false;
    bool stopRequested_ = false;
    bool stored_ = false;
    long stepsAsked_ = 0;
    long stepsBefore_ = 0;  // the trainer's count when the run started
    double lastMean_ = 0;
    bool haveMean_ = false;
    int agentUpdates_ = 0;
    std::vector<Evaluation> history_;  // every evaluation of this dock's runs
    std::size_t historyShown_ = 0;
    QString message_;
};
