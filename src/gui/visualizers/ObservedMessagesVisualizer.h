#pragma once

#include "gui/views/BasicSerializableVisualizer.h"

#include <QString>

#include <set>
#include <vector>

class DataVariable;
class FactorGraph;
class QLabel;
class QListWidget;
class VariableNode;

// The message panel of Fig. 3.21 for any factor graph whose variable nodes
// observe DataVariables: one row per observed variable the user chose in
// the list above the charts (all of them at first), in the order of their
// data models' variables, each with two bar charts side by side:
//  - input: the node's evidence (VariableNode::evidence(), what the
//    DataVariable encodes);
//  - output: the product of the factor → variable messages of the last
//    inference over the node's factors, normalised: what the rest of the
//    graph believes about the variable, its own input left out.
// A bar's height is its activation relative to the largest of its chart;
// the row's label names the variable, its state count and the decoded
// values (DataVariable::decode).
//
// The messages come from the editor's latest inference of the graph
// (InferenceResults) or from the graph's own last run
// (FactorGraph::runInference), whichever is newer, and follow the data
// models live (a robot's steps change the evidence). A module may narrow
// the panel to its own variables and units (the Katana arm's does).
class ObservedMessagesVisualizer : public BasicSerializableVisualizer {
    Q_OBJECT
public:
    struct Row {
        QString name;        // the DataVariable's
        QString label;       // the whole row's label
        QString inputValue;  // decoded ("—" without a message)
        QString outputValue;
        qint64 nodeId = 0;
        int states = 0;
        bool observed = false;
        std::vector<double> input;   // empty: no evidence
        std::vector<double> output;  // empty: no inference result
    };

    ObservedMessagesVisualizer(FactorGraph* graph, QWidget* parentWidget);
    void setContext(EditorContext* context) override;
    void serializableChanged(FWSerializable* serializable) override;

    // Whether `graph` has a variable node linked to a DataVariable (the
    // condition the general panel is offered under).
    static bool observesData(const FWSerializable* graph);

    const std::vector<Row>& rows() const { return rows_; }
    QString shownNotice() const;
    QWidget* drawing() const;
    // The list of the graph's observed variables, checked = shown.
    QListWidget* chooser() const { return chooser_; }

protected:
    // Finishes construction: a subclass's overrides are in place then.
    void start();
    // The DataVariable `node` observes that this panel shows, or nullptr.
    virtual DataVariable* shownVariableOf(const VariableNode& node) const;
    // Where the variable's row goes (rows are sorted by it, stably).
    virtual int rankOf(const DataVariable& variable) const;
    // A decoded value as the user reads it.
    virtual QString formatValue(const DataVariable& variable, double value) const;
    // The line above the rows.
    virtual QString noticeFor(const FactorGraph& graph, int rows) const;

private:
    class Bars;
    void refresh();
    void fillChooser();
    void watchModels();
    std::vector<double> outputOf(FactorGraph& graph, VariableNode& node) const;
    QString decoded(const DataVariable& variable, const std::vector<double>& message) const;

    Bars* bars_;
    QLabel* notice_;
    QListWidget* chooser_;
    std::set<qint64> hidden_;  // node ids the user unchecked
    std::vector<Row> rows_;
    // Which result is newer: the editor's, or the graph's own run (told
    // apart by the graph's last marginals, which a new run replaces).
    bool editorResultIsNewer_ = true;
    std::vector<std::vector<double>> graphResultSeen_;
};
