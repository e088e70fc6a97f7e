#pragma once

#include "factorgraph/FactorGraph.h"
#include "factorgraph/FactorNode.h"
#include "factorgraph/VariableNode.h"

#include <random>

// A random graph of `variables` variables (2-4 states) and `factors` factors
// of degree 1-3 with random positive tables; seeded, so failures reproduce.
inline void buildRandomGraph(FactorGraph& g, int variables, int factors, unsigned seed) {
    std::mt19937 rng(seed);
    std::vector<VariableNode*> vars;
    for (int i = 0; i < variables; ++i)
        vars.push_back(g.addVariable(QStringLiteral("v%1").arg(i), 2 + static_cast<int>(rng() % 3)));
    for (int i = 0; i < factors; ++i) {
        std::vector<VariableNode*> scope;
        const int degree = 1 + static_cast<int>(rng() % 3);
        for (int k = 0; k < degree; ++k) {
            VariableNode* v = vars[rng() % vars.size()];
            if (std::find(scope.begin(), scope.end(), v) == scope.end()) scope.push_back(v);
        }
        FactorNode* f = g.addFactor(QStringLiteral("f%1").arg(i), scope);
        f->fillRandom(seed * 1000u + static_cast<unsigned>(i));
    }
}

// The unnormalised global function prod_a f_a(x_a) at a full assignment
// given by variable name.
inline double globalFunction(const FactorGraph& g, const std::map<const VariableNode*, int>& x) {
    double p = 1;
    for (FactorNode* f : g.factors()) {
        std::vector<int> states;
        for (VariableNode* v : f->variables()) states.push_back(x.at(v));
        p *= f->entry(states);
    }
    return p;
}

inline std::map<const VariableNode*, int> randomAssignment(const FactorGraph& g, std::mt19937& rng) {
    std::map<const VariableNode*, int> x;
    for (VariableNode* v : g.variables()) x[v] = static_cast<int>(rng() % static_cast<unsigned>(v->states()));
    return x;
}
