#pragma once

#include "gui/views/BasicSerializableVisualizer.h"

#include <QString>

#include <vector>

class DataVariable;
class FactorGraph;
class QLabel;
class VariableNode;

// The message panel of Fig. 3.21 for a factor graph that observes a Katana
// arm: one row per variable node linked to a DataVariable of a
// KatanaBaseModel (X, Y, Z, A1–A4 in that order, then any others), each
// with two bar charts side by side:
//  - input: the node's evidence (VariableNode::evidence(), what the arm's
//    DataVariable encodes);
//  - output: the product of the factor → variable messages of the last
//    inference over the node's factors, normalised: what the rest of the
//    graph believes about the variable, its own input left out.
// A bar's height is its activation relative to the largest of its chart;
// the row's label names the variable, its state count and the decoded
// values (DataVariable::decode; angles in degrees).
//
// The messages come from the editor's latest inference of the graph
// (InferenceResults) or from the graph's own last run
// (FactorGraph::runInference), whichever is newer. The panel is offered
// only for graphs that observe an arm (ViewRegistry's condition); a graph
// that stops observing one shows a line saying so.
class KatanaMessagesVisualizer : public BasicSerializableVisualizer {
    Q_OBJECT
public:
    struct Row {
        QString name;        // the DataVariable's (X, …, A4)
        QString label;       // the whole row's label
        QString inputValue;  // decoded, with its unit ("—" without a message)
        QString outputValue;
        qint64 nodeId = 0;
        int states = 0;
        bool observed = false;
        std::vector<double> input;   // empty: no evidence
        std::vector<double> output;  // empty: no inference result
    };

    KatanaMessagesVisualizer(FactorGraph* graph, QWidget* parentWidget);
    void setContext(EditorContext* context) override;
    void serializableChanged(FWSerializable* serializable) override;

    // Whether `graph` has a variable node linked to a DataVariable of a
    // KatanaBaseModel (the condition the view is offered under).
    static bool observesAKatana(const FWSerializable* graph);

    const std::vector<Row>& rows() const { return rows_; }
    QString shownNotice() const;
    QWidget* drawing() const;

private:
    class Bars;
    void refresh();
    void watchArms();
    std::vector<double> outputOf(FactorGraph& graph, VariableNode& node) const;

    Bars* bars_;
    QLabel* notice_;
    std::vector<Row> rows_;
    // Which result is newer: the editor's, or the graph's own run (told
    // apart by the graph's last marginals, which a new run replaces).
    bool editorResultIsNewer_ = true;
    std::vector<std::vector<double>> graphResultSeen_;
};
