#include "gui/visualizers/HnnExperimentVisualizer.h"

#include "control/hnn/HnnExperiment.h"
#include "control/hnn/PathPenalty.h"
#include "framework/FWError.h"
#include "framework/FWRoot.h"
#include "gui/app/EditorContext.h"
#include "gui/jobs/JobRunner.h"
#include "gui/views/ViewRegistry.h"
#include "gui/visualizers/HnnPenaltyChart.h"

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
#include <QThread>
#include <QVBoxLayout>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <memory>

REGISTER_VISUALIZER(HnnExperiment, HnnExperimentVisualizer, "experiment",
                    "HNN experiment (run, path-penalty curves, metrics)")

namespace {
constexpr int quickLookWorlds = 8;

QString formatValue(const QJsonValue& v) {
    if (v.isDouble()) return QString::number(v.toDouble(), 'g', 6);
    if (v.isNull()) return QStringLiteral("—");
    if (v.isBool()) return v.toBool() ? QStringLiteral("true") : QStringLiteral("false");
    if (v.isString()) return v.toString();
    if (v.isArray()) return QCoreApplication::translate("HnnExperimentVisualizer", "%1 values").arg(v.toArray().size());
    return QString();
}

// A penalty in the metrics: a number, or a string for what JSON cannot hold.
double penaltyOf(const QJsonValue& v) {
    if (v.isDouble()) return v.toDouble();
    const QString s = v.toString();
    if (s == QLatin1String("inf") || s == QLatin1String("Infinity")) return std::numeric_limits<double>::infinity();
    return std::nan("");
}
}  // namespace

HnnExperimentVisualizer::HnnExperimentVisualizer(HnnExperiment* experiment, EditorContext* context,
                                                 QWidget* parentWidget)
    : BasicSerializableVisualizer(experiment, parentWidget), title_(new QLabel), worlds_(new QSpinBox),
      run_(new QPushButton(tr("Run"))), cancel_(new QPushButton(tr("Cancel"))), progress_(new QProgressBar),
      errorLabel_(new ErrorLine(QStringLiteral("experimentError"))), metricsTable_(new QTableWidget(0, 2)),
      chart_(new HnnPenaltyChart(tr("Mean path penalty by goal distance"), this)), log_(new QPlainTextEdit),
      jobs_(new JobRunner(context, this)) {
    setContext(context);
    run_->setObjectName(QStringLiteral("runHnnExperiment"));
    cancel_->setObjectName(QStringLiteral("cancelHnnExperiment"));
    worlds_->setObjectName(QStringLiteral("experimentWorlds"));
    worlds_->setPrefix(tr("worlds: "));
    worlds_->setToolTip(tr("Run the first this many worlds of the experiment (a quick look)"));
    progress_->setObjectName(QStringLiteral("experimentProgress"));
    progress_->setRange(0, 1);
    progress_->setValue(0);
    progress_->setFormat(tr("%v of %m worlds"));
    metricsTable_->setObjectName(QStringLiteral("experimentMetrics"));
    metricsTable_->setHorizontalHeaderLabels({tr("metric"), tr("value")});
    metricsTable_->horizontalHeader()->setStretchLastSection(true);
    metricsTable_->verticalHeader()->hide();
    metricsTable_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    metricsTable_->setMinimumHeight(120);
    chart_->setObjectName(QStringLiteral("experimentChart"));
    log_->setObjectName(QStringLiteral("experimentLog"));
    log_->setReadOnly(true);
    log_->setMaximumBlockCount(500);
    log_->setMaximumHeight(70);
    title_->setWordWrap(true);

    getLayout()->addWidget(title_);
    auto* row = new QHBoxLayout;
    row->addWidget(worlds_);
    row->addWidget(run_);
    row->addWidget(cancel_);
    row->addWidget(progress_, 1);
    getLayout()->addLayout(row);
    getLayout()->addWidget(errorLabel_);
    getLayout()->addWidget(chart_, 1);
    getLayout()->addWidget(metricsTable_);
    getLayout()->addWidget(log_);

    connect(run_, &QPushButton::clicked, this, [this] { start(); });
    connect(cancel_, &QPushButton::clicked, this, &HnnExperimentVisualizer::cancel);
    connect(worlds_, QOverload<int>::of(&QSpinBox::valueChanged), this, [this] { worldsEdited_ = true; });
    connect(jobs_, &JobRunner::progress, this, [this](int done, double) {
        if (running_) progress_->setValue(done);
    });
    connect(jobs_, &JobRunner::finished, this, &HnnExperimentVisualizer::ended);
    if (experiment) metrics_ = experiment->metrics();
    updateControls();
    showResults();
}

HnnExperimentVisualizer::~HnnExperimentVisualizer() { disconnect(jobs_, nullptr, this, nullptr); }

HnnExperiment* HnnExperimentVisualizer::experiment() const {
    return dynamic_cast<HnnExperiment*>(getConnectedSerializable());
}

void HnnExperimentVisualizer::serializableChanged(FWSerializable* serializable) {
    (void)serializable;
    updateControls();
}

void HnnExperimentVisualizer::updateControls() {
    HnnExperiment* e = experiment();
    if (!e) return;
    {
        const QSignalBlocker block(worlds_);
        worlds_->setRange(1, e->worlds());
        if (!worldsEdited_) worlds_->setValue(std::min(e->worlds(), quickLookWorlds));
    }
    QStringList levels;
    for (int n : e->levels()) levels << QString::number(n);
    title_->setText(tr("<b>%1</b> — %2 worlds, levels %3, %4 steps each, evaluated every %5")
                        .arg(e->name().toHtmlEscaped())
                        .arg(e->worlds())
                        .arg(levels.join(QStringLiteral(", ")))
                        .arg(e->trainingSteps())
                        .arg(e->evaluationInterval()) +
                    (e->description().isEmpty() ? QString() : QStringLiteral("<br>") + e->description().toHtmlEscaped()));
    run_->setEnabled(!running_);
    worlds_->setEnabled(!running_);
    cancel_->setEnabled(running_);
}

bool HnnExperimentVisualizer::start() {
    HnnExperiment* e = experiment();
    if (!e || running_) return false;
    std::shared_ptr<FWRoot> copy;
    const qint64 id = e->id();
    try {
        if (!e->world()) throw FWError("the experiment has no world to run on", e->errorLocation("world"));
        copy = JobRunner::copySetup(e, QStringLiteral("(experiment copy)"));
        if (!dynamic_cast<HnnExperiment*>(copy->findById(id))) throw FWError("the experiment could not be copied");
    } catch (const FWError& x) {
        showError(tr("Cannot run '%1': %2").arg(e->name(), QString::fromStdString(x.what())));
        emit experimentFinished(false, errorLabel_->message());
        return false;
    }
    showError(QString());
    log_->clear();
    running_ = true;
    worldsAsked_ = std::min(worlds_->value(), e->worlds());
    progress_->setRange(0, worldsAsked_);
    progress_->setValue(0);
    updateControls();
    if (context()) context()->showStatus(tr("Running '%1' on %2 worlds…").arg(e->name()).arg(worldsAsked_));

    QPointer<HnnExperimentVisualizer> self(this);
    JobRunner* runner = jobs_;  // outlives the step: its destructor waits for it
    const int count = worldsAsked_;
    JobRunner::Job job;
    job.title = tr("Experiment '%1'").arg(e->name());
    job.cancel = JobRunner::Cancel::FinishStep;  // the worlds stop at their next step
    job.step = [copy, id, self, runner, count, this](const std::atomic<bool>& cancel) -> JobRunner::Delivery {
        auto* x = dynamic_cast<HnnExperiment*>(copy->findById(id));
        HnnExperiment::RunOptions options;
        options.firstWorlds = count;
        // Leave a core to the window.
        options.threads = std::max(1, QThread::idealThreadCount() - 1);
        auto done = std::make_shared<std::atomic<int>>(0);
        options.finished = [done, runner](int, const NavigationGraph&, const HnnRunResult&) {
            runner->reportProgress(++*done, 0);
        };
        x->run(
            options,
            [self](const QString& line) {
                QMetaObject::invokeMethod(
                    QCoreApplication::instance(),
                    [self, line] {
                        if (self) self->log_->appendPlainText(line);
                    },
                    Qt::QueuedConnection);
            },
            &cancel);
        const QJsonObject metrics = x->metrics();
        return [this, metrics] {
            metrics_ = metrics;
            progress_->setValue(progress_->maximum());
            showResults();
        };
    };
    jobs_->start(std::move(job));
    return true;
}

void HnnExperimentVisualizer::cancel() {
    if (!running_) return;
    jobs_->cancel();
    cancel_->setEnabled(false);
}

bool HnnExperimentVisualizer::waitUntilIdle(int timeoutMs) { return jobs_->waitUntilIdle(timeoutMs) && !running_; }

bool HnnExperimentVisualizer::runAndWait(int timeoutMs) {
    return start() && waitUntilIdle(timeoutMs) && errorLabel_->message().isEmpty();
}

void HnnExperimentVisualizer::ended(bool ok, const QString& message) {
    running_ = false;
    updateControls();
    if (!ok) {
        showError(jobs_->cancelRequested() ? tr("Experiment cancelled; nothing to show")
                                           : tr("Experiment stopped: %1").arg(message));
        emit experimentFinished(false, errorLabel_->message());
        return;
    }
    const QString done = tr("Experiment done: %1 of %2 runs converged, final penalty %3")
                             .arg(metrics_.value(QStringLiteral("runs_converged")).toInt())
                             .arg(metrics_.value(QStringLiteral("runs")).toInt())
                             .arg(formatValue(metrics_.value(QStringLiteral("final_penalty"))));
    log_->appendPlainText(done);
    if (context()) context()->showStatus(done);
    emit experimentFinished(true, done);
}

QString HnnExperimentVisualizer::shownMetric(const QString& name) const {
    for (int r = 0; r < metricsTable_->rowCount(); ++r)
        if (metricsTable_->item(r, 0) && metricsTable_->item(r, 0)->text() == name)
            return metricsTable_->item(r, 1) ? metricsTable_->item(r, 1)->text() : QString();
    return QString();
}

void HnnExperimentVisualizer::showResults() {
    metricsTable_->setRowCount(0);
    auto addRow = [this](const QString& name, const QString& value) {
        const int row = metricsTable_->rowCount();
        metricsTable_->insertRow(row);
        metricsTable_->setItem(row, 0, new QTableWidgetItem(name));
        metricsTable_->setItem(row, 1, new QTableWidgetItem(value));
    };
    // The headline figures first, then the per-distance finals and the rest.
    const QStringList first = {QStringLiteral("final_penalty"), QStringLiteral("median_penalty"),
                               QStringLiteral("runs"), QStringLiteral("runs_converged")};
    for (const QString& key : first)
        if (metrics_.contains(key)) addRow(key, formatValue(metrics_.value(key)));
    const QJsonObject byDistance = metrics_.value(QStringLiteral("final_penalty_by_distance")).toObject();
    for (const DistanceGroup& g : distanceGroups())
        if (byDistance.contains(QLatin1String(g.key)))
            addRow(tr("final_penalty, distance %1").arg(QLatin1String(g.key)),
                   formatValue(byDistance.value(QLatin1String(g.key))));
    for (const QString& key : {QStringLiteral("training_steps"), QStringLiteral("seconds")})
        if (metrics_.contains(key)) addRow(key, formatValue(metrics_.value(key)));
    metricsTable_->resizeColumnToContents(0);

    chart_->clear();
    const QJsonObject curves = metrics_.value(QStringLiteral("penalty_curves")).toObject();
    const QJsonArray steps = curves.value(QStringLiteral("steps")).toArray();
    const std::vector<DistanceGroup>& groups = distanceGroups();
    for (int e = 0; e < steps.size(); ++e) {
        std::vector<double> means(groups.size(), std::nan(""));
        for (std::size_t g = 0; g < groups.size(); ++g) {
            const QJsonArray curve = curves.value(QLatin1String(groups[g].key)).toArray();
            if (e < curve.size()) means[g] = penaltyOf(curve.at(e));
        }
        chart_->append(steps.at(e).toDouble(), means);
    }
}

void HnnExperimentVisualizer::showError(const QString& message) {
    errorLabel_->setMessage(message, context());
}
