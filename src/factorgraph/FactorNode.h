#pragma once

#include "factorgraph/Node.h"
#include "framework/FWError.h"
#include "framework/FWSerializableReference.h"

#include <cstdint>
#include <memory>
#include <vector>

class FactorMessageRule;
class VariableNode;

// A factor: a dense table over its connected variables, one axis per
// connection in connection order, first axis fastest in memory (the
// engine's order). Editing keeps the meaning (§2.3.1):
//  - connect:    the new axis is a copy along the new variable, so the
//                global function over the other variables is unchanged;
//  - disconnect: the axis is summed out;
//  - resize:     the axis is resampled (TableOps::resizeAxis);
//  - reorder:    the table is permuted with its axes.
// The table lives in the .data file; the XML holds the connections and the
// shape, which the loader checks the table against.
class FactorNode : public Node {
public:
    explicit FactorNode(const QString& name = QString(), FWSerializable* parent = nullptr);

    QString getType() const override { return QStringLiteral("FactorNode"); }
    void serializeParameters(FWParameterSynchronizationInterface& archive) override;
    void serializeData(FWParameterSynchronizationInterface& archive) override;
    void establishConnections() override;

    /// @name Connections (axes)
    /// @{
    const std::vector<VariableNode*>& variables() const { return variables_; }
    int dimensionality() const { return static_cast<int>(variables_.size()); }
    // The axis of `v`, or -1.
    int axisOf(const VariableNode* v) const;
    // Adds `v` as a new axis at `position` (-1 = last). Throws FWError if
    // `v` is already connected or belongs to another graph.
    void connect(VariableNode* v, int position = -1);
    // Removes v's axis, summing it out. No-op if not connected.
    void disconnect(VariableNode* v);
    // New axis i is old axis newOrder[i]; the table is permuted along.
    void reorderAxes(const std::vector<int>& newOrder);
    // Called by VariableNode::setStates before the variable changes.
    void resizeAxisOf(VariableNode* v, int newStates);
    std::vector<int> dims() const;
    /// @}

    /// @name Contents
    /// @{
    const std::vector<double>& table() const { return table_; }
    std::size_t tableSize() const { return table_.size(); }
    // Throws FWError for a wrong size or negative / non-finite entries.
    void setTable(std::vector<double> table);
    double entry(const std::vector<int>& states) const;
    void setEntry(const std::vector<int>& states, double value);
    std::size_t linearIndex(const std::vector<int>& states) const;
    void fillUniform();
    // Entries uniform in (0, 1], reproducible for a seed.
    void fillRandom(std::uint64_t seed);
    // Scales the whole table to sum 1 (throws if it is all zero).
    void normalize();
    // Makes the table a CPD of `axis` given the others: each slice along
    // `axis` sums to 1; all-zero slices stay zero (Fig. 3.5; see the
    // engine README, "CPD zero slices").
    void normalizeAlong(int axis);
    /// @}

    // CPD (directed) mode: messages are computed with the table normalised
    // along each message's output axis (Fig. 3.11, eq. 3.7).
    bool cpdMode() const { return cpd_; }
    void setCpdMode(bool on);

    // A node type with its own message passing behaviour (Table 2.3)
    // returns its rule here; the standard factor returns null and keeps the
    // engine's fast kernels. Call FactorGraph::structureChanged() when the
    // rule a node returns changes.
    virtual std::shared_ptr<const FactorMessageRule> messageRule() const { return nullptr; }

    // The largest table a factor may have (entries); connecting, resizing or
    // loading beyond it is refused. Default 2^27 (1 GiB of doubles).
    static std::size_t maxTableEntries();
    static void setMaxTableEntries(std::size_t entries);

private:
    void tableChanged();

    std::vector<VariableNode*> variables_;
    std::vector<FWSerializableReference> pendingConnections_;  // between load and relink
    std::vector<int> loadedShape_;
    std::vector<double> table_{1.0};  // a factor with no variables is a constant
    bool cpd_ = false;
};
