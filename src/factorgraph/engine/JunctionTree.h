#pragma once

#include "factorgraph/engine/DiscreteModel.h"
#include "factorgraph/engine/ExactInference.h"

#include <atomic>
#include <cstddef>
#include <functional>
#include <vector>

// Exact inference on any topology by a junction tree (Hugin updates). The
// tree is the elimination tree of a greedy min-fill order: eliminating
// variable v creates the clique C_v = {v} ∪ (its neighbours at that time),
// whose separator C_v \ {v} lies in the clique of the neighbour eliminated
// next; a clique contained in its child is merged into it. Each factor,
// and each variable's evidence, lives in the smallest clique holding it. Cost and memory are
// proportional to the clique tables, so this is for graphs of small
// treewidth; the constructor refuses (FWError) trees above a size limit.
//
// Messages and beliefs are normalised as they are computed and their log
// normalisers summed, so long chains do not underflow.
class JunctionTree {
public:
    // The default limit on clique table entries: as many doubles as fill half
    // of the machine's physical memory (the other half is left for the model,
    // the messages and everything else running), e.g. 1.6·10^9 on 24 GiB.
    static double defaultMaxTableEntries();

    enum class Mode {
        SumProduct,  // marginals, factorBeliefs, logZ
        MaxProduct,  // maxMarginals, map (ties: lowest state), mapLogScore; logZ = mapLogScore
    };

    // Throws FWError when the tree would need more than maxTableEntries
    // (<= 0: defaultMaxTableEntries()) clique table entries.
    explicit JunctionTree(const DiscreteModel& model, double maxTableEntries = 0);

    // Throws FWError on malformed evidence and when the evidence has
    // probability zero. Fields of the other mode are left empty, and so are
    // the factor beliefs unless asked for (they cost a pass per factor).
    // `stop`, if given, is polled between cliques (another thread may set
    // it): once true, run throws FWError "exact inference cancelled".
    ExactResult run(const Evidence& evidence, Mode mode, bool factorBeliefs = true,
                    const std::atomic<bool>* stop = nullptr) const;

    // Largest clique (number of variables) minus one, and the total clique
    // table entries: what the elimination order achieved.
    int width() const { return width_; }
    double tableEntries() const { return entries_; }
    int cliqueCount() const { return static_cast<int>(cliques_.size()); }

private:
    struct Clique {
        // The residual variables (in no ancestor clique; fastest axes), then
        // the separator towards the parent, each part in ascending index.
        std::vector<int> vars;
        std::vector<int> dims;
        int residualAxes = 0;
        std::size_t residualSize = 1;  // product of the residual dims
        std::size_t size = 1;          // product of dims
        std::size_t sepOffset = 0;     // into the separator buffer (size / residualSize entries)
        int parent = -1;               // clique index, -1 for a root
        // For multiplying this clique's upward message into the parent: the
        // stride of each parent axis in this separator (0 if absent).
        std::vector<std::size_t> parentToSep;
    };

    // Takes the entries i .. i + n of a clique table, in memory order.
    using BlockSink = std::function<void(std::size_t i, const double* entries, std::size_t n)>;
    // The clique's table after collect (its potential times its children's
    // messages) into t, which holds c.size entries; times `ratio` (over the
    // separator to the parent) if given, which makes it the clique's
    // unnormalised belief in distribute. With a sink, the table's last
    // pass may instead go to the sink block by block (blocks a multiple of
    // `granularity` entries), never written to t: then it returns true and
    // t holds scratch.
    bool collectTable(std::size_t ci, double* t, const Evidence& evidence, const double* up,
                      std::vector<double>& groupTable, const double* ratio = nullptr,
                      const BlockSink* sink = nullptr, std::size_t granularity = 1) const;

    // neighbours[k]: the neighbours of order[k] when it was eliminated.
    void buildCliques(const std::vector<int>& order, const std::vector<std::vector<int>>& neighbours);

    const DiscreteModel& model_;
    std::vector<Clique> cliques_;  // children before parents
    // Where each factor's table is multiplied in (-1: no variables), and
    // the stride in the factor's table of each axis of that clique.
    std::vector<int> factorClique_;
    std::vector<std::vector<std::size_t>> factorStrides_;
    // The same for each variable's evidence vector and marginal.
    std::vector<int> varClique_;
    std::vector<std::vector<std::size_t>> varStrides_;
    // Per clique: its factors and variables, by descending first axis (the
    // fastest axis of the clique that the item uses).
    struct Attached {
        int firstAxis;
        int index;      // factor or variable index
        bool variable;  // evidence (in) and marginal (out) of a variable
    };
    std::vector<std::vector<Attached>> attached_;
    // Per clique, the attached items grouped for building the potential:
    // a group's items are first multiplied into a small table over the
    // union of their axes, which then takes one pass over the clique
    // instead of one per item (DBN_11: ~20 pairwise factors per clique of
    // 2^21 entries).
    struct PotentialGroup {
        int firstAxis = 0;                      // the group's fastest clique axis
        std::vector<int> axes;                  // clique axes of the group table, fastest first
        std::size_t size = 1;                   // entries of the group table
        std::vector<std::size_t> cliqueStrides;  // per clique axis: stride in the group table (0 if absent)
        std::vector<std::size_t> members;       // indices into attached_ of the clique
        // Per member, per group axis: the stride in the member's own table.
        std::vector<std::vector<std::size_t>> memberStrides;
    };
    void groupPotentialItems();
    std::vector<std::vector<PotentialGroup>> groups_;
    // The most entries a clique's group tables (groups of more than one
    // item) take together: each has its own place while its stage is built.
    std::size_t largestGroup_ = 0;
    // Children of each clique in ascending index: the order in which their
    // messages are multiplied in.
    std::vector<std::vector<int>> children_;
    std::size_t largestClique_ = 0, sepBuffer_ = 0;
    int width_ = 0;
    double entries_ = 0.0;
};
