#pragma once

#include "framework/FWPluginHost.h"

#include <QJsonArray>
#include <QJsonObject>
#include <QString>
#include <QStringList>

#include <iosfwd>
#include <optional>
#include <string>
#include <utility>
#include <vector>

class FWSerializable;

// What `fgcontrol-cli run` was asked to do, for every kind of experiment;
// each runner uses the options that mean something for it.
struct ExperimentRunOptions {
    int targets = -1;           // --targets N: evaluate on the first N only
    QString series;             // --series DIR
    QString exportTrials;       // --export-trials FILE.csv
    QString exportPolicy;       // --export-policy DIR
    int worlds = -1;            // --worlds N: the first N only
    int shard = 0, shards = 1;  // --shard I/N (under mpirun: each rank's share)
    int threads = 0;            // --threads N (0: every core)
    bool quiet = false;
    QString logPrefix;          // before every progress line ("rank 1: " under mpirun)
};

// The most shards (and worlds) a run can be split into.
constexpr int maximumExperimentShards = 1000000;

// How the headless front end runs one kind of experiment: the module that
// provides the experiment class provides its runner too (REGISTER_EXPERIMENT_RUNNER),
// so that `run` and `merge` work on any loaded module's experiments.
class ExperimentRunner {
public:
    virtual ~ExperimentRunner() = default;

    // The experiment's class name (FWSerializable::getType), e.g. "PendulumExperiment".
    virtual QString experimentClass() const = 0;
    // The metric of the one-line summary `run` prints per experiment.
    virtual QString summaryMetric() const = 0;
    // Whether the experiment records data (a robot's trace) that a failed
    // run keeps: `run --save` then saves the setup with it.
    virtual bool recordsData() const { return true; }
    // Whether its work is split among shards (--shard, the ranks of mpirun)
    // whose reports merge() puts together.
    virtual bool runsInShards() const { return false; }

    // Runs `experiment` (of experimentClass()), writes the files the options
    // ask for and returns its report {"name", "type", "metrics", ...}.
    // Progress goes to `log`. Throws FWError.
    virtual QJsonObject run(FWSerializable& experiment, const ExperimentRunOptions& options,
                            std::ostream& log) const = 0;
    // The reports of the parts of one run (a name for messages and its
    // "experiments" list) put together as one run would have made them;
    // entries of other runners are skipped. Only for runsInShards().
    virtual QJsonArray merge(const std::vector<std::pair<QString, QJsonArray>>& parts) const;
};

// For runners' output files: `text` replaces `path` atomically (throws
// FWError naming it); the folder `path` is created if needed (throws FWError
// when it cannot be); the experiment's name as a file-name stem (spaces
// become underscores).
void writeRunFile(const QString& path, const QByteArray& text);
QString makeRunFolder(const QString& path);
QString runFileStem(const QString& experimentName);

// Every runner known to this program, in registration order. A plugin's
// runners are one transaction with its classes (pluginRegistry()).
class ExperimentRunners {
public:
    static ExperimentRunners& instance();

    // Adds a runner that lives as long as the library defining it; false
    // (and nothing added) when its class has one already.
    bool add(const ExperimentRunner* runner);
    const ExperimentRunner* find(const QString& experimentClass) const;
    const std::vector<const ExperimentRunner*>& all() const { return runners_; }

    // For FWPluginHost::addRegistry: a runner for a class that had one when
    // the plugin began loading is a conflict; rollback removes the plugin's.
    static FWPluginHost::Registry pluginRegistry();

private:
    std::vector<const ExperimentRunner*> runners_;
    std::optional<std::size_t> transactionStart_;
    QStringList conflicts_;
};

#define FGC_RUNNER_CONCAT_(a, b) a##b
#define FGC_RUNNER_CONCAT(a, b) FGC_RUNNER_CONCAT_(a, b)
// At namespace scope in the module's library: registers one static
// instance of RunnerClass while the library loads.
#define REGISTER_EXPERIMENT_RUNNER(RunnerClass)                                                   \
    namespace {                                                                                    \
    const RunnerClass FGC_RUNNER_CONCAT(experimentRunner_, __LINE__);                              \
    const bool FGC_RUNNER_CONCAT(experimentRunnerAdded_, __LINE__) =                               \
        ExperimentRunners::instance().add(&FGC_RUNNER_CONCAT(experimentRunner_, __LINE__));         \
    }
