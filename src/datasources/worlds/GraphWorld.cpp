#include "datasources/worlds/GraphWorld.h"

#include "framework/FWError.h"
#include "framework/FWParameterCheck.h"
#include "framework/FWParameterSynchronizationInterface.h"
#include "framework/FWSerializableFactory.h"

REGISTER_SERIALIZABLE(GraphWorld, NavigationWorld)

GraphWorld::GraphWorld(const QString& name, FWSerializable* parent) : NavigationWorld(name, parent) { regenerate(); }

void GraphWorld::serializeParameters(FWParameterSynchronizationInterface& archive) {
    NavigationWorld::serializeParameters(archive);
    if (archive.openSection(QStringLiteral("GraphWorld")) == ARCHIVE_OK) {
        RandomGraphSpec spec = spec_;
        qint64 seedValue = seed();
        archive.synchronize(QStringLiteral("positions"), spec.positions,
                            FWParameterOptions::range(1, maximumPositions));
        archive.synchronize(QStringLiteral("actionsPerPosition"), spec.actions,
                            FWParameterOptions::range(1, maximumActions));
        archive.synchronize(QStringLiteral("selfEdgeFraction"), spec.selfEdgeFraction, FWParameterOptions::range(0, 1));
        archive.synchronize(QStringLiteral("diameter"), spec.diameter,
                            FWParameterOptions::range(0, maximumPositions - 1));
        archive.synchronize(QStringLiteral("seed"), seedValue);
        archive.closeSection();
        // Only a changed parameter regenerates: loading a setup with the
        // parameters of a new world keeps the table its .data brings.
        if (archive.isLoading() &&
            (spec.positions != spec_.positions || spec.actions != spec_.actions ||
             spec.selfEdgeFraction != spec_.selfEdgeFraction || spec.diameter != spec_.diameter || seedValue != seed()))
            setGeneration(spec, seedValue);
    }
}

void GraphWorld::setPositions(int positions) {
    RandomGraphSpec spec = spec_;
    spec.positions = positions;
    setGeneration(spec, seed());
}

void GraphWorld::setActionsPerPosition(int actions) {
    RandomGraphSpec spec = spec_;
    spec.actions = actions;
    setGeneration(spec, seed());
}

void GraphWorld::setSelfEdgeFraction(double fraction) {
    RandomGraphSpec spec = spec_;
    spec.selfEdgeFraction = fraction;
    setGeneration(spec, seed());
}

void GraphWorld::setDiameter(int diameter) {
    RandomGraphSpec spec = spec_;
    spec.diameter = diameter;
    setGeneration(spec, seed());
}

void GraphWorld::setGeneration(const RandomGraphSpec& spec, qint64 seed) {
    FWParameterCheck::inRange(*this, "positions", "the number of positions", spec.positions, 1, maximumPositions);
    FWParameterCheck::inRange(*this, "actionsPerPosition", "the number of actions", spec.actions, 1, maximumActions);
    const RandomGraphSpec oldSpec = spec_;
    const qint64 oldSeed = this->seed();
    spec_ = spec;
    storeSeed(seed);
    try {
        regenerate();
    } catch (...) {
        spec_ = oldSpec;
        storeSeed(oldSeed);
        throw;
    }
}

NavigationGraph GraphWorld::generatedGraph(std::uint64_t seed) const {
    try {
        return randomNavigationGraph(spec_, seed);
    } catch (const FWError& e) {
        throw FWError("with seed " + std::to_string(seed) + ": " + e.problem(), errorLocation("diameter"));
    }
}

void GraphWorld::regenerate() {
    RandomGraphStats stats;
    NavigationGraph graph;
    try {
        graph = randomNavigationGraph(spec_, static_cast<std::uint64_t>(seed()), &stats);
    } catch (const FWError& e) {
        // The generator names its spec's fields; this object's parameter
        // names differ for one of them, and a search that gave up failed
        // on the diameter.
        std::string parameter = e.where().parameter;
        if (parameter == "actions") parameter = "actionsPerPosition";
        if (parameter.empty()) parameter = "diameter";
        throw FWError(e.problem(), errorLocation(parameter));
    }
    setGraph(std::move(graph), "diameter");
    stats_ = stats;
}
