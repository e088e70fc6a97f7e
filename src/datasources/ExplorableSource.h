#pragma once

#include <QString>
#include <QtGlobal>

// A data source that records its own training data (§2.3): a pendulum runs
// the exploration function of §3.2.2, a Katana arm makes reaching movements.
// The front ends (`fgcontrol-cli explore`, the editor's screenshot script)
// drive any such source through this interface, so that they do not depend
// on the modules that provide the sources.
class ExplorableSource {
public:
    virtual ~ExplorableSource() = default;

    // What the source does, for progress lines: "exploring",
    // "recording reaching movements on".
    virtual QString explorationVerb() const = 0;
    // Whether explorePoints uses its seed (an arm); a pendulum explores
    // with its own explorationSeed parameter and ignores it.
    virtual bool explorationUsesSeed() const = 0;
    // Connects a device that needs it (a serial robot). Throws FWError.
    virtual void prepareExploration() = 0;
    // Records up to `points` data points; returns how many were recorded
    // (fewer only when the device stopped; explorationStatus() says why).
    // Throws FWError for a dead device, keeping the points recorded.
    virtual int explorePoints(int points, qint64 seed) = 0;
    virtual QString explorationStatus() const = 0;
};
