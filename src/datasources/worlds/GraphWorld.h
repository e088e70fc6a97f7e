#pragma once

#include "datasources/worlds/NavigationWorld.h"

// The random graphs of §4.6 as a world: `positions` positions with
// `actionsPerPosition` actions each, a fraction `selfEdgeFraction` of them
// self-edges, undirected, simple, connected, of diameter `diameter`
// (0 = any), drawn by randomNavigationGraph from seed(). The defaults are the
// dissertation's: 36 positions, 4 actions, 40 % self-edges, diameter 16.
//
// Changing a parameter regenerates the table; a spec that cannot be met is
// refused (FWError naming the parameter) and the world stays as it was.
// Loading a setup keeps the table of its .data file: the parameters in the
// XML record how it was made.
class GraphWorld : public NavigationWorld {
public:
    explicit GraphWorld(const QString& name = QString(), FWSerializable* parent = nullptr);

    QString getType() const override { return QStringLiteral("GraphWorld"); }
    void serializeParameters(FWParameterSynchronizationInterface& archive) override;

    static constexpr int maximumPositions = maximumRandomGraphPositions;
    static constexpr int maximumActions = maximumRandomGraphActions;

    // The spec the table was generated from (its moveLimit and mixing are
    // the generator's defaults).
    const RandomGraphSpec& spec() const { return spec_; }
    int positions() const { return spec_.positions; }
    void setPositions(int positions);
    int actionsPerPosition() const { return spec_.actions; }
    void setActionsPerPosition(int actions);
    double selfEdgeFraction() const { return spec_.selfEdgeFraction; }
    void setSelfEdgeFraction(double fraction);
    int diameter() const { return spec_.diameter; }
    void setDiameter(int diameter);
    // Several parameters at once (a smaller graph needs a smaller diameter
    // first otherwise): regenerates once.
    void setGeneration(const RandomGraphSpec& spec, qint64 seed);

    void regenerate() override;
    NavigationGraph generatedGraph(std::uint64_t seed) const override;
    // What the move chain did the last time this world was generated.
    const RandomGraphStats& generationStats() const { return stats_; }

private:
    RandomGraphSpec spec_;
    RandomGraphStats stats_;
};
