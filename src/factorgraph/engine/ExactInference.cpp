#include "factorgraph/engine/ExactInference.h"

#include "framework/FWError.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace {

std::size_t us(int i) { return static_cast<std::size_t>(i); }

double evidenceAt(const Evidence& ev, int v, int s) {
    if (ev.empty() || ev[us(v)].empty()) return 1.0;
    return ev[us(v)][us(s)];
}

std::size_t tableIndex(const DiscreteModel& m, const DiscreteFactor& f, const std::vector<int>& x) {
    std::size_t idx = 0, stride = 1;
    for (int v : f.variables) {
        idx += stride * us(x[us(v)]);
        stride *= us(m.variables[us(v)].states);
    }
    return idx;
}

void normalise(std::vector<double>& p) {
    double s = 0.0;
    for (double x : p) s += x;
    if (s > 0.0)
        for (double& x : p) x /= s;
}

}  // namespace

void ExactInference::checkEvidence(const DiscreteModel& model, const Evidence& evidence) {
    const std::size_t nv = model.variables.size();
    if (!evidence.empty() && evidence.size() != nv)
        throw FWError("evidence has " + std::to_string(evidence.size()) + " entries; the model has " +
                      std::to_string(nv) + " variables");
    for (std::size_t v = 0; v < evidence.size(); ++v)
        if (!evidence[v].empty() && evidence[v].size() != us(model.variables[v].states))
            throw FWError("evidence for variable " + std::to_string(v) + " has the wrong number of states",
                          modelVariableLocation(v));
    for (std::size_t v = 0; v < evidence.size(); ++v)
        for (double x : evidence[v])
            if (!std::isfinite(x) || x < 0.0)
                throw FWError("evidence for variable " + std::to_string(v) + " ('" + model.variables[v].label +
                              "') has the entry " + std::to_string(x) + "; entries must be finite and >= 0",
                              modelVariableLocation(v));
}

double ExactInference::logScore(const DiscreteModel& model, const Evidence& evidence, const std::vector<int>& x) {
    double s = 0.0;
    for (std::size_t v = 0; v < model.variables.size(); ++v)
        s += std::log(evidenceAt(evidence, static_cast<int>(v), x[v]));
    for (const DiscreteFactor& f : model.factors) s += std::log(f.table[tableIndex(model, f, x)]);
    return s;
}

ExactResult ExactInference::run(const DiscreteModel& model, const Evidence& evidence, double maxJointStates) {
    model.validate();
    checkEvidence(model, evidence);
    const std::size_t nv = model.variables.size();
    double joint = 1.0;
    for (const DiscreteVariable& v : model.variables) joint *= v.states;
    if (joint > maxJointStates)
        throw FWError("exact inference refused: " + std::to_string(joint) + " joint states (limit " +
                      std::to_string(maxJointStates) + ")");

    ExactResult r;
    r.marginals.resize(nv);
    r.maxMarginals.resize(nv);
    for (std::size_t v = 0; v < nv; ++v) {
        r.marginals[v].assign(us(model.variables[v].states), 0.0);
        r.maxMarginals[v].assign(us(model.variables[v].states), 0.0);
    }
    r.factorBeliefs.resize(model.factors.size());
    for (std::size_t f = 0; f < model.factors.size(); ++f) r.factorBeliefs[f].assign(model.factors[f].table.size(), 0.0);

    // Two passes in the log domain (max, then sum of exp(score - max)) so
    // that many small factors cannot underflow.
    const auto total = static_cast<std::size_t>(joint);
    std::vector<int> x(nv, 0);
    auto advance = [&]() {
        for (std::size_t v = 0; v < nv && ++x[v] == model.variables[v].states; ++v) x[v] = 0;
    };
    double best = -std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < total; ++k, advance()) {
        const double s = logScore(model, evidence, x);
        if (s > best) {
            best = s;
            r.map = x;
        }
    }
    if (!(best > -std::numeric_limits<double>::infinity()))
        throw FWError("evidence has probability zero: every joint state has probability zero");
    r.mapLogScore = best;
    std::fill(x.begin(), x.end(), 0);
    double z = 0.0;
    for (std::size_t k = 0; k < total; ++k, advance()) {
        const double s = logScore(model, evidence, x);
        const double w = std::exp(s - best);
        if (w == 0.0) continue;
        z += w;
        for (std::size_t v = 0; v < nv; ++v) {
            r.marginals[v][us(x[v])] += w;
            double& mm = r.maxMarginals[v][us(x[v])];
            mm = std::max(mm, w);
        }
        for (std::size_t f = 0; f < model.factors.size(); ++f)
            r.factorBeliefs[f][tableIndex(model, model.factors[f], x)] += w;
    }
    r.logZ = best + std::log(z);
    for (auto& p : r.marginals) normalise(p);
    for (auto& p : r.maxMarginals) normalise(p);
    for (auto& p : r.factorBeliefs) normalise(p);
    return r;
}
