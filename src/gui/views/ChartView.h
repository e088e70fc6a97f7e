#pragma once

#include <QtCharts/QChartView>

// The chart view every visualizer uses: antialiased, and never narrower or
// shorter than its axis titles. Qt Charts elides an axis title that is
// longer than the plot beside it ("path pen…" in a small dock), so the view
// raises its minimum size until each title fits whole.
class ChartView : public QtCharts::QChartView {
public:
    ChartView(QtCharts::QChart* chart, QWidget* parent, const QSize& minimum);

    // The axis titles that the plot area is too short for, with the pixels
    // missing; empty when every title fits (tests, and fitAxisTitles).
    struct Shortfall {
        int width = 0;
        int height = 0;
    };
    Shortfall axisTitleShortfall() const;

private:
    void fitAxisTitles();
};
