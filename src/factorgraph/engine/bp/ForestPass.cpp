#include "factorgraph/engine/bp/ForestPass.h"

#include "factorgraph/engine/bp/BPCore.h"

#include <cmath>

using namespace bp;

ForestPass::ForestPass(const CompiledGraph& graph) {
    const int nv = graph.variableCount();
    f2vLogScale_.assign(us(graph.factorCount()), 0.0);
    v2fLogScale_.assign(us(graph.factorCount()), 0.0);
    if (!graph.isForest()) return;
    parentAxis_.assign(us(graph.factorCount()), -1);
    std::vector<char> seenVar(us(nv), 0), seenFactor(us(graph.factorCount()), 0);
    std::vector<int> queue;
    for (int r = 0; r < nv; ++r) {
        if (seenVar[us(r)] || graph.variableDegree(r) == 0) continue;
        roots_.push_back(r);
        seenVar[us(r)] = 1;
        queue.assign(1, r);
        for (std::size_t q = 0; q < queue.size(); ++q) {
            const int v = queue[q];
            for (const int* e = graph.variableEdgesBegin(v); e != graph.variableEdgesEnd(v); ++e) {
                const int f = graph.edgeFactor(*e);
                if (seenFactor[us(f)]) continue;
                seenFactor[us(f)] = 1;
                parentAxis_[us(f)] = graph.edgeAxis(*e);
                order_.push_back(f);
                for (int a = 0; a < graph.degree(f); ++a) {
                    const int u = graph.factorVariables(f)[a];
                    if (a == parentAxis_[us(f)]) continue;
                    seenVar[us(u)] = 1;
                    queue.push_back(u);
                }
            }
        }
    }
}

void ForestPass::run(BPCore& core) {
    const CompiledGraph& graph = core.graph();
    BPCore::Work& w = core.work(0);
    const bool leavesAtEvidence = core.options().messagesToLeavesAtEvidence;
    // Leaf -> root: each factor sends to its parent variable; the log
    // normalisers of these messages and of the child variables' messages
    // multiply to Z.
    for (auto it = order_.rbegin(); it != order_.rend(); ++it) {
        const int f = *it;
        const int p = parentAxis_[us(f)];
        double logScale = 0.0;
        for (int a = 0; a < graph.degree(f); ++a)
            if (a != p) logScale += core.formVariableToFactor(graph.firstEdge(f) + a, true);
        // A root that is a leaf: its evidence narrows the message to it in
        // both passes alike (BPOptions::messagesToLeavesAtEvidence), so
        // that logZ() below finds the scale it collected here.
        if (leavesAtEvidence && graph.variableDegree(graph.factorVariables(f)[p]) == 1)
            core.formVariableToFactor(graph.firstEdge(f) + p, false);
        core.updateFactor(f, w, core.f2v(), core.f2v(), 0.0, p);
        v2fLogScale_[us(f)] = logScale;
        f2vLogScale_[us(f)] = std::log(w.norm[us(p)]);
    }
    // Root -> leaf: in BFS order every incoming message is final.
    for (const int f : order_) {
        for (int a = 0; a < graph.degree(f); ++a) core.formVariableToFactor(graph.firstEdge(f) + a, false);
        core.updateFactor(f, w, core.f2v(), core.f2v(), 0.0, -1);
    }
    // Every variable->factor message was formed above from final messages:
    // only the beliefs are left (not the messages again, as beliefsAll would).
    core.variableBeliefsOnly();
    if (core.options().factorBeliefs) core.factorBeliefsAll();
}

double ForestPass::logZ(const BPCore& core) const {
    const CompiledGraph& graph = core.graph();
    double logZ = 0.0;
    for (const int f : order_) logZ += f2vLogScale_[us(f)] + v2fLogScale_[us(f)];
    // At each root: Z_component / (collected scales) = sum_x e(x) prod_f m_f(x).
    std::vector<double> prod;
    for (const int r : roots_) {
        const int c = graph.states(r);
        prod.assign(core.evidence() + core.variableOffset(r),
                    core.evidence() + core.variableOffset(r + 1));
        double logScale = 0.0;
        for (const int* p = graph.variableEdgesBegin(r); p != graph.variableEdgesEnd(r); ++p) {
            const double* m = core.f2v() + graph.messageOffset(*p);
            for (int i = 0; i < c; ++i) prod[us(i)] *= m[i];
            logScale += rescaleIfTiny(prod.data(), c);
        }
        logZ += logScale + std::log(sumOf(prod.data(), c));
    }
    for (int v = 0; v < graph.variableCount(); ++v)
        if (graph.variableDegree(v) == 0)
            logZ += std::log(sumOf(core.evidence() + core.variableOffset(v), graph.states(v)));
    for (int f = 0; f < graph.factorCount(); ++f)
        if (graph.degree(f) == 0) logZ += std::log(graph.table(f)[0]);
    return logZ;
}
