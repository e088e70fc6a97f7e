#pragma once

#include "control/katana/KatanaEvaluation.h"
#include "gui/views/BasicSerializableVisualizer.h"
#include "gui/views/ErrorLine.h"

#include <QJsonObject>

class JobRunner;
class KatanaExperiment;
class QLabel;
class QPlainTextEdit;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QTableWidget;

namespace QtCharts {
class QChart;
class QLineSeries;
class QValueAxis;
}  // namespace QtCharts

// Runs a KatanaExperiment (§3.7: record reaching movements, train the
// kinematics graph with EM, evaluate the controller and the KDL baseline)
// on a worker thread and shows the metrics of both side by side and the
// tip's distance to the target over time for the first targets (Figs.
// 3.22/3.23). "targets" evaluates only the first targets, for a quick look
// (at first min(the evaluation's targets, 20)); fgcontrol-cli runs them all.
// The run works on a copy of the setup, so nothing in it changes: train in
// the trainer dock to keep trained factors. Cancel stops the run at its
// next check.
class KatanaExperimentVisualizer : public BasicSerializableVisualizer {
    Q_OBJECT
public:
    KatanaExperimentVisualizer(KatanaExperiment* experiment, EditorContext* context, QWidget* parentWidget);
    ~KatanaExperimentVisualizer() override;

    void serializableChanged(FWSerializable* serializable) override;

    bool start();
    void cancel();
    bool isRunning() const { return running_; }
    bool waitUntilIdle(int timeoutMs = 300000);
    bool runAndWait(int timeoutMs) override;

    const QJsonObject& shownMetrics() const { return metrics_; }
    // The table's value of a metric for the controller (column 1) or KDL (2).
    QString shownMetric(const QString& name, int column = 1) const;
    QString lastError() const { return errorLabel_->message(); }
    QSpinBox* targetsBox() const { return targets_; }
    int tracePoints() const;

signals:
    void experimentFinished(bool ok, const QString& message);

private:
    void ended(bool ok, const QString& message);
    void showResults();
    void showTraces(const KatanaEvaluation::Result& controller, const KatanaEvaluation::Result& baseline);
    void showError(const QString& message);
    void updateControls();
    KatanaExperiment* experiment() const;

    QLabel* title_;
    QSpinBox* targets_;
    QPushButton* run_;
    QPushButton* cancel_;
    QProgressBar* progress_;
    ErrorLine* errorLabel_;
    QTableWidget* metricsTable_;
    QtCharts::QChart* chart_;
    QtCharts::QLineSeries* controllerSeries_;
    QtCharts::QLineSeries* baselineSeries_;
    QtCharts::QValueAxis* time_;
    QtCharts::QValueAxis* distance_;
    QPlainTextEdit* log_;
    JobRunner* jobs_;
    bool running_ = false;
    bool targetsEdited_ = false;
    QJsonObject metrics_;
};
