#pragma once

#include "control/hnn/HnnWorldRun.h"

#include <QJsonObject>

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

// Many independent worlds trained and evaluated on every core (§4.6: 1000
// random graphs). Each world is generated and seeded from its index alone,
// so a world's result does not depend on the thread, the rank or the shard
// that ran it; shards' results merge into exactly the metrics one run gives.

// What is kept of one world: enough for the metrics and the curves.
struct HnnWorldSummary {
    int world = 0;
    bool converged = false;
    double meanPenalty = 0;
    std::vector<double> groupPenalty;  // per distanceGroups(), NaN = no such pair
    std::vector<long> steps;           // evaluation steps
    std::vector<double> curveMean;     // per evaluation
    std::vector<std::vector<double>> curveGroups;  // [evaluation][group]

    QJsonObject toJson() const;
    // Throws FWError naming `where` and the key on a malformed entry.
    static HnnWorldSummary fromJson(const QJsonObject& json, const std::string& where);
};

HnnWorldSummary summarise(int world, const HnnRunResult& result);

// The experiment's metrics over the worlds (any order, no duplicates):
// final_penalty (mean over converged runs of each run's mean penalty),
// final_penalty_by_distance, runs, runs_converged, penalty_curves,
// training_steps, seconds.
QJsonObject hnnBatchMetrics(const std::vector<HnnWorldSummary>& worlds, long trainingSteps, double seconds);

// The seed of world `index`'s training run, from the experiment's seed.
std::uint64_t hnnRunSeed(std::uint64_t experimentSeed, int index);

struct HnnBatchJob {
    std::vector<int> worlds;                          // indices to run
    std::function<NavigationGraph(int index)> world;  // must be thread-safe
    HnnRunSettings settings;
    std::uint64_t seed = 1;
    int threads = 0;  // 0 = every core
    // Called on the worker that finished the world (thread-safe callers only).
    std::function<void(int index, const NavigationGraph&, const HnnRunResult&)> finished;
    // Called after each world (one call at a time, from any worker).
    std::function<void(int done, int total)> progress;
    const std::atomic<bool>* cancel = nullptr;
};

// Runs the job; the summaries come back sorted by world index. The first
// error of any worker (an FWError from a world or a callback) stops the
// others and is rethrown here.
std::vector<HnnWorldSummary> runHnnBatch(const HnnBatchJob& job);
