#include "gui/visualizers/HnnPenaltyChart.h"
#include "gui/views/ChartView.h"

#include "control/hnn/PathPenalty.h"

#include <QGraphicsLayout>
#include <QVBoxLayout>
#include <QtCharts/QChart>
#include <QtCharts/QChartView>
#include <QtCharts/QLegendMarker>
#include <QtCharts/QLineSeries>
#include <QtCharts/QLogValueAxis>
#include <QtCharts/QValueAxis>

#include <algorithm>
#include <cmath>

using namespace QtCharts;

namespace {
// One colour per group, from near (light) to far (dark), as in the figures.
const QColor groupColours[] = {QColor(0x9e, 0xca, 0xe1), QColor(0x6b, 0xae, 0xd6), QColor(0x42, 0x92, 0xc6),
                               QColor(0x21, 0x71, 0xb5), QColor(0x08, 0x51, 0x9c), QColor(0x08, 0x30, 0x6b),
                               QColor(0x6a, 0x1b, 0x9a)};
}  // namespace

HnnPenaltyChart::HnnPenaltyChart(const QString& title, QWidget* parent)
    : QWidget(parent), chart_(new QChart), steps_(new QValueAxis), penalty_(new QLogValueAxis) {
    const std::vector<DistanceGroup>& groups = distanceGroups();
    chart_->addAxis(steps_, Qt::AlignBottom);
    chart_->addAxis(penalty_, Qt::AlignLeft);
    for (std::size_t g = 0; g < groups.size(); ++g) {
        auto* s = new QLineSeries;
        // The chart's title says "by goal distance"; the legend gives the
        // range alone, so that it fits a narrow dock.
        s->setName(QString::fromLatin1(groups[g].key));
        QPen pen(groupColours[std::min<std::size_t>(g, std::size(groupColours) - 1)], 2);
        s->setPen(pen);
        s->setPointsVisible(false);
        chart_->addSeries(s);
        s->attachAxis(steps_);
        s->attachAxis(penalty_);
        series_.push_back(s);
    }
    steps_->setTitleText(tr("training steps"));
    steps_->setLabelFormat(QStringLiteral("%.0f"));
    steps_->setTickCount(5);
    penalty_->setTitleText(tr("path penalty"));
    penalty_->setBase(10);
    penalty_->setLabelFormat(QStringLiteral("%g"));
    penalty_->setMinorTickCount(8);
    chart_->setTitle(title);
    chart_->legend()->setAlignment(Qt::AlignBottom);
    QFont small = chart_->legend()->font();
    small.setPointSizeF(std::max(6.0, small.pointSizeF() * 0.85));
    chart_->legend()->setFont(small);
    chart_->setMargins(QMargins(2, 2, 2, 2));
    chart_->setAnimationOptions(QChart::NoAnimation);
    view_ = new ChartView(chart_, this, QSize(320, 260));
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(view_);
    clear();
}

double HnnPenaltyChart::shown(double penalty) {
    if (std::isnan(penalty)) return penalty;
    return std::clamp(penalty, 1.0, maximumShown);
}

void HnnPenaltyChart::clear() {
    for (QLineSeries* s : series_) s->clear();
    rescale();
}

void HnnPenaltyChart::append(double step, const std::vector<double>& groupMeans) {
    for (std::size_t g = 0; g < series_.size() && g < groupMeans.size(); ++g) {
        const double y = shown(groupMeans[g]);
        if (!std::isnan(y)) series_[g]->append(step, y);
    }
    rescale();
}

void HnnPenaltyChart::truncateAfter(double step) {
    for (QLineSeries* s : series_) {
        QVector<QPointF> kept;
        for (const QPointF& p : s->pointsVector())
            if (p.x() <= step) kept.append(p);
        if (kept.size() != s->count()) s->replace(kept);
    }
    rescale();
}

void HnnPenaltyChart::rescale() {
    double first = 0, last = 1, top = 2;
    bool any = false;
    bool legendChanged = false;
    for (QLineSeries* s : series_) {
        // Groups the world has no pair of stay out of the legend.
        const bool used = s->count() > 0;
        const QList<QLegendMarker*> markers = chart_->legend()->markers(s);
        for (QLegendMarker* m : markers)
            if (m->isVisible() != used) {
                m->setVisible(used);
                legendChanged = true;
            }
        for (const QPointF& p : s->pointsVector()) {
            if (!any) first = last = p.x();
            first = std::min(first, p.x());
            last = std::max(last, p.x());
            top = std::max(top, p.y());
            any = true;
        }
    }
    // From 0 to the last step rounded up to a round number, ticks at a
    // round interval: 70000 steps get ticks every 10000.
    first = std::min(first, 0.0);
    if (!any || last <= first) last = first + 1;
    const double unit = std::pow(10.0, std::floor(std::log10(last - first)));
    double end = first;
    for (double m : {1.0, 1.2, 1.5, 2.0, 2.5, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 10.0})
        if (first + m * unit >= last - 1e-9 * unit) {
            end = first + m * unit;
            break;
        }
    int intervals = 4;
    for (double tick : {2 * unit, unit, unit / 2, unit / 4, unit / 5, unit / 10, unit / 20}) {
        const double n = (end - first) / tick;
        if (std::abs(n - std::round(n)) < 1e-6 && n > 3.5 && n < 10.5) {
            intervals = static_cast<int>(std::lround(n));
            break;
        }
    }
    // Qt Charts lays the legend out again only when its size changes, not
    // when a marker appears.
    if (legendChanged && chart_->legend()->layout()) chart_->legend()->layout()->invalidate();
    steps_->setRange(first, end);
    steps_->setTickCount(intervals + 1);
    // Up to the power of ten at or above the largest value shown.
    penalty_->setRange(1, std::min(maximumShown, std::pow(10.0, std::ceil(std::log10(top) - 1e-9))));
}

int HnnPenaltyChart::seriesCount() const { return static_cast<int>(series_.size()); }

int HnnPenaltyChart::pointCount(int group) const {
    return group >= 0 && group < seriesCount() ? series_[static_cast<std::size_t>(group)]->count() : 0;
}

double HnnPenaltyChart::lastShown(int group) const {
    if (pointCount(group) == 0) return std::nan("");
    const QLineSeries* s = series_[static_cast<std::size_t>(group)];
    return s->at(s->count() - 1).y();
}

QString HnnPenaltyChart::xTitle() const { return steps_->titleText(); }
QString HnnPenaltyChart::yTitle() const { return penalty_->titleText(); }
