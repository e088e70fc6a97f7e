#include "factorgraph/engine/CompiledGraph.h"

#include "factorgraph/engine/FactorKernels.h"
#include "framework/FWError.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace {

int findRoot(std::vector<int>& parent, int x) {
    while (parent[static_cast<std::size_t>(x)] != x) {
        parent[static_cast<std::size_t>(x)] = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(x)])];
        x = parent[static_cast<std::size_t>(x)];
    }
    return x;
}

}  // namespace

CompiledGraph::CompiledGraph(const DiscreteModel& model) {
    model.validate();
    const std::size_t nv = model.variables.size();
    const std::size_t nf = model.factors.size();
    states_.resize(nv);
    labels_.resize(nv);
    for (std::size_t v = 0; v < nv; ++v) {
        states_[v] = model.variables[v].states;
        labels_[v] = model.variables[v].label;
    }
    factorTableOffset_.assign(nf + 1, 0);
    factorEdgeStart_.assign(nf + 1, 0);
    cpd_.assign(nf, 0);
    rules_.assign(nf, nullptr);
    std::size_t totalTable = 0;
    std::size_t totalEdges = 0;
    for (std::size_t f = 0; f < nf; ++f) {
        const DiscreteFactor& fac = model.factors[f];
        if (fac.variables.size() > static_cast<std::size_t>(FactorKernels::kMaxDegree))
            throw FWError("factor " + std::to_string(f) + " has " + std::to_string(fac.variables.size()) +
                          " variables; at most " + std::to_string(FactorKernels::kMaxDegree) + " are supported");
        totalTable += fac.table.size();
        totalEdges += fac.variables.size();
        factorTableOffset_[f + 1] = totalTable;
        factorEdgeStart_[f + 1] = static_cast<int>(totalEdges);
        cpd_[f] = fac.cpd ? 1 : 0;
        if (f < model.rules.size()) rules_[f] = model.rules[f];
    }
    tables_.resize(totalTable);
    edgeVariable_.resize(totalEdges);
    edgeFactor_.resize(totalEdges);
    edgeStates_.resize(totalEdges);
    edgeStride_.resize(totalEdges);
    edgeMessageOffset_.assign(totalEdges + 1, 0);
    std::vector<int> varDegree(nv, 0);
    std::size_t msg = 0;
    for (std::size_t f = 0; f < nf; ++f) {
        const DiscreteFactor& fac = model.factors[f];
        std::copy(fac.table.begin(), fac.table.end(), tables_.begin() + static_cast<std::ptrdiff_t>(factorTableOffset_[f]));
        std::size_t stride = 1;
        for (std::size_t a = 0; a < fac.variables.size(); ++a) {
            const std::size_t e = static_cast<std::size_t>(factorEdgeStart_[f]) + a;
            const int v = fac.variables[a];
            edgeVariable_[e] = v;
            edgeFactor_[e] = static_cast<int>(f);
            edgeStates_[e] = states_[static_cast<std::size_t>(v)];
            edgeStride_[e] = stride;
            stride *= static_cast<std::size_t>(edgeStates_[e]);
            edgeMessageOffset_[e] = msg;
            msg += static_cast<std::size_t>(edgeStates_[e]);
            edgeMessageOffset_[e + 1] = msg;
            ++varDegree[static_cast<std::size_t>(v)];
        }
        maxScratch_ = std::max(maxScratch_, FactorKernels::scratchSize(factorDims(static_cast<int>(f)),
                                                                        static_cast<int>(fac.variables.size())));
        maxTable_ = std::max(maxTable_, fac.table.size());
    }
    varEdgeStart_.assign(nv + 1, 0);
    for (std::size_t v = 0; v < nv; ++v) varEdgeStart_[v + 1] = varEdgeStart_[v] + varDegree[v];
    varEdges_.resize(totalEdges);
    std::vector<int> fill(varEdgeStart_.begin(), varEdgeStart_.end() - 1);
    for (std::size_t e = 0; e < totalEdges; ++e)
        varEdges_[static_cast<std::size_t>(fill[static_cast<std::size_t>(edgeVariable_[e])]++)] = static_cast<int>(e);

    // Forest test: an edge joining two nodes already connected closes a cycle.
    std::vector<int> parent(nv + nf);
    std::iota(parent.begin(), parent.end(), 0);
    for (std::size_t e = 0; e < totalEdges && forest_; ++e) {
        const int a = findRoot(parent, edgeVariable_[e]);
        const int b = findRoot(parent, static_cast<int>(nv) + edgeFactor_[e]);
        if (a == b)
            forest_ = false;
        else
            parent[static_cast<std::size_t>(a)] = b;
    }
    cpdCache_.assign(nf, {});
    cpdValid_.assign(nf, 0);
}

void CompiledGraph::setFactorTable(int f, const double* values) {
    if (f < 0 || f >= factorCount()) throw FWError("setFactorTable: no factor " + std::to_string(f));
    const std::size_t n = tableSize(f);
    for (std::size_t i = 0; i < n; ++i) {
        if (!std::isfinite(values[i]) || values[i] < 0.0)
            throw FWError("factor " + std::to_string(f) + " entry " + std::to_string(i) + " is " +
                          std::to_string(values[i]) + "; entries must be finite and >= 0");
    }
    std::copy(values, values + n, tables_.begin() + static_cast<std::ptrdiff_t>(tableOffset(f)));
    cpdValid_[uf(f)] = 0;
}

const double* CompiledGraph::cpdTable(int f, int axis) const {
    const std::size_t n = tableSize(f);
    if (!cpdValid_[uf(f)]) {
        const int d = degree(f);
        std::vector<double>& cache = cpdCache_[uf(f)];
        cache.resize(static_cast<std::size_t>(d) * n);
        const double* t = table(f);
        const int* dims = factorDims(f);
        const std::size_t* strides = factorStrides(f);
        std::vector<double> sums;
        for (int k = 0; k < d; ++k) {
            double* dst = cache.data() + static_cast<std::size_t>(k) * n;
            const std::size_t inner = strides[k];
            const std::size_t ck = static_cast<std::size_t>(dims[k]);
            const std::size_t block = inner * ck;
            sums.assign(inner, 0.0);
            for (std::size_t o = 0; o < n; o += block) {
                std::fill(sums.begin(), sums.end(), 0.0);
                for (std::size_t x = 0; x < ck; ++x) {
                    const double* row = t + o + x * inner;
                    for (std::size_t i = 0; i < inner; ++i) sums[i] += row[i];
                }
                for (std::size_t x = 0; x < ck; ++x) {
                    const double* row = t + o + x * inner;
                    double* out = dst + o + x * inner;
                    for (std::size_t i = 0; i < inner; ++i) out[i] = sums[i] > 0.0 ? row[i] / sums[i] : 0.0;
                }
            }
        }
        cpdValid_[uf(f)] = 1;
    }
    return cpdCache_[uf(f)].data() + static_cast<std::size_t>(axis) * n;
}

void CompiledGraph::refreshCpdCaches() const {
    for (int f = 0; f < factorCount(); ++f)
        if (isCpd(f) && degree(f) > 0) cpdTable(f, 0);
}
