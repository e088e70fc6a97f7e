#include "gui/visualizers/KatanaExperimentVisualizer.h"

#include "control/katana/KatanaExperiment.h"
#include "framework/FWError.h"
#include "framework/FWRoot.h"
#include "gui/app/EditorContext.h"
#include "gui/jobs/JobRunner.h"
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
#include <QSignalBlocker>
#include <QSpinBox>
#include <QTableWidget>
#include <QVBoxLayout>
#include <QtCharts/QChart>
#include <QtCharts/QChartView>
#include <QtCharts/QLineSeries>
#include <QtCharts/QValueAxis>

#include <algorithm>
#include <cmath>
#include <memory>

using namespace QtCharts;

REGISTER_VISUALIZER(KatanaExperiment, KatanaExperimentVisualizer, "experiment",
                    "Katana experiment (run, controller against KDL, distance over time)")

namespace {
constexpr int quickLookTargets = 20;
// The chart shows this many targets' traces (100 s at 10 s each, Fig. 3.22).
constexpr int chartedTargets = 10;

QString formatValue(const QJsonValue& v) {
    if (v.isDouble()) return QString::number(v.toDouble(), 'g', 5);
    if (v.isBool()) return v.toBool() ? QStringLiteral("true") : QStringLiteral("false");
    if (v.isString()) return v.toString();
    return QString();
}

// The evaluation's trials as one time line (each trial's trace after the last).
QVector<QPointF> timeLine(const KatanaEvaluation::Result& r) {
    QVector<QPointF> points;
    double offset = 0;
    for (std::size_t k = 0; k < r.trials.size() && k < static_cast<std::size_t>(chartedTargets); ++k) {
        for (const KatanaEvaluation::Sample& s : r.trials[k].trace)
            points.append(QPointF(offset + s.seconds, s.distance));
        if (!r.trials[k].trace.empty()) offset += r.trials[k].trace.back().seconds;
    }
    return points;
}
}  // namespace

KatanaExperimentVisualizer::KatanaExperimentVisualizer(KatanaExperiment* experiment, EditorContext* context,
                                                       QWidget* parentWidget)
    : BasicSerializableVisualizer(experiment, parentWidget), title_(new QLabel), targets_(new QSpinBox),
      run_(new QPushButton(tr("Run"))), cancel_(new QPushButton(tr("Cancel"))), progress_(new QProgressBar),
      errorLabel_(new ErrorLine(QStringLiteral("experimentError"))), metricsTable_(new QTableWidget(0, 3)),
      chart_(new QChart), controllerSeries_(new QLineSeries), baselineSeries_(new QLineSeries),
      time_(new QValueAxis), distance_(new QValueAxis), log_(new QPlainTextEdit), jobs_(new JobRunner(context, this)) {
    setContext(context);
    run_->setObjectName(QStringLiteral("runKatanaExperiment"));
    cancel_->setObjectName(QStringLiteral("cancelKatanaExperiment"));
    targets_->setObjectName(QStringLiteral("experimentTargets"));
    targets_->setPrefix(tr("targets: "));
    targets_->setToolTip(tr("Evaluate on the first this many targets (a quick look)"));
    progress_->setObjectName(QStringLiteral("experimentProgress"));
    progress_->setRange(0, 1);
    progress_->setValue(0);
    metricsTable_->setObjectName(QStringLiteral("experimentMetrics"));
    metricsTable_->setHorizontalHeaderLabels({tr("metric"), tr("factor graph"), tr("KDL")});
    metricsTable_->horizontalHeader()->setStretchLastSection(true);
    metricsTable_->verticalHeader()->hide();
    metricsTable_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    metricsTable_->setMinimumHeight(140);
    log_->setObjectName(QStringLiteral("experimentLog"));
    log_->setReadOnly(true);
    log_->setMaximumBlockCount(500);
    log_->setMaximumHeight(70);
    title_->setWordWrap(true);

    controllerSeries_->setName(tr("factor-graph controller"));
    baselineSeries_->setName(tr("KDL baseline"));
    chart_->addSeries(controllerSeries_);
    chart_->addSeries(baselineSeries_);
    chart_->addAxis(time_, Qt::AlignBottom);
    chart_->addAxis(distance_, Qt::AlignLeft);
    for (QLineSeries* s : {controllerSeries_, baselineSeries_}) {
        s->attachAxis(time_);
        s->attachAxis(distance_);
    }
    time_->setTitleText(tr("time (s)"));
    distance_->setTitleText(tr("distance to the target (mm)"));
    time_->setRange(0, 10.0 * chartedTargets);
    distance_->setRange(0, 1000);
    chart_->setTitle(tr("The tip's distance to its target, first %1 targets").arg(chartedTargets));
    chart_->legend()->setAlignment(Qt::AlignBottom);
    chart_->setMargins(QMargins(2, 2, 2, 2));
    chart_->setAnimationOptions(QChart::NoAnimation);
    auto* view = new ChartView(chart_, this, QSize(320, 220));

    getLayout()->addWidget(title_);
    auto* row = new QHBoxLayout;
    row->addWidget(targets_);
    row->addWidget(run_);
    row->addWidget(cancel_);
    row->addWidget(progress_, 1);
    getLayout()->addLayout(row);
    getLayout()->addWidget(errorLabel_);
    getLayout()->addWidget(view, 1);
    getLayout()->addWidget(metricsTable_);
    getLayout()->addWidget(log_);

    connect(run_, &QPushButton::clicked, this, [this] { start(); });
    connect(cancel_, &QPushButton::clicked, this, &KatanaExperimentVisualizer::cancel);
    connect(targets_, QOverload<int>::of(&QSpinBox::valueChanged), this, [this] { targetsEdited_ = true; });
    connect(jobs_, &JobRunner::finished, this, &KatanaExperimentVisualizer::ended);
    if (experiment) metrics_ = experiment->metrics();
    updateControls();
    showResults();
}

KatanaExperimentVisualizer::~KatanaExperimentVisualizer() { disconnect(jobs_, nullptr, this, nullptr); }

KatanaExperiment* KatanaExperimentVisualizer::experiment() const {
    return dynamic_cast<KatanaExperiment*>(getConnectedSerializable());
}

void KatanaExperimentVisualizer::serializableChanged(FWSerializable* serializable) {
    (void)serializable;
    updateControls();
}

void KatanaExperimentVisualizer::updateControls() {
    KatanaExperiment* e = experiment();
    if (!e) return;
    const int targets = e->evaluation() ? e->evaluation()->targetCount() : 1;
    {
        const QSignalBlocker block(targets_);
        targets_->setRange(1, targets);
        if (!targetsEdited_) targets_->setValue(std::min(targets, quickLookTargets));
    }
    title_->setText(tr("<b>%1</b> — %2 training points, %3 EM rounds, %4 targets%5")
                        .arg(e->name().toHtmlEscaped())
                        .arg(e->trainingPoints())
                        .arg(e->trainingRounds())
                        .arg(targets)
                        .arg(e->description().isEmpty() ? QString()
                                                        : QStringLiteral("<br>") + e->description().toHtmlEscaped()));
    run_->setEnabled(!running_);
    targets_->setEnabled(!running_);
    cancel_->setEnabled(running_);
}

int KatanaExperimentVisualizer::tracePoints() const { return controllerSeries_->count(); }

bool KatanaExperimentVisualizer::start() {
    KatanaExperiment* e = experiment();
    if (!e || running_) return false;
    std::shared_ptr<FWRoot> copy;
    const qint64 id = e->id();
    try {
        e->validate();
        copy = JobRunner::copySetup(e, QStringLiteral("(experiment copy)"));
        if (!dynamic_cast<KatanaExperiment*>(copy->findById(id))) throw FWError("the experiment could not be copied");
    } catch (const FWError& x) {
        showError(tr("Cannot run '%1': %2").arg(e->name(), QString::fromStdString(x.what())));
        emit experimentFinished(false, errorLabel_->message());
        return false;
    }
    showError(QString());
    log_->clear();
    running_ = true;
    progress_->setRange(0, 0);  // busy: recording, training and evaluation have no common count
    updateControls();
    if (context()) context()->showStatus(tr("Running '%1'…").arg(e->name()));

    QPointer<KatanaExperimentVisualizer> self(this);
    const int targets = targets_->value();
    JobRunner::Job job;
    job.title = tr("Experiment '%1'").arg(e->name());
    job.cancel = JobRunner::Cancel::FinishStep;
    job.step = [copy, id, self, targets, this](const std::atomic<bool>& cancel) -> JobRunner::Delivery {
        auto* x = dynamic_cast<KatanaExperiment*>(copy->findById(id));
        x->evaluation()->setTargetCount(targets);
        x->run(
            [self](const QString& line) {
                QMetaObject::invokeMethod(
                    QCoreApplication::instance(),
                    [self, line] {
                        if (self) self->log_->appendPlainText(line);
                    },
                    Qt::QueuedConnection);
            },
            &cancel);
        auto controller = std::make_shared<KatanaEvaluation::Result>(x->controllerResult());
        auto baseline = std::make_shared<KatanaEvaluation::Result>(x->baselineResult());
        const QJsonObject metrics = x->metrics();
        return [this, metrics, controller, baseline] {
            metrics_ = metrics;
            showResults();
            showTraces(*controller, *baseline);
        };
    };
    jobs_->start(std::move(job));
    return true;
}

void KatanaExperimentVisualizer::cancel() {
    if (!running_) return;
    jobs_->cancel();
    cancel_->setEnabled(false);
}

bool KatanaExperimentVisualizer::waitUntilIdle(int timeoutMs) {
    return jobs_->waitUntilIdle(timeoutMs) && !running_;
}

bool KatanaExperimentVisualizer::runAndWait(int timeoutMs) {
    return start() && waitUntilIdle(timeoutMs) && errorLabel_->message().isEmpty();
}

void KatanaExperimentVisualizer::ended(bool ok, const QString& message) {
    running_ = false;
    progress_->setRange(0, 1);
    progress_->setValue(ok ? 1 : 0);
    updateControls();
    if (!ok) {
        showError(jobs_->cancelRequested() ? tr("Experiment cancelled; nothing to show")
                                           : tr("Experiment stopped: %1").arg(message));
        emit experimentFinished(false, errorLabel_->message());
        return;
    }
    const QString done =
        tr("Experiment done: median final error %1 mm (KDL %2 mm), %3 % within one bin")
            .arg(metrics_.value(QStringLiteral("median_final_error_mm")).toDouble(), 0, 'f', 1)
            .arg(metrics_.value(QStringLiteral("baseline_kdl")).toObject().value(QStringLiteral("median_final_error_mm")).toDouble(),
                 0, 'f', 2)
            .arg(100 * metrics_.value(QStringLiteral("fraction_within_one_bin")).toDouble(), 0, 'f', 1);
    log_->appendPlainText(done);
    if (context()) context()->showStatus(done);
    emit experimentFinished(true, done);
}

QString KatanaExperimentVisualizer::shownMetric(const QString& name, int column) const {
    for (int r = 0; r < metricsTable_->rowCount(); ++r)
        if (metricsTable_->item(r, 0) && metricsTable_->item(r, 0)->text() == name)
            return metricsTable_->item(r, column) ? metricsTable_->item(r, column)->text() : QString();
    return QString();
}

void KatanaExperimentVisualizer::showResults() {
    metricsTable_->setRowCount(0);
    const QJsonObject kdl = metrics_.value(QStringLiteral("baseline_kdl")).toObject();
    auto addRow = [&](const QString& name) {
        if (!metrics_.contains(name)) return;
        const int row = metricsTable_->rowCount();
        metricsTable_->insertRow(row);
        metricsTable_->setItem(row, 0, new QTableWidgetItem(name));
        metricsTable_->setItem(row, 1, new QTableWidgetItem(formatValue(metrics_.value(name))));
        metricsTable_->setItem(row, 2, new QTableWidgetItem(formatValue(kdl.value(name))));
    };
    for (const char* key : {"median_final_error_mm", "mean_final_error_mm", "fraction_within_one_bin",
                            "fraction_reached", "fraction_stopped_early", "mean_seconds_to_stop", "decision_ms",
                            "targets", "training_points", "training_seconds", "seconds_per_round", "total_seconds"})
        addRow(QLatin1String(key));
    metricsTable_->resizeColumnToContents(0);
}

void KatanaExperimentVisualizer::showTraces(const KatanaEvaluation::Result& controller,
                                            const KatanaEvaluation::Result& baseline) {
    const QVector<QPointF> a = timeLine(controller), b = timeLine(baseline);
    controllerSeries_->replace(a);
    baselineSeries_->replace(b);
    double top = 100, end = 1;
    for (const QVector<QPointF>* line : {&a, &b})
        for (const QPointF& p : *line) {
            top = std::max(top, p.y());
            end = std::max(end, p.x());
        }
    time_->setRange(0, end);
    distance_->setRange(0, std::ceil(top / 100) * 100);
}

void KatanaExperimentVisualizer::showError(const QString& message) { errorLabel_->setMessage(message, context()); }
