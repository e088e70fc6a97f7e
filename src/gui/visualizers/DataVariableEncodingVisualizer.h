#pragma once

#include "gui/views/BasicSerializableVisualizer.h"

#include <vector>

class DataVariable;
class QLabel;
class QSlider;

namespace QtCharts {
class QBarCategoryAxis;
class QBarSeries;
class QBarSet;
class QChart;
class QChartView;
class QValueAxis;
}  // namespace QtCharts

// A DataVariable's encoding shown as the message it produces (§3.2.3,
// §3.2.7): the user picks a value with the slider across [min, max]; the
// bars are encode(value) over the variable's states, and the line below
// gives decode(encode(value)) with the variable's decoder. A configuration
// error (empty range, ...) is shown in place of the bars.
class DataVariableEncodingVisualizer : public BasicSerializableVisualizer {
    Q_OBJECT
public:
    static constexpr int sliderSteps = 1000;

    DataVariableEncodingVisualizer(DataVariable* variable, QWidget* parentWidget);

    void serializableChanged(FWSerializable* serializable) override;

    double value() const { return value_; }
    // Clamped to [min, max]; the slider follows.
    void setValue(double x);
    const std::vector<double>& shownMessage() const { return message_; }
    std::vector<double> shownBars() const;
    double decodedValue() const { return decoded_; }
    QString lastError() const { return error_; }
    QString shownText() const;
    void refresh();

private:
    QtCharts::QChart* chart_;
    QtCharts::QChartView* view_;
    QtCharts::QBarSeries* series_;
    QtCharts::QBarSet* bars_;
    QtCharts::QBarCategoryAxis* states_;
    QtCharts::QValueAxis* weight_;
    QSlider* slider_;
    QLabel* text_;
    QLabel* errorLabel_;
    double value_ = 0;
    bool valueSet_ = false;
    double decoded_ = 0;
    std::vector<double> message_;
    QString error_;
};
