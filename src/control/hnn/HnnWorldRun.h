#pragma once

#include "control/hnn/HnnExplorer.h"
#include "control/hnn/PathPenalty.h"
#include "trainers/hnn/HnnLearner.h"

#include <atomic>
#include <cstdint>
#include <functional>
#include <vector>

// Everything one training run of §4.6 needs besides the world.
struct HnnRunSettings {
    std::vector<int> levels{36, 18, 6};  // states per level
    double destinationWeight = 0.9;      // alpha of eq. 4.5
    HnnLearningSettings learning = HnnLearningSettings::dissertation();
    HnnExplorer::Settings exploration;
    long trainingSteps = 70000;
    long evaluationInterval = 2000;  // path penalties measured every this many steps
    double trainingNoise = 0;        // probability the executed action is a random one
    double evaluationNoise = 0;      // the same, in eq. 4.15's known outcomes
};

// One world trained from scratch and evaluated along the way.
struct HnnRunResult {
    std::vector<long> evaluationSteps;
    // Per evaluation: the mean penalty and the per-group means.
    std::vector<double> meanPenalty;
    std::vector<std::vector<double>> groupPenalty;
    PathPenalties final;  // after the last step
    std::vector<double> policy;  // the evaluation controller's, after training
    bool converged = false;      // every pair reached at the end
    bool cancelled = false;
};

// Deterministic in (world, settings, seed). `cancel` is polled between steps.
HnnRunResult runHnnWorld(const NavigationGraph& world, const HnnRunSettings& settings, std::uint64_t seed,
                         const std::atomic<bool>* cancel = nullptr,
                         const std::function<void(long step)>& onEvaluation = {});
