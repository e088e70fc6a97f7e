#pragma once

#include <QWidget>

#include <vector>

namespace QtCharts {
class QChart;
class QChartView;
class QLineSeries;
class QLogValueAxis;
class QValueAxis;
}  // namespace QtCharts

// The path-penalty curves of Figs. 4.8 and 4.9: one line per goal-distance
// group (1, 2, 3-4, 5-8, 9-12, 13-16 and, for mazes, 17+) over the training
// steps. The y axis is logarithmic, and penalties are clamped to
// [1, maximumShown] (a pair the policy never reaches counts as the top), so
// that an early 1e6 does not flatten the curves once they approach 1.
// Used by the HNN trainer dock (live) and the experiment view (averages).
class HnnPenaltyChart : public QWidget {
    Q_OBJECT
public:
    static constexpr double maximumShown = 1e6;

    explicit HnnPenaltyChart(const QString& title, QWidget* parent = nullptr);

    void clear();
    // One evaluation: per-group means (distanceGroups() order; NaN = the
    // world has no such pair, skipped).
    void append(double step, const std::vector<double>& groupMeans);
    // Keeps the points at or before `step` (after an undo).
    void truncateAfter(double step);

    // The displayed (clamped) value for a penalty; NaN stays NaN.
    static double shown(double penalty);

    int seriesCount() const;
    int pointCount(int group) const;
    double lastShown(int group) const;
    QString xTitle() const;
    QString yTitle() const;
    bool logarithmic() const { return true; }
    QtCharts::QChart* chart() const { return chart_; }

private:
    void rescale();

    QtCharts::QChart* chart_;
    QtCharts::QChartView* view_;
    std::vector<QtCharts::QLineSeries*> series_;  // per distance group
    QtCharts::QValueAxis* steps_;
    QtCharts::QLogValueAxis* penalty_;
};
