#pragma once

#include "gui/views/BasicSerializableVisualizer.h"

#include <QTimer>

class DataModel;
class QLabel;
class QScrollBar;
class QSpinBox;

namespace QtCharts {
class QChart;
class QChartView;
class QLineSeries;
class QValueAxis;
}  // namespace QtCharts

// A DataModel's recorded trace as a Qt Charts line plot: one series per
// quantity over the time steps. It shows a window of the last N steps
// (the spin box; the mouse wheel zooms) that follows the recording while the
// scroll bar is at its end; scrolling back shows older steps. It updates as
// recording appends (coalesced notifications plus a slow poll, since a
// trace may grow without a notification).
class TracePlotVisualizer : public BasicSerializableVisualizer {
    Q_OBJECT
public:
    static constexpr int pollIntervalMs = 200;

    TracePlotVisualizer(DataModel* model, QWidget* parentWidget);

    void serializableChanged(FWSerializable* serializable) override;

    void setWindowSteps(int steps);
    int windowSteps() const;
    // The first step shown; -1 = follow the end of the trace.
    void setFirstStep(int step);
    int firstShownStep() const { return firstShown_; }

    // Tests: series per quantity, and their lengths.
    int seriesCount() const { return static_cast<int>(series_.size()); }
    int seriesLength(int quantity) const;
    double seriesValue(int quantity, int point) const;
    void refresh();

protected:
    void wheelEvent(QWheelEvent* event) override;

private:
    void rebuildSeries();

    QtCharts::QChart* chart_;
    QtCharts::QChartView* view_;
    QtCharts::QValueAxis* steps_;
    QtCharts::QValueAxis* values_;
    std::vector<QtCharts::QLineSeries*> series_;
    QStringList shownQuantities_;
    QSpinBox* window_;
    QScrollBar* scroll_;
    QLabel* info_;
    QTimer poll_;
    int lastSteps_ = -1;
    int firstShown_ = 0;
    bool follow_ = true;
};
