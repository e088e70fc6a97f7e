#pragma once

#include "gui/views/BasicSerializableVisualizer.h"

class GraphTrainer;

namespace QtCharts {
class QChart;
class QChartView;
class QLineSeries;
class QScatterSeries;
class QValueAxis;
}  // namespace QtCharts

// The log-likelihood of the training data per round (Figs. 3.16, 3.18) of a
// GraphTrainer, drawn with Qt Charts from logLikelihoodHistory(); live
// during training (coalesced like every view).
class LogLikelihoodPlotVisualizer : public BasicSerializableVisualizer {
    Q_OBJECT
public:
    LogLikelihoodPlotVisualizer(GraphTrainer* trainer, QWidget* parentWidget);
    void serializableChanged(FWSerializable* serializable) override;
    // Points in the plot (tests).
    int pointCount() const;
    void refresh();

private:
    QtCharts::QChart* chart_;
    QtCharts::QChartView* view_;
    QtCharts::QLineSeries* series_;
    QtCharts::QScatterSeries* points_;
    QtCharts::QValueAxis* rounds_;
    QtCharts::QValueAxis* ll_;
};
