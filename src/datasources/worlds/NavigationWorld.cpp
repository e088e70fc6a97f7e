#include "datasources/worlds/NavigationWorld.h"

#include "framework/FWError.h"
#include "framework/FWParameterCheck.h"
#include "framework/FWParameterSynchronizationInterface.h"
#include "framework/FWSerializableFactory.h"

#include <cmath>
#include <utility>

REGISTER_ABSTRACT_SERIALIZABLE(NavigationWorld, ExtendedConnectorClass)

NavigationWorld::NavigationWorld(const QString& name, FWSerializable* parent) : ExtendedConnectorClass(name, parent) {}

void NavigationWorld::serializeParameters(FWParameterSynchronizationInterface& archive) {
    ExtendedConnectorClass::serializeParameters(archive);
    if (archive.openSection(QStringLiteral("NavigationWorld")) == ARCHIVE_OK) {
        const auto probability = FWParameterOptions::range(0, 1);
        double training = trainingNoise_, evaluation = evaluationNoise_;
        archive.synchronize(QStringLiteral("trainingNoise"), training, probability);
        archive.synchronize(QStringLiteral("evaluationNoise"), evaluation, probability);
        // The table's shape, for a reader of the XML; the subclasses'
        // parameters set it.
        int positions = graph_.positions, actions = graph_.actions;
        archive.synchronize(QStringLiteral("positionCount"), positions, FWParameterOptions::readOnlyValue());
        archive.synchronize(QStringLiteral("actionCount"), actions, FWParameterOptions::readOnlyValue());
        archive.closeSection();
        if (archive.isLoading()) {
            setTrainingNoise(training);
            setEvaluationNoise(evaluation);
        }
    }
}

void NavigationWorld::serializeData(FWParameterSynchronizationInterface& archive) {
    if (archive.openSection(QStringLiteral("NavigationWorld")) == ARCHIVE_OK) {
        // Position numbers are stored as doubles, as every bulk array is.
        std::vector<double> next(graph_.next.begin(), graph_.next.end());
        archive.synchronizeArray(QStringLiteral("next"), next, graph_.next.size());
        archive.closeSection();
        if (archive.isLoading()) {
            NavigationGraph loaded(graph_.positions, graph_.actions);
            for (std::size_t i = 0; i < next.size(); ++i) {
                const double to = next[i];
                if (!(to >= 0 && to < graph_.positions && std::floor(to) == to))
                    throw FWError("position " + std::to_string(i / static_cast<std::size_t>(graph_.actions)) +
                                      ", action " + std::to_string(i % static_cast<std::size_t>(graph_.actions)) +
                                      " leads to " + FWParameterCheck::number(to) + ", not a position in [0, " +
                                      std::to_string(graph_.positions) + ")",
                                  errorLocation("next"));
                loaded.next[i] = static_cast<int>(to);
            }
            checkGraph(loaded, "next");
            checkLoadedGraph(loaded);
            graph_ = std::move(loaded);
        }
    }
}

void NavigationWorld::setTrainingNoise(double probability) {
    FWParameterCheck::inRange(*this, "trainingNoise", "the training noise", probability, 0, 1);
    if (probability == trainingNoise_) return;
    trainingNoise_ = probability;
    contentsChanged();
}

void NavigationWorld::setEvaluationNoise(double probability) {
    FWParameterCheck::inRange(*this, "evaluationNoise", "the evaluation noise", probability, 0, 1);
    if (probability == evaluationNoise_) return;
    evaluationNoise_ = probability;
    contentsChanged();
}

void NavigationWorld::setSeed(qint64 seed) {
    if (seed == seed_) return;
    const qint64 old = seed_;
    seed_ = seed;
    try {
        regenerate();
    } catch (...) {
        seed_ = old;
        throw;
    }
}

int NavigationWorld::execute(int position, int action, double noise, RandomEngine& random) const {
    if (position < 0 || position >= graph_.positions)
        throw FWError("position " + std::to_string(position) + " is outside [0, " + std::to_string(graph_.positions) +
                          ")",
                      errorLocation());
    if (action < 0 || action >= graph_.actions)
        throw FWError("action " + std::to_string(action) + " is outside [0, " + std::to_string(graph_.actions) + ")",
                      errorLocation());
    if (noise > 0 && randomUnit(random) < noise)
        action = static_cast<int>(randomBelow(random, static_cast<std::uint64_t>(graph_.actions)));
    return graph_.nextOf(position, action);
}

void NavigationWorld::checkGraph(const NavigationGraph& graph, const char* parameter) const {
    std::string problem = graph.problem();
    if (problem.empty()) problem = graph.connectivityProblem();
    if (!problem.empty()) throw FWError("not a navigation world: " + problem, errorLocation(parameter));
}

void NavigationWorld::setGraph(NavigationGraph graph, const char* parameter) {
    checkGraph(graph, parameter);
    graph_ = std::move(graph);
    contentsChanged();
}
