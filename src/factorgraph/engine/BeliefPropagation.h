#pragma once

#include "factorgraph/engine/CompiledGraph.h"
#include "factorgraph/engine/DiscreteModel.h"

#include <functional>
#include <memory>
#include <vector>

class ThreadPool;

struct BPOptions {
    enum class Schedule {
        Sequential,  // libDAI SEQFIX: factors in model order, each factor's messages applied at once
        Parallel     // flooding: all new factor->variable messages from the old ones
    };
    Schedule schedule = Schedule::Sequential;
    double damping = 0.0;         // in [0, 1): new = (1 - damping) * computed + damping * old
    double tolerance = 1e-9;      // stop when no belief changes by more than this (L-inf)
    int maxIterations = 10000;    // sweeps
    int threads = 1;              // worker threads for the Parallel schedule (results bit-identical)
    bool maxProduct = false;      // max-product instead of sum-product
    bool exactOnTrees = true;     // forests: one leaf->root->leaf pass, exact
    bool factorBeliefs = true;    // compute factor beliefs and include them in the stopping rule (libDAI)
    // Copy the factor beliefs into BPResult (else read them with
    // BeliefPropagation::factorBelief(f): no copy of a large graph's tables).
    bool returnFactorBeliefs = true;
    // Called on the calling thread after every sweep of the iterative
    // schedules with the sweeps done so far and the largest belief change
    // of the last one (progress display). Returning false stops a run that
    // would otherwise go on (BPResult::stopped); the results are then
    // those of the last sweep. The exact forest pass, one pass, does not
    // call it.
    std::function<bool(int iterations, double maxDiff)> onSweep;
};

struct BPResult {
    // Per variable, normalised. Max-product: normalised max-marginals.
    std::vector<std::vector<double>> marginals;
    // Per factor p(X_a), normalised, same memory order as the table (empty
    // unless BPOptions::factorBeliefs and returnFactorBeliefs).
    std::vector<std::vector<double>> factorBeliefs;
    // Sum-product: log Z(evidence) = log sum_X prod_a f_a(X_a) prod_i e_i(X_i);
    // exact on forests (from the messages' log scales), the Bethe
    // approximation (libDAI's definition) on loopy graphs. Max-product: the
    // log score of the decoded assignment, log prod_a f_a(x*) prod_i e_i(x*).
    double logZ = 0.0;
    bool converged = false;
    bool exact = false;  // forest pass used
    int iterations = 0;
    double maxDiff = 0.0;
    bool stopped = false;  // BPOptions::onSweep asked to stop before convergence
    // Max-product only: the decoded assignment (consistent backtracking on
    // forests; on loopy graphs decoded from the fixed point, see
    // BeliefPropagationMap.cpp).
    std::vector<int> map;
};

// Belief propagation on a CompiledGraph (eqs. A.7 / A.8). Messages are
// normalised to sum 1 as they are computed. The graph is held by
// reference: a trainer may call graph.setFactorTable() between runs.
class BeliefPropagation {
public:
    using Options = BPOptions;
    using Result = BPResult;

    explicit BeliefPropagation(const CompiledGraph& graph, Options options = {});
    ~BeliefPropagation();
    BeliefPropagation(const BeliefPropagation&) = delete;
    BeliefPropagation& operator=(const BeliefPropagation&) = delete;

    const Options& options() const { return options_; }
    void setOptions(const Options& options);  // throws FWError for bad values

    // Resets all messages to uniform and runs. evidence: empty, or one entry
    // per variable (empty = unobserved, else a likelihood per state). Throws
    // FWError "factor N is all zero" for an all-zero table and "evidence has
    // probability zero ..." when a message or belief becomes all zero.
    Result run(const Evidence& evidence = {});

    // The current messages (after run(): the final ones), for display.
    MessageView factorToVariable(int edge) const;
    MessageView variableToFactor(int edge) const;
    int edgeOf(int factor, int axis) const { return graph_.edge(factor, axis); }
    // Special paths for graphs of many small factors (degree 1, and degree 2
    // with at most kSmallStates states per axis): same results as the
    // generic kernels up to rounding (~1e-15). On by default; switching them
    // off (tests, benchmarks) makes every factor use the generic kernels.
    static constexpr int kSmallStates = 8;
    void setSmallFactorPaths(bool enabled) { smallPaths_ = enabled; }
    bool smallFactorPaths() const { return smallPaths_; }
    // Beliefs of the last run (factor beliefs only with BPOptions::factorBeliefs).
    MessageView variableBelief(int v) const;
    MessageView factorBelief(int f) const;

private:
    struct Work;

    void setEvidence(const Evidence& evidence);
    void resetMessages();
    void prepareThreads();
    void runTree();
    void runLoopy(Result& result);
    // Parallel schedule with a thread pool: two fork/joins per sweep (see
    // the .cpp); same results as runLoopy.
    void runLoopyPooled(Result& result);
    void sweepSequential(Work& w);
    void sweepParallel();
    template <bool Max, bool Damp>
    void sweepSequentialSmall(Work& w);
    // Parallel schedule: new factor->variable messages of factors [begin,
    // end) from v2f_ (damped against f2v_) into f2vNew_.
    void updateFactorsParallel(Work& w, int begin, int end);
    template <bool Max, bool Damp>
    void updateFactorsParallelSmall(Work& w, int begin, int end);
    // Small paths; return false when they cannot be used for this factor
    // or variable right now (then the generic code runs).
    template <bool Max, bool Damp>
    void factorSmall(int f, const double* in0, const double* in1, const double* old, double* dst);
    template <int C>
    bool formProductSmall(int e, double* out) const;
    template <int C>
    bool updateVariableSmall(int v, double& diff);
    double updateVariableAny(int v, Work& w);
    double updateFactorBeliefAny(int f, Work& w);
    // Incoming message for edge e formed on the fly from f2v (eq. A.7).
    // With wantLog, returns the log of its normaliser (including rescales).
    double formVariableToFactor(int e, bool wantLog);
    // All v2f messages of variable v from f2v (prefix/suffix products), and
    // its belief; returns the L-inf change of the belief.
    double updateVariable(int v, Work& w);
    // New factor->variable messages of factor f from v2f into dst (damped
    // against old, which may equal dst).
    void updateFactor(int f, Work& w, const double* old, double* dst, double damping, int onlyAxis);
    double updateFactorBelief(int f, Work& w);
    double beliefsAll();  // variables then factors, threaded in the parallel schedule
    // Thread t's variables (messages to factors and beliefs); its largest
    // belief change goes to threadDiff_. largestThreadDiff: over all threads.
    void updateVariableChunk(int t);
    double largestThreadDiff() const;
    double treeLogZ() const;
    double betheLogZ();  // libDAI's Bethe approximation
    double betheFactorTerm(int f, Work& w) const;
    void decodeMap(Result& result);
    void decodeLoopyMap(std::vector<int>& x) const;
    void decodeAlongGraph(std::vector<int>& x) const;
    void decodeInModelOrder(std::vector<int>& x) const;
    void improveSingleVariables(std::vector<int>& x) const;
    double bestAgreeingEntry(int f, const std::vector<int>& x, const std::vector<char>& fixed,
                             const double* const* weight, std::vector<int>& best) const;
    double logScore(const std::vector<int>& x) const;
    [[noreturn]] void zeroMessage(int f, int v) const;

    const CompiledGraph& graph_;
    Options options_;
    std::vector<double> f2v_, f2vNew_, v2f_;
    std::vector<double> evidence_;      // per variable state; 1 for unobserved
    std::vector<std::size_t> varOffset_;  // into evidence_ / varBelief_
    std::vector<double> varBelief_, factorBelief_;
    std::vector<double> f2vLogScale_, v2fLogScale_;  // forest pass: log normalisers
    std::vector<std::unique_ptr<Work>> work_;
    std::unique_ptr<ThreadPool> pool_;
    std::vector<int> factorChunk_, varChunk_;  // per thread [begin, end) boundaries
    int preparedThreads_ = 0;         // thread count the chunks and Work buffers were made for
    std::vector<double> threadDiff_;  // per thread (one cache line each): largest belief change
    std::vector<double> logZTerms_;   // Bethe logZ: per variable, then per factor
    // Forest structure: factors in BFS order from each component's root
    // variable, with the axis that points to the parent variable.
    std::vector<int> treeOrder_, parentAxis_, treeRoots_;
    // Small-factor paths: per factor its kind (generic / unary / small
    // pair); per variable its CSR slots' message offsets; per edge where its
    // variable's slots are and which one is the edge itself.
    struct EdgeInfo {
        int slotBegin = 0, slotCount = 0, self = 0, states = 0;
        std::size_t evOff = 0, msgOff = 0;
    };
    std::vector<unsigned char> kind_;
    std::vector<int> varSlotBegin_;        // variableCount + 1
    std::vector<std::size_t> slotOff_;     // message offset of each CSR slot
    std::vector<EdgeInfo> edgeInfo_;
    bool smallPaths_ = true;
    int sweepsDone_ = 0;  // sweeps finished before the current one (runLoopy)
    bool evidenceSmallOk_ = true;  // no evidence entry so large that the fast products could lose range
};
