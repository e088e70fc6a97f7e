#include "gui/visualizers/ExperimentVisualizer.h"

#include "control/PendulumExperiment.h"
#include "framework/FWError.h"
#include "framework/FWRoot.h"
#include "framework/FWSetupFile.h"
#include "gui/app/EditorContext.h"
#include "gui/commands/PropertyChangeCommand.h"
#include "gui/views/ViewRegistry.h"
#include "gui/views/ChartView.h"

#include <QCoreApplication>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QJsonArray>
#include <QLabel>
#include <QPlainTextEdit>
#include <QPointer>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QTableWidget>
#include <QVBoxLayout>
#include <QtCharts/QChart>
#include <QtCharts/QChartView>
#include <QtCharts/QLineSeries>
#include <QtCharts/QValueAxis>

#include <algorithm>
#include <cmath>

using namespace QtCharts;

// What a run hands to the view.
struct ExperimentOutcome {
    QJsonObject metrics;
    PendulumEvaluation::Result controller;
    PendulumEvaluation::Result pid;
};

REGISTER_VISUALIZER(PendulumExperiment, ExperimentVisualizer, "experiment", "Experiment (run, metrics, deviation)")

ExperimentVisualizer::ExperimentVisualizer(PendulumExperiment* experiment, QWidget* parentWidget)
    : BasicSerializableVisualizer(experiment, parentWidget), run_(new QPushButton(tr("Run experiment"))),
      cancel_(new QPushButton(tr("Cancel"))), targets_(new QSpinBox), progress_(new QProgressBar), metricsTable_(new QTableWidget(0, 2)),
      log_(new QPlainTextEdit), errorLabel_(new ErrorLine), chart_(new QChart), controllerSeries_(new QLineSeries),
      pidSeries_(new QLineSeries), time_(new QValueAxis), deviation_(new QValueAxis) {
    run_->setObjectName(QStringLiteral("runExperiment"));
    cancel_->setObjectName(QStringLiteral("cancelExperiment"));
    cancel_->setEnabled(false);
    targets_->setObjectName(QStringLiteral("experimentTargets"));
    targets_->setRange(1, PendulumEvaluation::maximumTargetCount);
    targets_->setSuffix(tr(" targets"));
    targets_->setToolTip(tr("How many target angles the evaluation runs (section 3.2.8; the dissertation's: 500)"));
    targets_->setKeyboardTracking(false);  // one edit per value, not per digit
    progress_->setRange(0, 1);
    progress_->setValue(0);
    metricsTable_->setHorizontalHeaderLabels({tr("metric"), tr("value")});
    metricsTable_->horizontalHeader()->setStretchLastSection(true);
    metricsTable_->verticalHeader()->hide();
    metricsTable_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    metricsTable_->setMinimumHeight(120);
    log_->setReadOnly(true);
    log_->setMaximumBlockCount(500);
    log_->setMaximumHeight(90);

    controllerSeries_->setName(tr("factor-graph controller"));
    pidSeries_->setName(tr("PID"));
    chart_->addSeries(controllerSeries_);
    chart_->addSeries(pidSeries_);
    chart_->addAxis(time_, Qt::AlignBottom);
    chart_->addAxis(deviation_, Qt::AlignLeft);
    for (QLineSeries* s : {controllerSeries_, pidSeries_}) {
        s->attachAxis(time_);
        s->attachAxis(deviation_);
    }
    time_->setTitleText(tr("time (s)"));
    deviation_->setTitleText(tr("|deviation| (°)"));
    deviation_->setRange(0, 180);
    chart_->setTitle(tr("Deviation from the target over time"));
    chart_->legend()->setAlignment(Qt::AlignBottom);
    chart_->setMargins(QMargins(2, 2, 2, 2));
    chart_->setAnimationOptions(QChart::NoAnimation);
    view_ = new ChartView(chart_, this, QSize(320, 200));

    auto* row = new QHBoxLayout;
    row->addWidget(run_);
    row->addWidget(cancel_);
    row->addWidget(targets_);
    row->addWidget(progress_, 1);
    getLayout()->addLayout(row);
    getLayout()->addWidget(errorLabel_);
    getLayout()->addWidget(metricsTable_);
    getLayout()->addWidget(view_, 1);
    getLayout()->addWidget(log_);

    connect(run_, &QPushButton::clicked, this, [this] { start(); });
    connect(cancel_, &QPushButton::clicked, this, &ExperimentVisualizer::cancel);
    connect(targets_, QOverload<int>::of(&QSpinBox::valueChanged), this, &ExperimentVisualizer::setTargetCount);
    showTargetCount();
    if (experiment) {
        metrics_ = experiment->metrics();
        showResults();
    }
}

void ExperimentVisualizer::serializableChanged(FWSerializable* serializable) {
    BasicSerializableVisualizer::serializableChanged(serializable);
    showTargetCount();
}

void ExperimentVisualizer::showTargetCount() {
    auto* experiment = dynamic_cast<PendulumExperiment*>(getConnectedSerializable());
    PendulumEvaluation* evaluation = experiment ? experiment->evaluation() : nullptr;
    targets_->setEnabled(evaluation != nullptr && !running_);
    if (!evaluation) return;
    const QSignalBlocker block(targets_);
    targets_->setValue(evaluation->targetCount());
}

void ExperimentVisualizer::setTargetCount(int targets) {
    auto* experiment = dynamic_cast<PendulumExperiment*>(getConnectedSerializable());
    PendulumEvaluation* evaluation = experiment ? experiment->evaluation() : nullptr;
    if (!evaluation || evaluation->targetCount() == targets) return;
    if (context()) {
        if (!context()->push(new PropertyChangeCommand(context(), evaluation->id(), QStringLiteral("PendulumEvaluation"),
                                                       QStringLiteral("targetCount"), targets)))
            showError(tr("Cannot change the number of targets: %1").arg(context()->lastRefusal()));
    } else {
        evaluation->setTargetCount(targets);
    }
    showTargetCount();
}

ExperimentVisualizer::~ExperimentVisualizer() {
    if (jobs_) disconnect(jobs_, nullptr, this, nullptr);
}

int ExperimentVisualizer::deviationPoints() const { return controllerSeries_->count(); }

bool ExperimentVisualizer::start() {
    auto* experiment = dynamic_cast<PendulumExperiment*>(getConnectedSerializable());
    if (!experiment || running_) return false;
    std::shared_ptr<FWRoot> copy;
    const qint64 id = experiment->id();
    try {
        experiment->validate();
        copy = JobRunner::copySetup(experiment, QStringLiteral("(experiment copy)"));
    } catch (const FWError& e) {
        showError(tr("Cannot run '%1': %2").arg(experiment->name(), errorText(e)));
        emit experimentFinished(false, errorLabel_->message());
        return false;
    }
    if (!jobs_) {
        jobs_ = new JobRunner(context(), this);
        connect(jobs_, &JobRunner::finished, this, &ExperimentVisualizer::ended);
    }
    showError(QString());
    log_->clear();
    running_ = true;
    showTargetCount();
    run_->setEnabled(false);
    cancel_->setEnabled(true);
    progress_->setRange(0, 0);
    if (context()) context()->showStatus(tr("Running experiment '%1'…").arg(experiment->name()));
    QPointer<ExperimentVisualizer> self(this);
    JobRunner::Job job;
    job.title = tr("Experiment '%1'").arg(experiment->name());
    job.cancel = JobRunner::Cancel::FinishStep;  // the run stops at its next check and reports it
    job.step = [copy, id, self, this](const std::atomic<bool>& cancel) -> JobRunner::Delivery {
        auto* e = dynamic_cast<PendulumExperiment*>(copy->findById(id));
        if (!e) throw FWError("the experiment could not be copied");
        // Log lines reach the view through its event queue (GUI thread).
        e->run(
            [self](const QString& line) {
                QMetaObject::invokeMethod(
                    QCoreApplication::instance(),
                    [self, line] {
                        if (self) self->appendLog(line);
                    },
                    Qt::QueuedConnection);
            },
            &cancel);
        auto out = std::make_shared<ExperimentOutcome>();
        out->metrics = e->metrics();
        out->controller = e->controllerResult();
        out->pid = e->pidResult();
        return [this, out] { delivered(*out); };
    };
    jobs_->start(std::move(job));
    return true;
}

void ExperimentVisualizer::cancel() {
    if (!running_ || !jobs_) return;
    jobs_->cancel();
    cancel_->setEnabled(false);
}

bool ExperimentVisualizer::waitUntilIdle(int timeoutMs) { return !jobs_ || (jobs_->waitUntilIdle(timeoutMs) && !running_); }

void ExperimentVisualizer::appendLog(const QString& line) { log_->appendPlainText(line); }

void ExperimentVisualizer::ended(bool ok, const QString& message) {
    running_ = false;
    showTargetCount();
    run_->setEnabled(true);
    cancel_->setEnabled(false);
    targets_->setObjectName(QStringLiteral("experimentTargets"));
    targets_->setRange(1, PendulumEvaluation::maximumTargetCount);
    targets_->setSuffix(tr(" targets"));
    targets_->setToolTip(tr("How many target angles the evaluation runs (section 3.2.8; the dissertation's: 500)"));
    targets_->setKeyboardTracking(false);  // one edit per value, not per digit
    progress_->setRange(0, 1);
    if (!ok) {
        progress_->setValue(0);
        showError(tr("Experiment stopped: %1").arg(message));
        emit experimentFinished(false, errorLabel_->message());
        return;
    }
    const double avg = metrics_.value(QStringLiteral("average_angle_deviation_deg")).toDouble();
    const QString done = tr("Experiment done: average angle deviation %1°").arg(avg, 0, 'f', 2);
    if (context()) context()->showStatus(done);
    emit experimentFinished(true, done);
}

void ExperimentVisualizer::delivered(const ExperimentOutcome& out) {
    progress_->setValue(1);
    metrics_ = out.metrics;
    auto fill = [](QLineSeries* s, const PendulumEvaluation::Result& r) {
        QVector<QPointF> pts;
        const std::size_t n = std::min(r.seconds.size(), r.deviations.size());
        pts.reserve(static_cast<int>(n));
        for (std::size_t i = 0; i < n; ++i) pts.append(QPointF(r.seconds[i], r.deviations[i]));
        s->replace(pts);
        return r.seconds.empty() ? 0.0 : r.seconds.back();
    };
    const double end = std::max(fill(controllerSeries_, out.controller), fill(pidSeries_, out.pid));
    time_->setRange(0, std::max(1.0, end));
    showResults();
}

void ExperimentVisualizer::showResults() {
    metricsTable_->setRowCount(0);
    for (auto it = metrics_.begin(); it != metrics_.end(); ++it) {
        QString text;
        if (it.value().isDouble())
            text = QString::number(it.value().toDouble(), 'g', 6);
        else if (it.value().isArray())
            text = tr("%1 values").arg(it.value().toArray().size());
        else if (it.value().isBool())
            text = it.value().toBool() ? QStringLiteral("true") : QStringLiteral("false");
        else
            text = it.value().toString();
        const int row = metricsTable_->rowCount();
        metricsTable_->insertRow(row);
        metricsTable_->setItem(row, 0, new QTableWidgetItem(it.key()));
        metricsTable_->setItem(row, 1, new QTableWidgetItem(text));
        metricsTable_->resizeColumnToContents(0);  // metric names in full
    }
}

void ExperimentVisualizer::showError(const QString& message) {
    errorLabel_->setMessage(message, context());
}
