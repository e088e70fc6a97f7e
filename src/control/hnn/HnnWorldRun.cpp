#include "control/hnn/HnnWorldRun.h"

#include "datasources/worlds/PortableRandom.h"

#include <cmath>

HnnRunResult runHnnWorld(const NavigationGraph& world, const HnnRunSettings& settings, std::uint64_t seed,
                         const std::atomic<bool>* cancel, const HnnEvaluationCallback& onEvaluation) {
    HnnNetwork network(HnnShape{world.positions, settings.levels, world.actions});
    network.setDestinationWeight(settings.destinationWeight);
    return runHnnTraining(network, world, settings, seed, cancel, onEvaluation);
}

HnnRunResult runHnnTraining(HnnNetwork& network, const NavigationGraph& world, const HnnRunSettings& settings,
                            std::uint64_t seed, const std::atomic<bool>* cancel,
                            const HnnEvaluationCallback& onEvaluation, const HnnStepObserver& onStep) {
    network.setRelativeCutoff(settings.messageCutoff);
    HnnLearner learner(network, settings.learning);
    PortableRandom random(seed);
    HnnExplorer explorer(world, settings.exploration, random.below(world.positions));
    const std::vector<int> distances = world.allDistances();

    HnnRunResult result;
    auto evaluate = [&](long step) {
        result.policy = evaluationPolicy(network);
        result.final = evaluatePathPenalties(world, result.policy, settings.evaluationNoise, distances);
        result.evaluationSteps.push_back(step);
        result.meanPenalty.push_back(result.final.mean);
        result.groupPenalty.push_back(result.final.groupMean);
        result.converged = result.final.allReached && std::isfinite(result.final.mean);
        if (onEvaluation) onEvaluation(step, result);
    };
    for (long step = 1; step <= settings.trainingSteps; ++step) {
        if (cancel && cancel->load(std::memory_order_relaxed)) {
            result.cancelled = true;
            return result;
        }
        const int from = explorer.position();
        int action = explorer.chooseAction(network, random);
        if (settings.trainingNoise > 0 && random.chance(settings.trainingNoise)) action = random.below(world.actions);
        const int to = world.nextOf(from, action);
        learner.learn(network, from, action, to, random);
        explorer.moved(to, random);
        if (onStep) onStep(step, explorer.position(), explorer.goal());
        if (settings.evaluationInterval > 0 && step % settings.evaluationInterval == 0) evaluate(step);
    }
    if (result.evaluationSteps.empty() || result.evaluationSteps.back() != settings.trainingSteps)
        evaluate(settings.trainingSteps);
    return result;
}
