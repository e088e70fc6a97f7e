#include "gui/visualizers/KatanaMessagesVisualizer.h"

#include "datasources/DataVariable.h"
#include "datasources/katana/KatanaBaseModel.h"
#include "factorgraph/FactorGraph.h"
#include "factorgraph/VariableNode.h"
#include "gui/views/ViewRegistry.h"

REGISTER_VISUALIZER_IF(FactorGraph, KatanaMessagesVisualizer, "katana-messages",
                       "Katana inputs and outputs (Fig. 3.21)", &KatanaMessagesVisualizer::observesAKatana)

namespace {
constexpr double pi = 3.14159265358979323846;

// The arm's DataVariable a node is linked to, or nullptr.
DataVariable* katanaVariableOf(const VariableNode& node) {
    auto* variable = dynamic_cast<DataVariable*>(node.evidenceSourceObject());
    return variable && dynamic_cast<KatanaBaseModel*>(variable->model()) ? variable : nullptr;
}
}  // namespace

KatanaMessagesVisualizer::KatanaMessagesVisualizer(FactorGraph* graph, QWidget* parentWidget)
    : ObservedMessagesVisualizer(graph, parentWidget) {
    start();  // again, now with this class's rows
}

bool KatanaMessagesVisualizer::observesAKatana(const FWSerializable* graph) {
    const auto* g = dynamic_cast<const FactorGraph*>(graph);
    if (!g) return false;
    for (const VariableNode* v : g->variables())
        if (katanaVariableOf(*v)) return true;
    return false;
}

DataVariable* KatanaMessagesVisualizer::shownVariableOf(const VariableNode& node) const {
    return katanaVariableOf(node);
}

int KatanaMessagesVisualizer::rankOf(const DataVariable& variable) const {
    // X, Y, Z, A1–A4 first, in that order; then the arm's other variables.
    const QStringList order = KatanaBaseModel::standardVariableNames();
    const int rank = order.indexOf(variable.name());
    return rank < 0 ? static_cast<int>(order.size()) : rank;
}

QString KatanaMessagesVisualizer::formatValue(const DataVariable& variable, double value) const {
    return variable.quantity().startsWith(QLatin1Char('a')) ? QStringLiteral("%1°").arg(value * 180.0 / pi, 0, 'f', 1)
                                                            : QStringLiteral("%1 mm").arg(value, 0, 'f', 0);
}

QString KatanaMessagesVisualizer::noticeFor(const FactorGraph& graph, int rows) const {
    if (rows == 0)
        return tr("'%1' observes no Katana arm: link its variable nodes to the DataVariables of a "
                  "KatanaBaseModel (X, Y, Z, A1–A4) to see their inputs and outputs here.")
            .arg(graph.name());
    return rows == 1 ? tr("'%1': 1 variable observes a Katana arm").arg(graph.name())
                     : tr("'%1': %2 variables observe a Katana arm").arg(graph.name()).arg(rows);
}
