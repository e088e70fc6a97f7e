#pragma once

#include <cstddef>
#include <vector>

class CompiledGraph;

// Repairs a decoded MAP assignment of probability zero. Max-product BP on a
// loopy graph with many zeros in its tables (pedigrees, constraint
// problems) can decode an assignment that violates some factor: greedy
// decoding runs into a loop whose constraints contradict choices made
// earlier, and single-variable moves cannot leave such a state. This is a
// backtracking search that keeps every factor generalised arc consistent
// (a state stays possible only while each factor of its variable has a
// non-zero entry using it and only possible states of the others), picks
// the variable with the fewest possible states next, and tries its states
// by decreasing preference (the max-marginals; the given assignment's
// state first among equals). It is complete: it finds an assignment of
// positive probability if one exists, unless the budget runs out first.
namespace MapSearch {

struct Inputs {
    const CompiledGraph& graph;
    const double* evidence;                 // per variable, at varOffset[v]
    const double* preference;               // per variable, at varOffset[v]: larger is tried first
    const std::vector<std::size_t>& varOffset;
};

// On success writes the assignment to x and returns true; otherwise leaves
// x unchanged. budget = the work allowed, in table entries read (each
// revision of a factor reads its whole table; choosing the next variable
// counts one per variable).
bool findPositiveAssignment(const Inputs& in, std::vector<int>& x, std::size_t budget);

}  // namespace MapSearch
