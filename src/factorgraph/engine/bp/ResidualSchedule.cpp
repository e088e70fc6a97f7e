#include "factorgraph/engine/bp/BPCore.h"
#include "factorgraph/engine/bp/LoopySchedule.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <utility>
#include <vector>

using namespace bp;

namespace {

// Residual belief propagation (Elidan, McGraw & Koller 2006): every factor
// message has a candidate, the message its factor would send now; the
// residual is the L-inf distance between candidate and message. Each step
// applies the candidate of largest residual and recomputes the candidates
// it invalidates: applying f -> v changes v's messages to its other factors
// g, and so the candidates of g. One sweep is as many steps as the graph has
// edges (libDAI counts its SEQMAX iterations the same way), so tolerance and
// maxIterations mean what they mean for the other schedules.
//
// Damping (if set) applies when a candidate is applied, as libDAI does:
// message = (1 - damping) * candidate + damping * message.
class ResidualSchedule : public SweepSchedule {
protected:
    void start(BPCore& core) override {
        const CompiledGraph& g = core.graph();
        candidate_.assign(g.messageBufferSize(), 0.0);
        residual_.assign(us(g.edgeCount()), 0.0);
        queue_.clear();
        for (int f = 0; f < g.factorCount(); ++f) refresh(core, f, -1);
    }

    void sweep(BPCore& core) override {
        const CompiledGraph& g = core.graph();
        const double damping = core.options().damping;
        double* f2v = core.f2v();
        for (int step = 0; step < g.edgeCount() && !queue_.empty(); ++step) {
            const auto top = queue_.begin();
            if (!(-top->first > 0.0)) break;  // every message is its own candidate: a fixed point
            const int e = top->second;
            const int c = g.edgeStates(e);
            const std::size_t off = g.messageOffset(e);
            double* m = f2v + off;
            const double* cand = candidate_.data() + off;
            double left = 0.0;  // the residual that damping leaves
            if (damping == 0.0) {
                std::copy(cand, cand + c, m);
            } else {
                for (int i = 0; i < c; ++i) {
                    m[i] = (1.0 - damping) * cand[i] + damping * m[i];
                    left = std::max(left, std::fabs(cand[i] - m[i]));
                }
            }
            setResidual(e, left);
            // v's messages to its other factors changed: so did their candidates.
            const int v = g.edgeVariable(e);
            for (const int* p = g.variableEdgesBegin(v); p != g.variableEdgesEnd(v); ++p)
                if (*p != e) refresh(core, g.edgeFactor(*p), *p);
        }
    }

    // refresh() forms every input it reads.
    bool formsItsInputs() const override { return true; }

private:
    // New candidates of factor f (from messages formed on the fly) and
    // their residuals; `from` is the edge through which f's input changed,
    // whose own candidate cannot have (eq. A.8 leaves out that input).
    void refresh(BPCore& core, int f, int from) {
        const CompiledGraph& g = core.graph();
        const int d = g.degree(f);
        if (d == 0) return;
        const int e0 = g.firstEdge(f);
        for (int a = 0; a < d; ++a) core.formVariableToFactor(e0 + a, false);
        core.updateFactor(f, core.work(0), core.f2v(), candidate_.data(), 0.0, -1);
        const double* f2v = core.f2v();
        for (int a = 0; a < d; ++a) {
            const int e = e0 + a;
            if (e == from) continue;
            const std::size_t off = g.messageOffset(e);
            double r = 0.0;
            for (int i = 0, c = g.edgeStates(e); i < c; ++i)
                r = std::max(r, std::fabs(candidate_[off + us(i)] - f2v[off + us(i)]));
            setResidual(e, r);
        }
    }

    void setResidual(int e, double r) {
        double& current = residual_[us(e)];
        queue_.erase({-current, e});
        current = r;
        queue_.insert({-r, e});
    }

    std::vector<double> candidate_;  // same layout as the message buffers
    std::vector<double> residual_;   // per edge
    // (-residual, edge): the first entry is the largest residual, ties to
    // the lowest edge, so runs are deterministic.
    std::set<std::pair<double, int>> queue_;
};

}  // namespace

std::unique_ptr<LoopySchedule> makeResidualSchedule() { return std::make_unique<ResidualSchedule>(); }
