#pragma once

#include "datasources/worlds/NavigationGraph.h"
#include "datasources/worlds/WorldGenerators.h"
#include "framework/ExtendedConnectorClass.h"

// A navigation world of Chapter 4 as an object of a setup: a transition
// table (graph()) that an agent explores and the HNN learns, with the noise
// of §4.6 (a chosen action is replaced by a uniformly random one). The
// subclasses say where the table comes from: GraphWorld (the random graphs
// of §4.6) and MazeWorld (a grid maze).
//
// The table is saved in the .data file ("next", one entry per position and
// action) and is what a loaded world uses; the parameters that made it are
// in the XML. Every table a world holds is well formed and strongly
// connected: setters and loading refuse anything else with an FWError naming
// the object and the parameter, and the world stays as it was.
class NavigationWorld : public ExtendedConnectorClass {
public:
    explicit NavigationWorld(const QString& name = QString(), FWSerializable* parent = nullptr);

    void serializeParameters(FWParameterSynchronizationInterface& archive) override;
    void serializeData(FWParameterSynchronizationInterface& archive) override;

    const NavigationGraph& graph() const { return graph_; }
    int positionCount() const { return graph_.positions; }
    int actionCount() const { return graph_.actions; }

    /// @name Noise, probabilities in [0, 1]
    /// @{
    // While exploring and training: the probability that execute() replaces
    // the chosen action by a uniformly random one (which may be the same).
    double trainingNoise() const { return trainingNoise_; }
    void setTrainingNoise(double probability);
    // The same for the path-penalty evaluation (§4.6.1); 0 by default.
    double evaluationNoise() const { return evaluationNoise_; }
    void setEvaluationNoise(double probability);
    /// @}

    // The seed the world is generated from. The setter regenerates.
    qint64 seed() const { return seed_; }
    void setSeed(qint64 seed);

    // Builds the table anew from the parameters and seed(). Throws FWError
    // naming the parameter that cannot be met; the world stays as it was.
    virtual void regenerate() = 0;
    // The table this world's parameters give with another seed, leaving the
    // world as it is (the worlds of an experiment: world i from seed + i).
    // Thread-safe. Throws FWError as regenerate() does.
    virtual NavigationGraph generatedGraph(std::uint64_t seed) const = 0;

    // Where `action` at `position` leads, with trainingNoise(): one draw
    // from `random` decides whether the noise strikes (when it is above 0),
    // one more picks the replacing action. Throws FWError for a position or
    // action outside the table.
    int execute(int position, int action, RandomEngine& random) const {
        return execute(position, action, trainingNoise_, random);
    }
    int execute(int position, int action, double noise, RandomEngine& random) const;

protected:
    // Checks `graph` (well formed, strongly connected) and makes it the
    // world's table; throws FWError at errorLocation(parameter) otherwise.
    void setGraph(NavigationGraph graph, const char* parameter);
    // The check of setGraph, without the change.
    void checkGraph(const NavigationGraph& graph, const char* parameter) const;
    // A further check of a table read from the .data file (the common checks
    // have passed): a maze's table must be its maze's.
    virtual void checkLoadedGraph(const NavigationGraph& graph) const { (void)graph; }
    // Stores the seed without regenerating, for subclasses that regenerate
    // once for several changed parameters.
    void storeSeed(qint64 seed) { seed_ = seed; }

private:
    NavigationGraph graph_;
    double trainingNoise_ = 0;
    double evaluationNoise_ = 0;
    qint64 seed_ = 1;
};
