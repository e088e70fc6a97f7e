#pragma once

#include "factorgraph/engine/DiscreteModel.h"

#include <cstddef>
#include <memory>
#include <vector>

// A read-only view of a run of doubles (a message, a table slice); C++17
// has no std::span.
struct MessageView {
    const double* data = nullptr;
    std::size_t size = 0;
    const double* begin() const { return data; }
    const double* end() const { return data + size; }
    double operator[](std::size_t i) const { return data[i]; }
};

// The structure of a DiscreteModel flattened into arrays for the inference
// kernels (no per-node objects, no pointers between nodes):
//  - factors: one contiguous table buffer (each table first axis fastest,
//    as in DiscreteModel), with an offset per factor;
//  - edges (factor, axis): numbered factor by factor, so the edges of factor
//    f are firstEdge(f) .. firstEdge(f) + degree(f) - 1 in axis order; per
//    edge: variable, state count, stride in the table, and one offset that
//    locates both of its messages (factor->variable and variable->factor)
//    in two message buffers of the same layout (messageBufferSize()).
//  - variables: their edges in CSR form (variableEdges(v)), in factor order.
class CompiledGraph {
public:
    // Validates the model first (FWError on inconsistent input); also
    // rejects factors of more than FactorKernels::kMaxDegree variables.
    explicit CompiledGraph(const DiscreteModel& model);

    int variableCount() const { return static_cast<int>(states_.size()); }
    int factorCount() const { return static_cast<int>(factorTableOffset_.size()) - 1; }
    int edgeCount() const { return static_cast<int>(edgeVariable_.size()); }

    int states(int v) const { return states_[static_cast<std::size_t>(v)]; }
    const std::string& label(int v) const { return labels_[static_cast<std::size_t>(v)]; }

    int degree(int f) const { return factorEdgeStart_[uf(f) + 1] - factorEdgeStart_[uf(f)]; }
    int firstEdge(int f) const { return factorEdgeStart_[uf(f)]; }
    // The edge joining factor f and its axis-th variable.
    int edge(int f, int axis) const { return factorEdgeStart_[uf(f)] + axis; }
    std::size_t tableOffset(int f) const { return factorTableOffset_[uf(f)]; }
    std::size_t tableSize(int f) const { return factorTableOffset_[uf(f) + 1] - factorTableOffset_[uf(f)]; }
    const double* table(int f) const { return tables_.data() + factorTableOffset_[uf(f)]; }
    // Per-axis arrays of factor f (degree(f) entries each).
    const int* factorVariables(int f) const { return edgeVariable_.data() + firstEdge(f); }
    const int* factorDims(int f) const { return edgeStates_.data() + firstEdge(f); }
    const std::size_t* factorStrides(int f) const { return edgeStride_.data() + firstEdge(f); }
    bool isCpd(int f) const { return cpd_[uf(f)] != 0; }
    // The factor's own message rule, or nullptr (FactorMessageRule.h).
    const FactorMessageRule* rule(int f) const { return rules_[uf(f)].get(); }

    int edgeVariable(int e) const { return edgeVariable_[ue(e)]; }
    int edgeFactor(int e) const { return edgeFactor_[ue(e)]; }
    int edgeAxis(int e) const { return e - factorEdgeStart_[static_cast<std::size_t>(edgeFactor_[ue(e)])]; }
    int edgeStates(int e) const { return edgeStates_[ue(e)]; }
    std::size_t messageOffset(int e) const { return edgeMessageOffset_[ue(e)]; }
    std::size_t messageBufferSize() const { return edgeMessageOffset_.back(); }

    int variableDegree(int v) const { return varEdgeStart_[uv(v) + 1] - varEdgeStart_[uv(v)]; }
    const int* variableEdgesBegin(int v) const { return varEdges_.data() + varEdgeStart_[uv(v)]; }
    const int* variableEdgesEnd(int v) const { return varEdges_.data() + varEdgeStart_[uv(v) + 1]; }

    // True when the bipartite variable/factor graph has no cycle.
    bool isForest() const { return forest_; }

    // Replaces factor f's table (tableSize(f) entries, first axis fastest)
    // without touching the structure; invalidates f's CPD cache. Throws
    // FWError for negative / non-finite entries.
    void setFactorTable(int f, const double* values);

    // CPD mode (Fig. 3.11): factor f's table divided by its sum over `axis`
    // for each configuration of the other axes. A configuration whose
    // slice sums to 0 stays 0 (an unseen context votes for no output
    // state; see README). Computed lazily
    // and cached until setFactorTable(f); not safe to call concurrently for
    // a stale factor (BeliefPropagation refreshes all caches before it
    // starts worker threads).
    const double* cpdTable(int f, int axis) const;
    void refreshCpdCaches() const;

    // Largest FactorKernels::scratchSize over the factors.
    std::size_t maxKernelScratch() const { return maxScratch_; }
    std::size_t maxTableSize() const { return maxTable_; }
    const std::vector<double>& tables() const { return tables_; }

private:
    static std::size_t uf(int i) { return static_cast<std::size_t>(i); }
    static std::size_t ue(int i) { return static_cast<std::size_t>(i); }
    static std::size_t uv(int i) { return static_cast<std::size_t>(i); }

    std::vector<int> states_;
    std::vector<std::string> labels_;
    std::vector<std::size_t> factorTableOffset_;  // factorCount + 1
    std::vector<int> factorEdgeStart_;            // factorCount + 1
    std::vector<char> cpd_;
    std::vector<std::shared_ptr<const FactorMessageRule>> rules_;
    std::vector<double> tables_;
    std::vector<int> edgeVariable_, edgeFactor_, edgeStates_;
    std::vector<std::size_t> edgeStride_;
    std::vector<std::size_t> edgeMessageOffset_;  // edgeCount + 1
    std::vector<int> varEdgeStart_;               // variableCount + 1
    std::vector<int> varEdges_;
    bool forest_ = true;
    std::size_t maxScratch_ = 0;
    std::size_t maxTable_ = 0;

    mutable std::vector<std::vector<double>> cpdCache_;  // per factor: degree * tableSize, axis-major
    mutable std::vector<char> cpdValid_;
};
