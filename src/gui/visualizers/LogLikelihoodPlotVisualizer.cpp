#include "gui/visualizers/LogLikelihoodPlotVisualizer.h"

#include "gui/views/ViewRegistry.h"
#include "gui/views/ChartView.h"
#include "trainers/GraphTrainer.h"

#include <QVBoxLayout>
#include <QtCharts/QChart>
#include <QtCharts/QChartView>
#include <QtCharts/QLineSeries>
#include <QtCharts/QScatterSeries>
#include <QtCharts/QValueAxis>

#include <algorithm>
#include <cmath>

using namespace QtCharts;

REGISTER_VISUALIZER(GraphTrainer, LogLikelihoodPlotVisualizer, "loglikelihood", "Log-likelihood per round")

LogLikelihoodPlotVisualizer::LogLikelihoodPlotVisualizer(GraphTrainer* trainer, QWidget* parentWidget)
    : BasicSerializableVisualizer(trainer, parentWidget), chart_(new QChart), series_(new QLineSeries),
      points_(new QScatterSeries), rounds_(new QValueAxis), ll_(new QValueAxis) {
    series_->setName(tr("log-likelihood"));
    series_->setColor(QColor(0x30, 0x50, 0x90));
    points_->setColor(QColor(0x30, 0x50, 0x90));
    points_->setMarkerSize(6);
    chart_->addSeries(series_);
    chart_->addSeries(points_);
    chart_->addAxis(rounds_, Qt::AlignBottom);
    chart_->addAxis(ll_, Qt::AlignLeft);
    for (QXYSeries* s : {static_cast<QXYSeries*>(series_), static_cast<QXYSeries*>(points_)}) {
        s->attachAxis(rounds_);
        s->attachAxis(ll_);
    }
    rounds_->setTitleText(tr("round"));
    rounds_->setLabelFormat(QStringLiteral("%d"));
    ll_->setTitleText(tr("log-likelihood"));
    chart_->legend()->hide();
    chart_->setMargins(QMargins(2, 2, 2, 2));
    chart_->setAnimationOptions(QChart::NoAnimation);
    view_ = new ChartView(chart_, this, QSize(260, 180));
    getLayout()->addWidget(view_);
    refresh();
}

void LogLikelihoodPlotVisualizer::serializableChanged(FWSerializable* serializable) {
    (void)serializable;
    refresh();
}

int LogLikelihoodPlotVisualizer::pointCount() const { return series_->count(); }

void LogLikelihoodPlotVisualizer::refresh() {
    auto* trainer = dynamic_cast<GraphTrainer*>(getConnectedSerializable());
    if (!trainer) return;
    const std::vector<double>& history = trainer->logLikelihoodHistory();
    QVector<QPointF> pts;
    pts.reserve(static_cast<int>(history.size()));
    double lo = 0, hi = 0;
    bool any = false;
    for (std::size_t i = 0; i < history.size(); ++i) {
        const double v = history[i];
        pts.append(QPointF(static_cast<double>(i + 1), v));
        if (!std::isfinite(v)) continue;
        lo = any ? std::min(lo, v) : v;
        hi = any ? std::max(hi, v) : v;
        any = true;
    }
    series_->replace(pts);
    points_->replace(pts.size() <= 200 ? pts : QVector<QPointF>());
    const double pad = any ? std::max(1e-9, (hi - lo) * 0.05) : 1.0;
    ll_->setRange(any ? lo - pad : -1.0, any ? hi + pad : 0.0);
    ll_->applyNiceNumbers();
    // Whole rounds on the axis: ticks every 1, 2, 5, 10, ... rounds from round 1.
    const double n = std::max<double>(2, static_cast<double>(history.size()));
    rounds_->setRange(1, n);
    double interval = 1;
    for (const double step : {1.0, 2.0, 5.0}) {
        interval = step;
        if (n / step <= 10) break;
    }
    while (n / interval > 10) interval *= 10;
    rounds_->setTickType(QValueAxis::TicksDynamic);
    rounds_->setTickAnchor(1);
    rounds_->setTickInterval(interval);
    chart_->setTitle(tr("%1: log-likelihood per round (%2 rounds)").arg(trainer->name()).arg(history.size()));
}
