#include "gui/visualizers/GraphTrainerVisualizer.h"

#include "framework/FWParameterSnapshot.h"

#include "factorgraph/FactorGraph.h"
#include "factorgraph/FactorNode.h"
#include "framework/FWError.h"
#include "framework/FWParameterSynchronizationInterface.h"
#include "framework/FWRoot.h"
#include "framework/FWSetupFile.h"
#include "gui/app/EditorContext.h"
#include "gui/views/ViewRegistry.h"
#include "gui/visualizers/LogLikelihoodPlotVisualizer.h"
#include "datasources/DataModel.h"
#include "trainers/AbstractTrainer.h"

#include <QCoreApplication>
#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>

#include <map>

REGISTER_VISUALIZER(GraphTrainer, GraphTrainerVisualizer, "trainer", "Training (Start / Stop / N steps)")


GraphTrainerVisualizer::GraphTrainerVisualizer(GraphTrainer* trainer, EditorContext* context, QWidget* parentWidget)
    : BasicSerializableVisualizer(trainer, parentWidget), title_(new QLabel), startButton_(new QPushButton(tr("Start"))),
      stopButton_(new QPushButton(tr("Stop"))), steps_(new QSpinBox), trainN_(new QPushButton(tr("Train N"))),
      progress_(new QProgressBar), lastLL_(new QLabel), state_(new QLabel), errorLabel_(new ErrorLine(QStringLiteral("trainingError"))),
      plot_(new LogLikelihoodPlotVisualizer(trainer, this)), jobs_(new JobRunner(context, this)) {
    // Status lines wrap rather than widen the dock as their text changes.
    lastLL_->setWordWrap(true);
    state_->setWordWrap(true);
    setContext(context);
    startButton_->setObjectName(QStringLiteral("startTraining"));
    startButton_->setToolTip(tr("Train continuously until Stop"));
    stopButton_->setObjectName(QStringLiteral("stopTraining"));
    trainN_->setObjectName(QStringLiteral("trainSteps"));
    steps_->setObjectName(QStringLiteral("trainingSteps"));
    steps_->setRange(1, 1000000);
    steps_->setValue(trainer ? trainer->rounds() : 10);
    steps_->setPrefix(tr("N = "));
    steps_->setToolTip(tr("Rounds for Train N"));
    progress_->setObjectName(QStringLiteral("trainingProgress"));
    progress_->setRange(0, 1);
    progress_->setValue(0);
    lastLL_->setObjectName(QStringLiteral("lastLogLikelihood"));

    getLayout()->addWidget(title_);
    auto* row = new QHBoxLayout;
    row->addWidget(startButton_);
    row->addWidget(stopButton_);
    row->addSpacing(12);
    row->addWidget(steps_);
    row->addWidget(trainN_);
    row->addStretch(1);
    getLayout()->addLayout(row);
    getLayout()->addWidget(progress_);
    getLayout()->addWidget(lastLL_);
    getLayout()->addWidget(state_);
    getLayout()->addWidget(errorLabel_);
    getLayout()->addWidget(plot_, 1);

    connect(startButton_, &QPushButton::clicked, this, [this] { startContinuous(); });
    connect(stopButton_, &QPushButton::clicked, this, &GraphTrainerVisualizer::stop);
    connect(trainN_, &QPushButton::clicked, this, [this] { trainSteps(); });
    connect(jobs_, &JobRunner::finished, this, [this](bool ok, const QString& message) {
        if (!ok) {
            finish(false, tr("Training stopped after %1 rounds: %2").arg(roundsDone_).arg(message));
        } else if (stopRequested_ || roundStopped_) {
            finish(true, tr("Training stopped after %1; %2").arg(roundsText(roundsDone_), totalText()));
        } else {
            finish(true, tr("Trained %1; %2; log-likelihood %3")
                             .arg(roundsText(roundsDone_), totalText())
                             .arg(lastLogLikelihood_, 0, 'g', 8));
        }
    });
    if (trainer) {
        trainerId_ = trainer->id();
        const std::vector<double>& h = trainer->logLikelihoodHistory();
        if (!h.empty()) {
            lastLogLikelihood_ = h.back();
            haveLogLikelihood_ = true;
        }
    }
    updateControls();
}

GraphTrainerVisualizer::~GraphTrainerVisualizer() {
    disconnect(jobs_, nullptr, this, nullptr);  // the runner's end must not reach a half-destroyed dock
}

QString GraphTrainerVisualizer::roundsText(int rounds) const {
    return rounds == 1 ? tr("1 round") : tr("%1 rounds").arg(rounds);
}

QString GraphTrainerVisualizer::totalText() const {
    const GraphTrainer* t = trainer();
    return tr("%1 done in total").arg(t ? t->stepsDone() : 0);
}

GraphTrainer* GraphTrainerVisualizer::trainer() const {
    return dynamic_cast<GraphTrainer*>(getConnectedSerializable());
}

void GraphTrainerVisualizer::serializableChanged(FWSerializable* serializable) {
    (void)serializable;
    updateControls();
}

bool GraphTrainerVisualizer::trainSteps() { return start(steps_->value()); }

bool GraphTrainerVisualizer::start(int rounds) {
    GraphTrainer* t = trainer();
    if (!t) return false;
    if (running_) {
        if (context()) context()->showStatus(tr("'%1' is already training").arg(t->name()));
        return false;
    }
    try {
        t->validate();
        std::shared_ptr<FWRoot> copy = JobRunner::copySetup(t, QStringLiteral("(training copy)"));
        auto* copyTrainer = dynamic_cast<GraphTrainer*>(copy->findById(t->id()));
        if (!copyTrainer || !copyTrainer->graph()) throw FWError("the setup could not be copied for training");
        copy_ = std::move(copy);
        copyTrainer_ = copyTrainer;
        before_ = TrainedState::of(t);
    } catch (const FWError& e) {
        // The line names the trainer already; other objects by their names.
        const bool aboutTrainer = e.where().objectId == t->id() && e.where().parameter.empty() && e.where().file.empty();
        const QString why = aboutTrainer ? QString::fromStdString(e.problem())
                            : context()  ? context()->errorText(e)
                                         : errorText(e);
        showError(tr("Cannot train '%1': %2").arg(t->name(), why));
        emit trainingFinished(false, errorLabel_->message());
        return false;
    }
    showError(QString());
    trainerId_ = t->id();
    running_ = true;
    stopRequested_ = false;
    roundStopped_ = false;
    roundsAsked_ = std::max(0, rounds);
    roundsDone_ = 0;
    if (roundsAsked_ > 0) {
        progress_->setRange(0, roundsAsked_);
        progress_->setValue(0);
        progress_->setFormat(tr("%v of %m rounds"));
    } else {
        progress_->setRange(0, 0);  // busy indicator
    }
    JobRunner::Job job;
    job.title = tr("Training '%1'").arg(t->name());
    job.busy = {t->id()};
    if (t->graph()) job.busy.push_back(t->graph()->id());
    job.cancel = JobRunner::Cancel::FinishStep;
    GraphTrainer* worker = copyTrainer_;
    std::shared_ptr<FWRoot> keep = copy_;  // alive while a step runs, whatever the dock does
    job.step = [this, worker, keep](const std::atomic<bool>& cancel) -> JobRunner::Delivery {
        const GraphTrainer::RoundReport report = worker->trainRound(&cancel);
        return [this, report] { roundDelivered(report); };
    };
    job.another = [this] { return !stopRequested_ && !roundStopped_ && (roundsAsked_ == 0 || roundsDone_ < roundsAsked_); };
    if (context())
        context()->showStatus(roundsAsked_ > 0 ? tr("Training '%1': %2 rounds").arg(t->name()).arg(roundsAsked_)
                                               : tr("Training '%1' until Stop").arg(t->name()));
    updateControls();
    jobs_->start(std::move(job));
    return true;
}

void GraphTrainerVisualizer::roundDelivered(const GraphTrainer::RoundReport& report) {
    if (!report.completed) {
        roundStopped_ = true;
        return;
    }
    ++roundsDone_;
    lastLogLikelihood_ = report.logLikelihood;
    haveLogLikelihood_ = true;
    copyBack();  // an FWError ends the job with its message
    if (roundsAsked_ > 0) progress_->setValue(roundsDone_);
    updateControls();
}

void GraphTrainerVisualizer::copyBack() {
    GraphTrainer* real = trainer();
    if (!real || !copyTrainer_) throw FWError("the trainer was deleted");
    FactorGraph* graph = real->graph();
    FactorGraph* copyGraph = copyTrainer_->graph();
    if (!graph || !copyGraph || graph->id() != copyGraph->id()) throw FWError("the trained graph is gone");
    for (FactorNode* f : copyGraph->factors()) {
        auto* target = dynamic_cast<FactorNode*>(graph->findById(f->id()));
        if (!target || target->tableSize() != f->tableSize()) continue;
        if (target->table() != f->table()) target->setTable(f->table());
    }
    // The trainers' own state: history, steps done, learning rates, turns.
    FWParameterSnapshot::of(copyTrainer_).applyTo(real);
    for (AbstractTrainer* child : copyTrainer_->trainers()) {
        FWSerializable* target = real->findById(child->id());
        if (!target || target->getType() != child->getType()) continue;
        FWParameterSnapshot::of(child).applyTo(target);
        target->contentsChanged();
    }
    real->contentsChanged();
}

void GraphTrainerVisualizer::stop() {
    if (!running_) return;
    stopRequested_ = true;
    jobs_->cancel();
    updateControls();
}

void GraphTrainerVisualizer::finish(bool ok, const QString& message) {
    running_ = false;
    copyTrainer_ = nullptr;
    copy_.reset();
    // The rounds that came back are one undo step (tables and trainer state).
    if (roundsDone_ > 0 && context() && trainer())
        context()->push(new TrainingCommand(context(), tr("Train '%1' (%2 rounds)").arg(trainer()->name()).arg(roundsDone_),
                                            std::move(before_), TrainedState::of(trainer())));
    before_ = TrainedState();
    // A continuous run has no goal to be a share of: the bar counts its
    // rounds, as the message does, rather than showing a full 100 %.
    progress_->setRange(0, std::max(1, roundsAsked_ > 0 ? roundsAsked_ : roundsDone_));
    progress_->setValue(roundsDone_);
    progress_->setFormat(roundsAsked_ > 0 ? tr("%v of %m rounds") : tr("%v rounds, stopped"));
    if (ok) {
        if (context()) context()->showStatus(message);
        state_->setText(message);
    } else {
        showError(message);
    }
    updateControls();
    emit trainingFinished(ok, message);
}

bool GraphTrainerVisualizer::waitUntilIdle(int timeoutMs) { return jobs_->waitUntilIdle(timeoutMs) && !running_; }

void GraphTrainerVisualizer::showError(const QString& message) {
    errorLabel_->setMessage(message, context());
    if (!message.isEmpty()) state_->setText(tr("Error"));
}

QString GraphTrainerVisualizer::shownLogLikelihood() const { return lastLL_->text(); }

void GraphTrainerVisualizer::updateControls() {
    GraphTrainer* t = trainer();
    if (!t) return;
    title_->setText(tr("<b>%1</b> — graph '%2', data '%3', %4 trainers")
                        .arg(t->name().toHtmlEscaped(),
                             t->graph() ? t->graph()->name().toHtmlEscaped() : tr("(none)"),
                             t->dataModel() ? t->dataModel()->name().toHtmlEscaped() : tr("(none)"))
                        .arg(t->trainers().size()));
    startButton_->setEnabled(!running_);
    trainN_->setEnabled(!running_);
    steps_->setEnabled(!running_);
    stopButton_->setEnabled(running_ && !stopRequested_);
    lastLL_->setText(haveLogLikelihood_ ? tr("last log-likelihood: %1").arg(lastLogLikelihood_, 0, 'g', 8)
                                        : tr("last log-likelihood: —"));
    if (running_)
        state_->setText(stopRequested_ ? tr("stopping…")
                                       : (roundsAsked_ > 0 ? tr("training: round %1 of %2, %3 done in total")
                                                                 .arg(roundsDone_ + 1)
                                                                 .arg(roundsAsked_)
                                                                 .arg(t->stepsDone())
                                                           : tr("training continuously: %1, %2")
                                                                 .arg(roundsText(roundsDone_), totalText())));
    else if (errorLabel_->message().isEmpty() && state_->text().isEmpty())
        state_->setText(tr("idle — %1 rounds done").arg(t->stepsDone()));
}
