#pragma once

#include <vector>

// Editing operations on dense factor tables in the engine's memory order
// (first axis fastest). dims are the state counts per axis; every function
// checks that table.size() is their product and throws FWError otherwise.
// They return the new table; the caller updates its dims the same way
// (addAxis inserts newStates at `position`, removeAxis erases `axis`, ...).
namespace TableOps {

// Inserts a new axis with newStates states at `position` (0 .. dims.size()).
// The values are replicated along the new axis, so the function of the old
// variables is unchanged: f'(x, y) = f(x) for every state y.
std::vector<double> addAxis(const std::vector<double>& table, const std::vector<int>& dims, int position,
                            int newStates);

// Sums `axis` out: f'(x) = sum_y f(x, y).
std::vector<double> removeAxis(const std::vector<double>& table, const std::vector<int>& dims, int axis);

// Resamples `axis` to newStates states. State j of n states has its centre
// at (j + 0.5) / n on [0, 1]; the new value at each new centre is the
// linear interpolation between the two neighbouring old centres (clamped
// to the first / last old state beyond them). newStates == old count gives
// the table back unchanged; a function that is linear in the centre
// position is kept exactly between the outer centres.
std::vector<double> resizeAxis(const std::vector<double>& table, const std::vector<int>& dims, int axis,
                               int newStates);

// Reorders the axes: new axis i is old axis newOrder[i] (a permutation).
// f'(x_{newOrder[0]}, x_{newOrder[1]}, ...) = f(x_0, x_1, ...).
std::vector<double> permuteAxes(const std::vector<double>& table, const std::vector<int>& dims,
                                const std::vector<int>& newOrder);

// The dims after permuteAxes: newDims[i] = dims[newOrder[i]].
std::vector<int> permutedDims(const std::vector<int>& dims, const std::vector<int>& newOrder);

}  // namespace TableOps
