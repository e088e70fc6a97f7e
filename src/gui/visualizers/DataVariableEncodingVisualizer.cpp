#include "gui/visualizers/DataVariableEncodingVisualizer.h"

#include "datasources/DataVariable.h"
#include "framework/FWError.h"
#include "gui/views/ViewRegistry.h"
#include "gui/views/ChartView.h"

#include <QLabel>
#include <QSlider>
#include <QVBoxLayout>
#include <QtCharts/QBarCategoryAxis>
#include <QtCharts/QBarSeries>
#include <QtCharts/QBarSet>
#include <QtCharts/QChart>
#include <QtCharts/QChartView>
#include <QtCharts/QValueAxis>

#include <algorithm>
#include <cmath>

using namespace QtCharts;

REGISTER_VISUALIZER(DataVariable, DataVariableEncodingVisualizer, "encoding", "Encoding (message of a value)")

namespace {
QString encodingName(DataVariable::Encoding e) {
    switch (e) {
    case DataVariable::Encoding::SingleState: return QStringLiteral("single state");
    case DataVariable::Encoding::PopulationCode: return QStringLiteral("population code");
    case DataVariable::Encoding::Linear: return QStringLiteral("linear");
    }
    return QString();
}
QString decoderName(DataVariable::Decoder d) {
    switch (d) {
    case DataVariable::Decoder::Maximum: return QStringLiteral("maximum");
    case DataVariable::Decoder::Mean: return QStringLiteral("mean");
    case DataVariable::Decoder::CircularMean: return QStringLiteral("circular mean");
    case DataVariable::Decoder::PeakMean: return QStringLiteral("mean around the peak");
    }
    return QString();
}
}  // namespace

DataVariableEncodingVisualizer::DataVariableEncodingVisualizer(DataVariable* variable, QWidget* parentWidget)
    : BasicSerializableVisualizer(variable, parentWidget), chart_(new QChart), series_(new QBarSeries),
      bars_(new QBarSet(tr("message"))), states_(new QBarCategoryAxis), weight_(new QValueAxis),
      slider_(new QSlider(Qt::Horizontal)), text_(new QLabel), errorLabel_(new QLabel) {
    // Status lines wrap rather than widen the dock as their text changes.
    text_->setWordWrap(true);
    bars_->setColor(QColor(0x30, 0x50, 0x90));
    series_->append(bars_);
    chart_->addSeries(series_);
    chart_->addAxis(states_, Qt::AlignBottom);
    chart_->addAxis(weight_, Qt::AlignLeft);
    series_->attachAxis(states_);
    series_->attachAxis(weight_);
    weight_->setRange(0, 1);
    chart_->legend()->hide();
    chart_->setMargins(QMargins(2, 2, 2, 2));
    chart_->setAnimationOptions(QChart::NoAnimation);
    view_ = new ChartView(chart_, this, QSize(340, 200));
    slider_->setObjectName(QStringLiteral("encodingValue"));
    slider_->setRange(0, sliderSteps);
    text_->setObjectName(QStringLiteral("encodingText"));
    text_->setWordWrap(true);
    errorLabel_->setObjectName(QStringLiteral("encodingError"));
    errorLabel_->setStyleSheet(QStringLiteral("color: #b00020;"));
    errorLabel_->setWordWrap(true);
    errorLabel_->hide();
    getLayout()->addWidget(view_, 1);
    getLayout()->addWidget(slider_);
    getLayout()->addWidget(text_);
    getLayout()->addWidget(errorLabel_);
    connect(slider_, &QSlider::valueChanged, this, [this](int position) {
        auto* v = dynamic_cast<DataVariable*>(getConnectedSerializable());
        if (!v) return;
        value_ = v->minimum() + (v->maximum() - v->minimum()) * position / sliderSteps;
        valueSet_ = true;
        refresh();
    });
    if (variable) value_ = 0.5 * (variable->minimum() + variable->maximum());
    refresh();
}

void DataVariableEncodingVisualizer::serializableChanged(FWSerializable* serializable) {
    (void)serializable;
    refresh();
}

void DataVariableEncodingVisualizer::setValue(double x) {
    auto* v = dynamic_cast<DataVariable*>(getConnectedSerializable());
    if (!v) return;
    const double lo = std::min(v->minimum(), v->maximum()), hi = std::max(v->minimum(), v->maximum());
    value_ = std::clamp(x, lo, hi);
    valueSet_ = true;
    refresh();
}

std::vector<double> DataVariableEncodingVisualizer::shownBars() const {
    std::vector<double> out;
    for (int i = 0; i < bars_->count(); ++i) out.push_back(bars_->at(i));
    return out;
}

QString DataVariableEncodingVisualizer::shownText() const { return text_->text(); }

void DataVariableEncodingVisualizer::refresh() {
    auto* v = dynamic_cast<DataVariable*>(getConnectedSerializable());
    if (!v) return;
    const double lo = std::min(v->minimum(), v->maximum()), hi = std::max(v->minimum(), v->maximum());
    if (!valueSet_ || !(value_ >= lo && value_ <= hi)) value_ = 0.5 * (lo + hi);
    {
        const QSignalBlocker block(slider_);
        const double span = v->maximum() - v->minimum();
        slider_->setValue(span > 0 ? static_cast<int>(std::lround((value_ - v->minimum()) / span * sliderSteps)) : 0);
    }
    chart_->setTitle(tr("%1 (%2): %3 states, %4%5")
                         .arg(v->name(), v->quantity())
                         .arg(v->states())
                         .arg(encodingName(v->encoding()),
                              v->encoding() == DataVariable::Encoding::PopulationCode
                                  ? tr(", decay %1").arg(v->decay())
                                  : QString()));
    message_.clear();
    bars_->remove(0, bars_->count());
    states_->clear();
    try {
        message_ = v->encode(value_);
        decoded_ = v->decode(message_);
        error_.clear();
    } catch (const FWError& e) {
        error_ = errorText(e);
    }
    errorLabel_->setText(error_);
    errorLabel_->setVisible(!error_.isEmpty());
    if (!error_.isEmpty()) {
        text_->setText(tr("value %1: no message").arg(value_, 0, 'g', 6));
        return;
    }
    QStringList labels;
    QList<qreal> values;
    double peak = 0;
    for (std::size_t s = 0; s < message_.size(); ++s) {
        labels << QString::number(s);
        values << message_[s];
        peak = std::max(peak, message_[s]);
    }
    bars_->append(values);
    states_->append(labels);
    weight_->setRange(0, peak > 0 ? std::max(1e-9, peak * 1.05) : 1.0);
    const int nearest = v->stateOf(value_);
    text_->setText(tr("value %1 → state %2 (centre %3); decoded (%4): %5")
                       .arg(value_, 0, 'g', 6)
                       .arg(nearest)
                       .arg(v->centre(nearest), 0, 'g', 6)
                       .arg(decoderName(v->decoder()))
                       .arg(decoded_, 0, 'g', 6));
}
