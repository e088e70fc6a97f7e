#pragma once

#include "gui/views/BasicSerializableVisualizer.h"

#include <vector>

class VariableNode;

namespace QtCharts {
class QBarSet;
class QBarSeries;
class QChart;
class QChartView;
class QValueAxis;
class QBarCategoryAxis;
}  // namespace QtCharts

// A variable's belief (its marginal after the latest inference) and its
// evidence as bars, drawn with Qt Charts; updated whenever results arrive.
class VariableBeliefVisualizer : public BasicSerializableVisualizer {
    Q_OBJECT
public:
    VariableBeliefVisualizer(VariableNode* variable, QWidget* parentWidget);
    void setContext(EditorContext* context) override;
    void serializableChanged(FWSerializable* serializable) override;
    const std::vector<double>& shownBelief() const { return belief_; }

private:
    void refresh();

    QtCharts::QChart* chart_;
    QtCharts::QChartView* view_;
    QtCharts::QBarSeries* series_;
    QtCharts::QBarSet* beliefSet_;
    QtCharts::QBarSet* evidenceSet_;
    QtCharts::QBarCategoryAxis* states_;
    QtCharts::QValueAxis* probability_;
    std::vector<double> belief_;
};
