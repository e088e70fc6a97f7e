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
    // The network's message cut (HnnNetwork::setRelativeCutoff); 0 computes
    // every term.
    double messageCutoff = HnnNetwork::defaultRelativeCutoff;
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

// Called after each evaluation with the step and the result so far.
using HnnEvaluationCallback = std::function<void(long step, const HnnRunResult& sofar)>;
// Called after every training step (1-based) with where the agent is now and
// the goal the exploration controller pursues (-1 during its random
// actions): what a view needs to draw the agent. It runs on the training
// thread once per step, so it must be cheap (record, do not draw).
using HnnStepObserver = std::function<void(long step, int position, int goal)>;

// Trains `network` (from whatever it has learned) for settings.trainingSteps
// steps: the exploration controller picks actions, the world executes them
// (with the training noise), the learner learns from each; evaluates every
// settings.evaluationInterval steps and at the end. settings.levels and
// destinationWeight are the network's own here. Deterministic in (network,
// world, settings, seed); `cancel` is polled between steps. `onStep`, when
// given, watches every step without changing the run.
HnnRunResult runHnnTraining(HnnNetwork& network, const NavigationGraph& world, const HnnRunSettings& settings,
                            std::uint64_t seed, const std::atomic<bool>* cancel = nullptr,
                            const HnnEvaluationCallback& onEvaluation = {}, const HnnStepObserver& onStep = {});

// A new network of settings.levels, trained from scratch on the world.
HnnRunResult runHnnWorld(const NavigationGraph& world, const HnnRunSettings& settings, std::uint64_t seed,
                         const std::atomic<bool>* cancel = nullptr, const HnnEvaluationCallback& onEvaluation = {});
