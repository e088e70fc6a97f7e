#pragma once

// Seeded random factor graphs for the engine tests.

#include "factorgraph/engine/DiscreteModel.h"

#include <algorithm>
#include <random>
#include <string>
#include <vector>

namespace testmodels {

inline std::vector<double> randomTable(std::mt19937& rng, std::size_t n, double zeroFraction = 0.0) {
    std::uniform_real_distribution<double> u(0.05, 1.0), z(0.0, 1.0);
    std::vector<double> t(n);
    for (double& x : t) x = z(rng) < zeroFraction ? 0.0 : u(rng);
    return t;
}

inline void addFactor(DiscreteModel& m, std::mt19937& rng, std::vector<int> vars) {
    std::shuffle(vars.begin(), vars.end(), rng);  // axis order differs from variable order
    DiscreteFactor f;
    f.variables = vars;
    f.table = randomTable(rng, m.tableSize(f));
    m.factors.push_back(std::move(f));
}

// A random factor tree: each factor of degree 1..3 attaches to one existing
// variable and brings degree-1 new ones; 2..4 states per variable.
inline DiscreteModel randomTree(unsigned seed, int factors) {
    std::mt19937 rng(seed);
    std::uniform_int_distribution<int> states(2, 4), degree(1, 3);
    DiscreteModel m;
    m.variables.push_back({"v0", states(rng)});
    for (int k = 0; k < factors; ++k) {
        const int d = degree(rng);
        std::uniform_int_distribution<int> pick(0, static_cast<int>(m.variables.size()) - 1);
        std::vector<int> vars{pick(rng)};
        for (int j = 1; j < d; ++j) {
            vars.push_back(static_cast<int>(m.variables.size()));
            m.variables.push_back({"v" + std::to_string(m.variables.size()), states(rng)});
        }
        addFactor(m, rng, vars);
    }
    return m;
}

// A random connected loopy graph: a spanning tree of pairwise factors plus
// `extra` factors of degree 1..3 on random distinct variables.
inline DiscreteModel randomLoopy(unsigned seed, int variables, int extra) {
    std::mt19937 rng(seed);
    std::uniform_int_distribution<int> states(2, 4), degree(1, 3);
    DiscreteModel m;
    for (int v = 0; v < variables; ++v) m.variables.push_back({"v" + std::to_string(v), states(rng)});
    for (int v = 1; v < variables; ++v) {
        std::uniform_int_distribution<int> pick(0, v - 1);
        addFactor(m, rng, {pick(rng), v});
    }
    for (int k = 0; k < extra; ++k) {
        std::vector<int> all(static_cast<std::size_t>(variables));
        for (int v = 0; v < variables; ++v) all[static_cast<std::size_t>(v)] = v;
        std::shuffle(all.begin(), all.end(), rng);
        all.resize(static_cast<std::size_t>(std::min(degree(rng), variables)));
        addFactor(m, rng, all);
    }
    return m;
}

}  // namespace testmodels
