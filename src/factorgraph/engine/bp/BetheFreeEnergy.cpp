#include "factorgraph/engine/bp/BetheFreeEnergy.h"

#include "factorgraph/engine/FactorKernels.h"
#include "factorgraph/engine/ThreadPool.h"
#include "factorgraph/engine/bp/BPCore.h"

#include <cmath>

using namespace bp;

namespace {

// Factor f's share of the Bethe logZ: -KL(b_a || f_a), or log f_a for a
// constant factor. (x - y and x + (-y) round alike, so adding this equals
// subtracting the KL.)
double factorTerm(const BPCore& core, int f, BPCore::Work& w) {
    const CompiledGraph& graph = core.graph();
    const int d = graph.degree(f);
    if (d <= 0) return std::log(graph.table(f)[0]);  // (d < 0 never happens; tells the compiler in[] is set)
    // KL(b_a || f_a) with b_a = f_a * prod_j m_j / Z_a: where b_a > 0,
    // log(b_a / f_a) = sum_j log m_j(x_j) - log Z_a, so
    // KL = sum_j sum_x B_j(x) log m_j(x) - log Z_a with B_j the marginal of
    // b_a on axis j, B_j = m_j * out_j / Z_a (out_j from eq. A.8). One kernel
    // call and sum_j |X_j| logs instead of a log per table entry.
    const int* dims = graph.factorDims(f);
    const double* in[FactorKernels::kMaxDegree];
    double* out[FactorKernels::kMaxDegree];
    double* o = w.out.data();
    for (int a = 0; a < d; ++a) {
        in[a] = core.v2f() + graph.messageOffset(graph.firstEdge(f) + a);
        out[a] = o;
        o += dims[a];
    }
    FactorKernels::sumProduct(graph.table(f), dims, d, in, out, w.scratch.data(), -1);
    double z = 0.0;
    for (int x = 0; x < dims[0]; ++x) z += in[0][x] * out[0][x];
    // A factor with its own rule and a table that is zero under the current
    // messages (its belief is uniform, BPCore) adds nothing.
    if (!(z > 0.0) && graph.rule(f)) return 0.0;
    double kl = -std::log(z);
    for (int a = 0; a < d; ++a)
        for (int x = 0; x < dims[a]; ++x) {
            const double bj = in[a][x] * out[a][x] / z;
            if (bj > 0.0) kl += bj * std::log(in[a][x]);
        }
    return -kl;
}

}  // namespace

double BetheFreeEnergy::logZ(BPCore& core) {
    const CompiledGraph& graph = core.graph();
    // libDAI's Bethe free energy: sum_i (1 - n_i) H(b_i) - sum_a KL(b_a || f_a),
    // plus sum_i sum_x b_i(x) log e_i(x) (the evidence as unary factors).
    // The terms are computed in the threads' chunks and then added up in
    // model order by one thread, so the sum does not depend on the threads.
    const int nv = graph.variableCount();
    terms_.resize(us(nv) + us(graph.factorCount()));
    double* termV = terms_.data();
    double* termF = terms_.data() + nv;
    auto variables = [&](int begin, int end) {
        for (int v = begin; v < end; ++v) {
            const double* b = core.variableBeliefs() + core.variableOffset(v);
            const double* e = core.evidence() + core.variableOffset(v);
            double h = 0.0, le = 0.0;
            for (int i = 0; i < graph.states(v); ++i)
                if (b[i] > 0.0) {
                    h -= b[i] * std::log(b[i]);
                    if (e[i] != 1.0) le += b[i] * std::log(e[i]);  // exact: le is never -0, log 1 = +0
                }
            termV[v] = (1.0 - graph.variableDegree(v)) * h + le;
        }
    };
    auto factors = [&](BPCore::Work& w, int begin, int end) {
        for (int f = begin; f < end; ++f) termF[f] = factorTerm(core, f, w);
    };
    if (ThreadPool* pool = core.pool()) {
        pool->run([&](int t) {
            variables(core.variableChunkBegin(t), core.variableChunkEnd(t));
            factors(core.work(t), core.factorChunkBegin(t), core.factorChunkEnd(t));
        });
    } else {
        variables(0, nv);
        factors(core.work(0), 0, graph.factorCount());
    }
    double sum = 0.0;
    for (const double x : terms_) sum += x;
    return sum;
}

