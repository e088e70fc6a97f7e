#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

// The plain, Qt-free description of a discrete factor graph that the
// inference engine compiles and that the file readers (.fg, .uai) produce.
// The editable FWSerializable graph (FactorGraph, VariableNode, FactorNode)
// converts itself into this form; so do the importers.
//
// Table memory order: the FIRST variable of a factor varies fastest, as in
// libDAI's .fg files:  index = s_0 + c_0 * (s_1 + c_1 * (s_2 + ...)).

class FactorMessageRule;
struct FWErrorLocation;

// Where an engine error about one element of a model is: location type
// "factor" or "variable" with the element's index as the id. A FactorGraph
// turns it into the node's own location (FactorGraph::inGraphTerms).
FWErrorLocation modelFactorLocation(std::size_t factor);
FWErrorLocation modelVariableLocation(std::size_t variable);

struct DiscreteVariable {
    std::string label;   // .fg label, UAI index, or the setup's variable name
    int states = 0;      // >= 1
};

struct DiscreteFactor {
    std::vector<int> variables;  // indices into DiscreteModel::variables; axis order; no repeats
    std::vector<double> table;   // product of the variables' state counts entries, >= 0, finite
    // Directed (CPD) mode, Fig. 3.11: each outgoing message is computed with
    // the table normalised along that message's output axis.
    bool cpd = false;
};

struct DiscreteModel {
    std::vector<DiscreteVariable> variables;
    std::vector<DiscreteFactor> factors;
    // Node types with their own message rule (Table 2.3): either empty, or
    // one entry per factor, null for the standard sum-/max-product rule.
    // See FactorMessageRule.h.
    std::vector<std::shared_ptr<const FactorMessageRule>> rules;

    // Throws FWError naming the factor/variable when the model is
    // inconsistent: unknown or repeated variable index, table size not the
    // product of the state counts, negative / NaN / infinite entries,
    // variables with < 1 state.
    void validate() const;

    std::size_t tableSize(const DiscreteFactor& f) const {
        std::size_t n = 1;
        for (int v : f.variables) n *= static_cast<std::size_t>(variables[static_cast<std::size_t>(v)].states);
        return n;
    }
};

// Evidence for one variable: empty = unobserved (uniform), otherwise a
// non-negative likelihood vector with one entry per state (a one-hot vector
// clamps the variable; a population code is a soft vector, §3.2.7).
using Evidence = std::vector<std::vector<double>>;
