#pragma once

#include "gui/jobs/JobRunner.h"

#include "control/PendulumEvaluation.h"
#include "gui/views/BasicSerializableVisualizer.h"
#include "gui/views/ErrorLine.h"

#include <QJsonObject>

#include <atomic>
#include <memory>

class PendulumExperiment;
struct ExperimentOutcome;
class QLabel;
class QPlainTextEdit;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QTableWidget;

namespace QtCharts {
class QChart;
class QChartView;
class QLineSeries;
class QValueAxis;
}  // namespace QtCharts

// Runs a PendulumExperiment (explore, train, evaluate against PID; §3.2.8)
// on a worker thread and shows its log, its metrics and the deviation from
// the target over time (Fig. 3.7) for the controller and the PID baseline.
// The run works on a copy of the setup (like the trainer dock), so the
// window stays responsive and the setup itself is not changed: train in the
// trainer dock to keep trained factors. Cancel stops the run at its next
// check; an FWError is shown in the view and the status bar.
class ExperimentVisualizer : public BasicSerializableVisualizer {
    Q_OBJECT
public:
    ExperimentVisualizer(PendulumExperiment* experiment, QWidget* parentWidget);
    ~ExperimentVisualizer() override;

    bool start();
    void cancel();
    bool isRunning() const { return running_; }
    bool waitUntilIdle(int timeoutMs = 120000);
    void serializableChanged(FWSerializable* serializable) override;

    const QJsonObject& shownMetrics() const { return metrics_; }
    int deviationPoints() const;
    QString lastError() const { return errorLabel_->message(); }

signals:
    void experimentFinished(bool ok, const QString& message);

private:
    void delivered(const struct ExperimentOutcome& out);
    void ended(bool ok, const QString& message);
    void appendLog(const QString& line);
    void showResults();
    void showError(const QString& message);

    // The evaluation's number of targets, edited here as in the properties
    // window (undoable).
    void setTargetCount(int targets);
    void showTargetCount();

    QPushButton* run_;
    QPushButton* cancel_;
    QSpinBox* targets_;
    QProgressBar* progress_;
    QTableWidget* metricsTable_;
    QPlainTextEdit* log_;
    ErrorLine* errorLabel_;
    QtCharts::QChart* chart_;
    QtCharts::QChartView* view_;
    QtCharts::QLineSeries* controllerSeries_;
    QtCharts::QLineSeries* pidSeries_;
    QtCharts::QValueAxis* time_;
    QtCharts::QValueAxis* deviation_;

    JobRunner* jobs_ = nullptr;  // made at the first run (the context is set after construction)
    bool running_ = false;
    QJsonObject metrics_;
};
