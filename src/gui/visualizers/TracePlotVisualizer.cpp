#include "gui/visualizers/TracePlotVisualizer.h"

#include "datasources/DataModel.h"
#include "gui/views/ViewRegistry.h"
#include "gui/views/ChartView.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QScrollBar>
#include <QSpinBox>
#include <QVBoxLayout>
#include <QWheelEvent>
#include <QtCharts/QChart>
#include <QtCharts/QChartView>
#include <QtCharts/QLineSeries>
#include <QtCharts/QValueAxis>

#include <algorithm>
#include <cmath>

using namespace QtCharts;

REGISTER_VISUALIZER(DataModel, TracePlotVisualizer, "trace", "Trace plot")

TracePlotVisualizer::TracePlotVisualizer(DataModel* model, QWidget* parentWidget)
    : BasicSerializableVisualizer(model, parentWidget), chart_(new QChart), steps_(new QValueAxis),
      values_(new QValueAxis), window_(new QSpinBox), scroll_(new QScrollBar(Qt::Horizontal)), info_(new QLabel) {
    // Status lines wrap rather than widen the dock as their text changes.
    info_->setWordWrap(true);
    chart_->addAxis(steps_, Qt::AlignBottom);
    chart_->addAxis(values_, Qt::AlignLeft);
    steps_->setTitleText(tr("time step"));
    steps_->setLabelFormat(QStringLiteral("%d"));
    chart_->legend()->setAlignment(Qt::AlignBottom);
    chart_->setMargins(QMargins(2, 2, 2, 2));
    chart_->setAnimationOptions(QChart::NoAnimation);
    view_ = new ChartView(chart_, this, QSize(300, 180));
    window_->setObjectName(QStringLiteral("traceWindow"));
    window_->setRange(10, 1000000);
    window_->setValue(500);
    window_->setSingleStep(50);
    window_->setPrefix(tr("last "));
    window_->setSuffix(tr(" steps"));
    scroll_->setObjectName(QStringLiteral("traceScroll"));
    info_->setObjectName(QStringLiteral("traceInfo"));

    getLayout()->addWidget(view_, 1);
    getLayout()->addWidget(scroll_);
    auto* row = new QHBoxLayout;
    row->addWidget(window_);
    row->addWidget(info_, 1);
    getLayout()->addLayout(row);

    connect(window_, QOverload<int>::of(&QSpinBox::valueChanged), this, [this] { refresh(); });
    connect(scroll_, &QScrollBar::valueChanged, this, [this](int v) {
        follow_ = v >= scroll_->maximum();
        firstShown_ = v;
        refresh();
    });
    poll_.setInterval(pollIntervalMs);
    connect(&poll_, &QTimer::timeout, this, [this] {
        auto* m = dynamic_cast<DataModel*>(getConnectedSerializable());
        if (m && m->recordedSteps() != lastSteps_) refresh();
    });
    poll_.start();
    refresh();
}

void TracePlotVisualizer::serializableChanged(FWSerializable* serializable) {
    (void)serializable;
    refresh();
}

void TracePlotVisualizer::setWindowSteps(int steps) { window_->setValue(steps); }
int TracePlotVisualizer::windowSteps() const { return window_->value(); }

void TracePlotVisualizer::setFirstStep(int step) {
    if (step < 0) {
        follow_ = true;
    } else {
        follow_ = false;
        firstShown_ = step;
    }
    refresh();
}

int TracePlotVisualizer::seriesLength(int quantity) const {
    if (quantity < 0 || quantity >= seriesCount()) return -1;
    return series_[static_cast<std::size_t>(quantity)]->count();
}

double TracePlotVisualizer::seriesValue(int quantity, int point) const {
    if (quantity < 0 || quantity >= seriesCount()) return std::nan("");
    QLineSeries* s = series_[static_cast<std::size_t>(quantity)];
    return point >= 0 && point < s->count() ? s->at(point).y() : std::nan("");
}

void TracePlotVisualizer::wheelEvent(QWheelEvent* event) {
    const int delta = event->angleDelta().y();
    if (delta == 0) return;
    const double factor = delta > 0 ? 0.8 : 1.25;  // wheel up zooms in
    setWindowSteps(std::max(10, static_cast<int>(std::lround(windowSteps() * factor))));
    event->accept();
}

void TracePlotVisualizer::rebuildSeries() {
    auto* model = dynamic_cast<DataModel*>(getConnectedSerializable());
    for (QLineSeries* s : series_) {
        chart_->removeSeries(s);
        delete s;
    }
    series_.clear();
    shownQuantities_ = model ? model->quantities() : QStringList();
    for (const QString& q : shownQuantities_) {
        auto* s = new QLineSeries;
        s->setName(q);
        chart_->addSeries(s);
        s->attachAxis(steps_);
        s->attachAxis(values_);
        series_.push_back(s);
    }
}

void TracePlotVisualizer::refresh() {
    auto* model = dynamic_cast<DataModel*>(getConnectedSerializable());
    if (!model) return;
    if (model->quantities() != shownQuantities_) rebuildSeries();
    const int total = model->recordedSteps();
    lastSteps_ = total;
    const int window = windowSteps();
    const int maxFirst = std::max(0, total - window);
    if (follow_) firstShown_ = maxFirst;
    firstShown_ = std::clamp(firstShown_, 0, maxFirst);
    const int last = std::min(total, firstShown_ + window);  // exclusive
    {
        const QSignalBlocker block(scroll_);
        scroll_->setRange(0, maxFirst);
        scroll_->setPageStep(window);
        scroll_->setValue(firstShown_);
    }
    const std::size_t columns = static_cast<std::size_t>(std::max(0, static_cast<int>(shownQuantities_.size())));
    double lo = 0, hi = 0;
    bool any = false;
    for (std::size_t c = 0; c < series_.size() && c < columns; ++c) {
        QVector<QPointF> pts;
        pts.reserve(last - firstShown_);
        for (int step = firstShown_; step < last; ++step) {
            const double v = model->recorded(step, static_cast<int>(c));
            pts.append(QPointF(step, v));
            if (!std::isfinite(v)) continue;
            lo = any ? std::min(lo, v) : v;
            hi = any ? std::max(hi, v) : v;
            any = true;
        }
        series_[c]->replace(pts);
    }
    const double pad = any ? std::max(1e-9, (hi - lo) * 0.05) : 1.0;
    values_->setRange(any ? lo - pad : 0.0, any ? hi + pad : 1.0);
    values_->applyNiceNumbers();
    steps_->setRange(firstShown_, std::max(firstShown_ + 1, firstShown_ + window - 1));
    chart_->setTitle(tr("%1: recorded trace").arg(model->name()));
    info_->setText(total == 0 ? tr("nothing recorded yet")
                              : tr("steps %1–%2 of %3 (%4 s per step)%5")
                                    .arg(firstShown_)
                                    .arg(std::max(firstShown_, last - 1))
                                    .arg(total)
                                    .arg(model->stepSeconds())
                                    .arg(follow_ ? tr(", following") : QString()));
}
