#include "gui/visualizers/VariableBeliefVisualizer.h"

#include "factorgraph/FactorGraph.h"
#include "factorgraph/VariableNode.h"
#include "gui/app/EditorContext.h"
#include "gui/jobs/InferenceResults.h"
#include "gui/views/ViewRegistry.h"
#include "gui/views/ChartView.h"

#include <QVBoxLayout>
#include <QtCharts/QBarCategoryAxis>
#include <QtCharts/QBarSeries>
#include <QtCharts/QBarSet>
#include <QtCharts/QChart>
#include <QtCharts/QChartView>
#include <QtCharts/QValueAxis>

#include <algorithm>

using namespace QtCharts;

REGISTER_VISUALIZER(VariableNode, VariableBeliefVisualizer, "belief", "Belief bars")

VariableBeliefVisualizer::VariableBeliefVisualizer(VariableNode* variable, QWidget* parentWidget)
    : BasicSerializableVisualizer(variable, parentWidget), chart_(new QChart), series_(new QBarSeries),
      beliefSet_(new QBarSet(tr("belief"))), evidenceSet_(new QBarSet(tr("evidence (scaled)"))),
      states_(new QBarCategoryAxis), probability_(new QValueAxis) {
    beliefSet_->setColor(QColor(0x3b, 0x8e, 0x4f));
    evidenceSet_->setColor(QColor(0xf0, 0xa0, 0x40));
    series_->append(beliefSet_);
    series_->append(evidenceSet_);
    chart_->addSeries(series_);
    chart_->addAxis(states_, Qt::AlignBottom);
    chart_->addAxis(probability_, Qt::AlignLeft);
    series_->attachAxis(states_);
    series_->attachAxis(probability_);
    probability_->setRange(0, 1);
    chart_->legend()->setAlignment(Qt::AlignBottom);
    chart_->setMargins(QMargins(2, 2, 2, 2));
    chart_->setAnimationOptions(QChart::NoAnimation);
    view_ = new ChartView(chart_, this, QSize(220, 160));
    getLayout()->addWidget(view_);
    if (variable && variable->graph()) watch(variable->graph());
    refresh();
}

void VariableBeliefVisualizer::setContext(EditorContext* context) {
    BasicSerializableVisualizer::setContext(context);
    if (context) connect(context->results(), &InferenceResults::updated, this, [this] { refresh(); });
    refresh();
}

void VariableBeliefVisualizer::serializableChanged(FWSerializable* serializable) {
    (void)serializable;
    refresh();
}

void VariableBeliefVisualizer::refresh() {
    auto* v = dynamic_cast<VariableNode*>(getConnectedSerializable());
    if (!v) return;
    chart_->setTitle(v->name());
    belief_ = context() && v->graph() ? context()->results()->marginal(v->graph()->id(), v->id()) : std::vector<double>();
    const std::vector<double> evidence = v->evidence();
    const double evidencePeak = evidence.empty() ? 0.0 : *std::max_element(evidence.begin(), evidence.end());
    QStringList labels;
    QList<qreal> beliefs, evidences;
    for (int s = 0; s < v->states(); ++s) {
        labels << QString::number(s);
        beliefs << (static_cast<std::size_t>(s) < belief_.size() ? belief_[static_cast<std::size_t>(s)] : 0.0);
        evidences << (evidencePeak > 0 ? evidence[static_cast<std::size_t>(s)] / evidencePeak : 0.0);
    }
    beliefSet_->remove(0, beliefSet_->count());
    evidenceSet_->remove(0, evidenceSet_->count());
    beliefSet_->append(beliefs);
    evidenceSet_->append(evidences);
    states_->clear();
    states_->append(labels);
}
