#include "gui/visualizers/HnnTrainerVisualizer.h"

#include "control/hnn/HnnGraphTraining.h"
#include "datasources/worlds/NavigationWorld.h"
#include "factorgraph/FactorGraph.h"
#include "factorgraph/hnn/HnnGraphBinding.h"
#include "framework/FWError.h"
#include "framework/FWRoot.h"
#include "gui/app/EditorContext.h"
#include "gui/views/ViewRegistry.h"
#include "gui/visualizers/HnnLiveRun.h"
#include "gui/visualizers/HnnPenaltyChart.h"
#include "gui/visualizers/HnnSoftRegionsVisualizer.h"
#include "trainers/hnn/HnnTrainer.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>

#include <cmath>
#include <mutex>

// Both views of an HnnTrainer are registered here, so that the dock comes
// first (the default when a trainer's view is opened).
REGISTER_VISUALIZER(HnnTrainer, HnnTrainerVisualizer, "trainer", "HNN training (Train / Stop, path penalties)")
REGISTER_VISUALIZER(HnnTrainer, HnnSoftRegionsVisualizer, "regions", "Soft regions of the HNN's states (Fig. 4.6)")

// What the worker shares with the dock while it trains.
struct HnnLiveState {
    HnnAgentRecorder agent;
    std::mutex lock;
    struct Evaluation {
        long step;
        double mean;
        std::vector<double> groups;
    };
    std::vector<Evaluation> evaluations;  // not yet shown
};

// What the worker hands back.
struct HnnRunOutcome {
    explicit HnnRunOutcome(HnnGraphTraining t) : training(std::move(t)) {}
    HnnGraphTraining training;
};

namespace {
// The interval of the live drawing: about 30 updates a second.
constexpr int liveIntervalMs = 33;
}  // namespace

HnnTrainerVisualizer::HnnTrainerVisualizer(HnnTrainer* trainer, EditorContext* context, QWidget* parentWidget)
    : BasicSerializableVisualizer(trainer, parentWidget), title_(new QLabel), trainButton_(new QPushButton(tr("Train"))),
      stopButton_(new QPushButton(tr("Stop"))), steps_(new QSpinBox), progress_(new QProgressBar),
      meanPenalty_(new QLabel), state_(new QLabel), errorLabel_(new ErrorLine(QStringLiteral("hnnTrainingError"))),
      chart_(new HnnPenaltyChart(tr("Path penalty by goal distance"), this)), jobs_(new JobRunner(context, this)) {
    // Status lines wrap rather than widen the dock as their text changes.
    meanPenalty_->setWordWrap(true);
    state_->setWordWrap(true);
    setContext(context);
    trainButton_->setObjectName(QStringLiteral("trainHnn"));
    trainButton_->setToolTip(tr("Train the HNN for N steps of exploration"));
    stopButton_->setObjectName(QStringLiteral("stopHnn"));
    stopButton_->setToolTip(tr("Stop the run; a stopped run keeps nothing"));
    steps_->setObjectName(QStringLiteral("hnnTrainingSteps"));
    steps_->setRange(1, static_cast<int>(HnnTrainer::maximumSteps));
    steps_->setSingleStep(1000);
    steps_->setPrefix(tr("N = "));
    steps_->setSuffix(tr(" steps"));
    steps_->setValue(trainer ? static_cast<int>(trainer->trainingSteps()) : 1000);
    progress_->setObjectName(QStringLiteral("hnnTrainingProgress"));
    progress_->setRange(0, 1);
    progress_->setValue(0);
    progress_->setFormat(tr("%v of %m steps"));
    meanPenalty_->setObjectName(QStringLiteral("hnnMeanPenalty"));
    state_->setObjectName(QStringLiteral("hnnTrainingState"));
    state_->setWordWrap(true);
    chart_->setObjectName(QStringLiteral("hnnPenaltyChart"));

    title_->setWordWrap(true);
    getLayout()->addWidget(title_);
    auto* row = new QHBoxLayout;
    row->addWidget(trainButton_);
    row->addWidget(stopButton_);
    row->addSpacing(12);
    row->addWidget(steps_);
    row->addStretch(1);
    getLayout()->addLayout(row);
    getLayout()->addWidget(progress_);
    getLayout()->addWidget(meanPenalty_);
    getLayout()->addWidget(state_);
    getLayout()->addWidget(errorLabel_);
    getLayout()->addWidget(chart_, 1);

    connect(trainButton_, &QPushButton::clicked, this, [this] { train(); });
    connect(stopButton_, &QPushButton::clicked, this, &HnnTrainerVisualizer::stop);
    connect(jobs_, &JobRunner::progress, this, [this](int done, double) { showProgress(done); });
    connect(jobs_, &JobRunner::finished, this, [this](bool ok, const QString& message) {
        if (!ok)
            finish(false, tr("Training failed: %1").arg(message));
        else if (!stored_)
            finish(true, tr("Training stopped after %1 of %2 steps; nothing was stored")
                             .arg(progress_->value())
                             .arg(stepsAsked_));
        else
            finish(true, haveMean_ ? tr("Trained %1 steps; mean path penalty %2")
                                         .arg(stepsAsked_)
                                         .arg(lastMean_, 0, 'g', 5)
                                   : tr("Trained %1 steps").arg(stepsAsked_));
    });
    if (trainer) stepsBefore_ = trainer->stepsTrained();
    updateControls();
}

HnnTrainerVisualizer::~HnnTrainerVisualizer() {
    disconnect(jobs_, nullptr, this, nullptr);  // the runner's end must not reach a half-destroyed dock
}

HnnTrainer* HnnTrainerVisualizer::trainer() const { return dynamic_cast<HnnTrainer*>(getConnectedSerializable()); }

void HnnTrainerVisualizer::serializableChanged(FWSerializable* serializable) {
    (void)serializable;
    if (!running_) showHistory();  // an undo takes its run's curve with it, a redo brings it back
    updateControls();
}

bool HnnTrainerVisualizer::train() { return train(steps_->value()); }

bool HnnTrainerVisualizer::train(long steps) {
    HnnTrainer* t = trainer();
    if (!t) return false;
    if (running_) {
        if (context()) context()->showStatus(tr("'%1' is already training").arg(t->name()));
        return false;
    }
    std::shared_ptr<FWRoot> copy;
    HnnTrainer* worker = nullptr;
    try {
        if (steps < 1 || steps > HnnTrainer::maximumSteps)
            throw FWError("the number of steps must lie in [1, " + std::to_string(HnnTrainer::maximumSteps) + "]");
        if (!t->graph()) throw FWError("the trainer has no HNN graph to train", t->errorLocation("graph"));
        if (!t->world()) throw FWError("the trainer has no world to explore", t->errorLocation("world"));
        hnnRunSettingsOf(*t);  // the graph holds a complete HNN for the world
        copy = JobRunner::copySetup(t, QStringLiteral("(HNN training copy)"));
        worker = dynamic_cast<HnnTrainer*>(copy->findById(t->id()));
        if (!worker || !worker->graph() || !worker->world())
            throw FWError("the setup could not be copied for training");
        worker->setTrainingSteps(steps);  // the copy's, for this run
    } catch (const FWError& e) {
        showError(tr("Cannot train '%1': %2").arg(t->name(), errorText(e)));
        emit trainingFinished(false, errorLabel_->message());
        return false;
    }
    showError(QString());
    before_ = HnnTrainingCommand::State::of(*t);
    running_ = true;
    stopRequested_ = false;
    stored_ = false;
    stepsAsked_ = steps;
    stepsBefore_ = t->stepsTrained();
    agentUpdates_ = 0;
    // A run after an undo replaces the curve of the run undone.
    while (!history_.empty() && history_.back().step > static_cast<double>(stepsBefore_)) history_.pop_back();
    showHistory();
    progress_->setRange(0, static_cast<int>(steps));
    progress_->setValue(0);
    live_ = std::make_shared<HnnLiveState>();

    JobRunner::Job job;
    job.title = tr("Training '%1'").arg(t->name());
    job.busy = {t->id(), t->graph()->id(), t->world()->id()};
    job.cancel = JobRunner::Cancel::FinishStep;
    job.progressIntervalMs = liveIntervalMs;
    std::shared_ptr<HnnLiveState> live = live_;
    JobRunner* runner = jobs_;  // outlives the step: its destructor waits for it
    job.step = [this, copy, worker, live, runner](const std::atomic<bool>& cancel) -> JobRunner::Delivery {
        auto outcome = std::make_shared<HnnRunOutcome>(trainHnnGraph(
            *worker, &cancel,
            [live](long step, const HnnRunResult& sofar) {
                const std::lock_guard<std::mutex> guard(live->lock);
                live->evaluations.push_back({step, sofar.meanPenalty.back(), sofar.groupPenalty.back()});
            },
            [live, runner](long step, int position, int goal) {
                live->agent.record(step, position, goal);
                runner->reportProgress(static_cast<int>(step), 0);
            }));
        return [this, outcome] { delivered(outcome); };
    };
    if (context()) context()->showStatus(tr("Training '%1': %2 steps").arg(t->name()).arg(steps));
    state_->setText(tr("training…"));
    updateControls();
    jobs_->start(std::move(job));
    return true;
}

void HnnTrainerVisualizer::showProgress(int step) {
    if (!running_ || !live_) return;
    progress_->setValue(step);
    const HnnAgentTrack track = live_->agent.snapshot();
    if (HnnTrainer* t = trainer(); t && t->world() && !track.path.isEmpty()) {
        HnnLiveRun::hub().publish(t->world(), track);
        ++agentUpdates_;
    }
    drainEvaluations();
}

void HnnTrainerVisualizer::drainEvaluations() {
    if (!live_) return;
    std::vector<HnnLiveState::Evaluation> fresh;
    {
        const std::lock_guard<std::mutex> guard(live_->lock);
        fresh.swap(live_->evaluations);
    }
    for (HnnLiveState::Evaluation& e : fresh) {
        history_.push_back({static_cast<double>(stepsBefore_ + e.step), e.mean, std::move(e.groups)});
        lastMean_ = e.mean;
        haveMean_ = true;
    }
    if (!fresh.empty()) showHistory();
    updateControls();
}

void HnnTrainerVisualizer::showHistory() {
    // While training, everything recorded; else what the trainer's count covers.
    const HnnTrainer* t = trainer();
    const double upTo = running_ || !t ? 1e300 : static_cast<double>(t->stepsTrained());
    std::size_t visible = 0;
    while (visible < history_.size() && history_[visible].step <= upTo) ++visible;
    if (visible == historyShown_) return;
    if (visible < historyShown_) {
        chart_->clear();
        historyShown_ = 0;
    }
    for (std::size_t i = historyShown_; i < visible; ++i) chart_->append(history_[i].step, history_[i].groups);
    historyShown_ = visible;
}

void HnnTrainerVisualizer::delivered(const std::shared_ptr<HnnRunOutcome>& outcome) {
    drainEvaluations();
    if (outcome->training.result.cancelled) return;  // nothing is stored
    HnnTrainer* t = trainer();
    if (!t || !t->graph()) throw FWError("the trained graph is gone");
    HnnGraphBinding binding(*t->graph());
    binding.store(outcome->training.network);
    t->addStepsTrained(stepsAsked_);
    stored_ = true;
    progress_->setValue(static_cast<int>(stepsAsked_));
    if (!outcome->training.result.meanPenalty.empty()) {
        lastMean_ = outcome->training.result.meanPenalty.back();
        haveMean_ = true;
    }
    // The agent's last moves stay on the world views.
    const HnnAgentTrack track = live_->agent.snapshot();
    if (t->world() && !track.path.isEmpty()) {
        HnnLiveRun::hub().publish(t->world(), track);
        ++agentUpdates_;
    }
}

void HnnTrainerVisualizer::stop() {
    if (!running_) return;
    stopRequested_ = true;
    jobs_->cancel();
    updateControls();
}

void HnnTrainerVisualizer::finish(bool ok, const QString& message) {
    running_ = false;
    live_.reset();
    HnnTrainer* t = trainer();
    if (stored_ && context() && t)
        context()->push(new HnnTrainingCommand(context(), tr("Train '%1' (%2 steps)").arg(t->name()).arg(stepsAsked_),
                                               t->id(), std::move(before_), HnnTrainingCommand::State::of(*t)));
    before_ = HnnTrainingCommand::State();
    if (!stored_) {
        // A stopped or failed run keeps nothing, its curve neither.
        while (!history_.empty() && history_.back().step > static_cast<double>(stepsBefore_)) history_.pop_back();
    }
    showHistory();
    message_ = message;
    if (ok) {
        if (context()) context()->showStatus(message);
        state_->setText(message);
    } else {
        showError(message);
    }
    updateControls();
    emit trainingFinished(ok, message);
}

bool HnnTrainerVisualizer::waitUntilIdle(int timeoutMs) { return jobs_->waitUntilIdle(timeoutMs) && !running_; }

bool HnnTrainerVisualizer::runAndWait(int timeoutMs) { return train() && waitUntilIdle(timeoutMs) && stored_; }

void HnnTrainerVisualizer::showError(const QString& message) {
    errorLabel_->setMessage(message, context());
    if (!message.isEmpty()) state_->setText(tr("Error"));
}

QString HnnTrainerVisualizer::shownMeanPenalty() const { return meanPenalty_->text(); }

void HnnTrainerVisualizer::updateControls() {
    HnnTrainer* t = trainer();
    if (!t) return;
    title_->setText(tr("<b>%1</b> — graph '%2', world '%3'; %4 steps trained so far")
                        .arg(t->name().toHtmlEscaped(),
                             t->graph() ? t->graph()->name().toHtmlEscaped() : tr("(none)"),
                             t->world() ? t->world()->name().toHtmlEscaped() : tr("(none)"))
                        .arg(t->stepsTrained()));
    trainButton_->setEnabled(!running_);
    steps_->setEnabled(!running_);
    stopButton_->setEnabled(running_ && !stopRequested_);
    if (!haveMean_)
        meanPenalty_->setText(tr("last evaluation: —"));
    else if (std::isfinite(lastMean_))
        meanPenalty_->setText(tr("last evaluation: mean path penalty %1").arg(lastMean_, 0, 'g', 5));
    else
        meanPenalty_->setText(tr("last evaluation: mean path penalty ∞ (some destinations are never reached)"));
    if (running_)
        state_->setText(stopRequested_ ? tr("stopping…")
                                       : tr("training: %1 of %2 steps").arg(progress_->value()).arg(stepsAsked_));
    else if (errorLabel_->message().isEmpty() && state_->text().isEmpty())
        state_->setText(tr("idle"));
}
