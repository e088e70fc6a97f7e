#include "gui/views/ChartView.h"

#include <QFontMetrics>
#include <QTimer>
#include <QtCharts/QAbstractAxis>
#include <QtCharts/QChart>

#include <algorithm>
#include <cmath>

using namespace QtCharts;

namespace {
// Qt Charts keeps a little of the plot's length free around a title.
constexpr int titlePadding = 8;
}  // namespace

ChartView::ChartView(QChart* chart, QWidget* parent, const QSize& minimum) : QChartView(chart, parent) {
    setRenderHint(QPainter::Antialiasing);
    setMinimumSize(minimum);
    // After the chart's layout has settled: the plot area is reported while
    // the chart is still being laid out.
    connect(chart, &QChart::plotAreaChanged, this, [this] { QTimer::singleShot(0, this, &ChartView::fitAxisTitles); });
}

ChartView::Shortfall ChartView::axisTitleShortfall() const {
    Shortfall missing;
    const QRectF plot = chart()->plotArea();
    if (plot.isEmpty()) return missing;
    for (QAbstractAxis* axis : chart()->axes()) {
        if (!axis->isVisible() || !axis->isTitleVisible() || axis->titleText().isEmpty()) continue;
        const int length = QFontMetrics(axis->titleFont()).horizontalAdvance(axis->titleText()) + titlePadding;
        if (axis->orientation() == Qt::Vertical)
            missing.height = std::max(missing.height, length - static_cast<int>(std::floor(plot.height())));
        else
            missing.width = std::max(missing.width, length - static_cast<int>(std::floor(plot.width())));
    }
    return missing;
}

void ChartView::fitAxisTitles() {
    // Growing changes the plot area, which calls this again: it stops once
    // every title fits.
    const Shortfall missing = axisTitleShortfall();
    // The chart fills the viewport; the frame comes on top.
    const QSizeF chartSize = chart()->size();
    const int frameWidth = width() - viewport()->width(), frameHeight = height() - viewport()->height();
    if (missing.width > 0)
        setMinimumWidth(std::max(minimumWidth(), static_cast<int>(std::ceil(chartSize.width())) + frameWidth + missing.width));
    if (missing.height > 0)
        setMinimumHeight(
            std::max(minimumHeight(), static_cast<int>(std::ceil(chartSize.height())) + frameHeight + missing.height));
}
