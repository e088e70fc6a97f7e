#include "control/hnn/HnnGraphTraining.h"

#include "datasources/worlds/NavigationWorld.h"
#include "factorgraph/FactorGraph.h"
#include "factorgraph/hnn/HnnGraphBinding.h"
#include "framework/FWError.h"
#include "trainers/hnn/HnnTrainer.h"

namespace {
const HnnGraphBinding bindingOf(const HnnTrainer& trainer) {
    if (!trainer.graph()) throw FWError("the trainer has no HNN graph to train", trainer.errorLocation("graph"));
    if (!trainer.world()) throw FWError("the trainer has no world to explore", trainer.errorLocation("world"));
    const HnnGraphBinding binding(*trainer.graph());
    const HnnShape& shape = binding.shape();
    const NavigationGraph& world = trainer.world()->graph();
    if (shape.positions != world.positions || shape.actions != world.actions)
        throw FWError("the HNN takes " + std::to_string(shape.positions) + " positions and " +
                          std::to_string(shape.actions) + " actions, the world has " +
                          std::to_string(world.positions) + " and " + std::to_string(world.actions),
                      trainer.errorLocation("world"));
    return binding;
}
}  // namespace

HnnRunSettings hnnRunSettingsOf(const HnnTrainer& trainer) {
    const HnnGraphBinding binding = bindingOf(trainer);
    HnnRunSettings s;
    s.levels = binding.shape().levels;
    s.learning = trainer.learningSettings(binding);
    s.exploration.randomActions = trainer.randomActions();
    s.exploration.stepsPerGoal = trainer.stepsPerGoal();
    s.trainingSteps = trainer.trainingSteps();
    s.evaluationInterval = trainer.evaluationInterval();
    s.trainingNoise = trainer.world()->trainingNoise();
    s.evaluationNoise = trainer.world()->evaluationNoise();
    return s;
}

HnnGraphTraining trainHnnGraph(const HnnTrainer& trainer, const std::atomic<bool>* cancel,
                               const HnnEvaluationCallback& onEvaluation, const HnnStepObserver& onStep) {
    const HnnGraphBinding binding = bindingOf(trainer);
    const HnnRunSettings settings = hnnRunSettingsOf(trainer);
    HnnGraphTraining out{binding.compile(), {}};
    // Each run continues the seed sequence, so that two runs of N steps do
    // not repeat the same exploration.
    const std::uint64_t seed = static_cast<std::uint64_t>(trainer.seed()) * 1000003ULL +
                               static_cast<std::uint64_t>(trainer.stepsTrained());
    out.result = runHnnTraining(out.network, trainer.world()->graph(), settings, seed, cancel, onEvaluation, onStep);
    return out;
}
