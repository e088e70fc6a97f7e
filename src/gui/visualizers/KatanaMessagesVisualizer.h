#pragma once

#include "gui/visualizers/ObservedMessagesVisualizer.h"

// The message panel of Fig. 3.21 as §3.7 shows it: for a factor graph that
// observes a Katana arm, the arm's variables only, X, Y, Z, A1–A4 in that
// order (then any other of the arm's), angles decoded in degrees and
// positions in millimetres. Everything else is ObservedMessagesVisualizer's.
class KatanaMessagesVisualizer : public ObservedMessagesVisualizer {
    Q_OBJECT
public:
    KatanaMessagesVisualizer(FactorGraph* graph, QWidget* parentWidget);

    // Whether `graph` has a variable node linked to a DataVariable of a
    // KatanaBaseModel (the condition the view is offered under).
    static bool observesAKatana(const FWSerializable* graph);

protected:
    DataVariable* shownVariableOf(const VariableNode& node) const override;
    int rankOf(const DataVariable& variable) const override;
    QString formatValue(const DataVariable& variable, double value) const override;
    QString noticeFor(const FactorGraph& graph, int rows) const override;
};
