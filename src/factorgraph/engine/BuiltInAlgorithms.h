#pragma once

#include "factorgraph/engine/InferenceAlgorithm.h"

#include <memory>

// The registry's built-in methods: belief propagation (bp, maxprod) and the
// junction tree (exact, exact-map). Settings are canonical.
namespace BuiltInAlgorithms {
std::unique_ptr<InferenceAlgorithm> createBeliefPropagation(const CompiledGraph& graph,
                                                            const InferenceSettings& settings);
std::unique_ptr<InferenceAlgorithm> createExact(const CompiledGraph& graph, const InferenceSettings& settings);
}  // namespace BuiltInAlgorithms
