#pragma once

#include <vector>

class VariableNode;

// What an observed VariableNode asks for its evidence. Defined here so that
// the engine's layer does not depend on data sources: DataVariable (in
// src/datasources) implements it, and a VariableNode links to it.
class EvidenceSource {
public:
    virtual ~EvidenceSource() = default;
    // A non-negative likelihood per state of `variable` (a one-hot vector
    // for a single observed state, a population code for a soft one), or
    // an empty vector when there is no observation now.
    virtual std::vector<double> evidenceFor(const VariableNode& variable) const = 0;
};
