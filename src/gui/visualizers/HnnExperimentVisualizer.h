#pragma once

#include "gui/views/BasicSerializableVisualizer.h"
#include "gui/views/ErrorLine.h"

#include <QJsonObject>

class HnnExperiment;
class HnnPenaltyChart;
class JobRunner;
class QLabel;
class QPlainTextEdit;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QTableWidget;

// Runs an HnnExperiment (§4.6: many worlds, an HNN trained from scratch on
// each) on worker threads and shows the averaged path-penalty curves
// (Figs. 4.8/4.9) and the metrics: final_penalty, median_penalty, runs,
// runs_converged, the final penalty per goal distance.
//
// "worlds" runs only the first worlds of the experiment, for a quick look
// (at first min(the experiment's worlds, 8)); fgcontrol-cli runs them all.
// The run works on a copy of the setup (JobRunner), so nothing in the setup
// changes; Cancel stops it at the next step of every world.
class HnnExperimentVisualizer : public BasicSerializableVisualizer {
    Q_OBJECT
public:
    HnnExperimentVisualizer(HnnExperiment* experiment, EditorContext* context, QWidget* parentWidget);
    ~HnnExperimentVisualizer() override;

    void serializableChanged(FWSerializable* serializable) override;

    bool start();
    void cancel();
    bool isRunning() const { return running_; }
    bool waitUntilIdle(int timeoutMs = 120000);
    bool runAndWait(int timeoutMs) override;

    const QJsonObject& shownMetrics() const { return metrics_; }
    // The metrics table's value for a metric ("" when not shown).
    QString shownMetric(const QString& name) const;
    QString lastError() const { return errorLabel_->message(); }
    QSpinBox* worldsBox() const { return worlds_; }
    QProgressBar* progressBar() const { return progress_; }
    HnnPenaltyChart* chart() const { return chart_; }

signals:
    void experimentFinished(bool ok, const QString& message);

private:
    void ended(bool ok, const QString& message);
    void showResults();
    void showError(const QString& message);
    void updateControls();
    HnnExperiment* experiment() const;

    QLabel* title_;
    QSpinBox* worlds_;
    QPushButton* run_;
    QPushButton* cancel_;
    QProgressBar* progress_;
    ErrorLine* errorLabel_;
    QTableWidget* metricsTable_;
    HnnPenaltyChart* chart_;
    QPlainTextEdit* log_;

    JobRunner* jobs_;
    bool running_ = false;
    bool worldsEdited_ = false;
    int worldsAsked_ = 0;
    QJsonObject metrics_;
};
