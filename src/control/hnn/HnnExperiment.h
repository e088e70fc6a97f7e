#pragma once

#include "control/hnn/HnnBatch.h"
#include "framework/ExtendedConnectorClass.h"

#include <QJsonObject>

#include <atomic>
#include <functional>
#include <vector>

class NavigationWorld;

// The experiments of §4.6 as an object of a setup: for each of `worlds`
// worlds (world i generated from the linked world's kind with seed + i; a
// single world is the linked one itself), an HNN with the given levels is
// trained from scratch by the exploration controller and evaluated every
// `evaluationInterval` steps (eq. 4.15). `fgcontrol-cli run` runs it.
class HnnExperiment : public ExtendedConnectorClass {
public:
    using Log = std::function<void(const QString& line)>;

    explicit HnnExperiment(const QString& name = QString(), FWSerializable* parent = nullptr);

    QString getType() const override { return QStringLiteral("HnnExperiment"); }
    void serializeParameters(FWParameterSynchronizationInterface& archive) override;

    /// @name Links and parameters (setters throw FWError naming the parameter)
    /// @{
    NavigationWorld* world() const { return world_; }
    void setWorld(NavigationWorld* world);
    const QString& experimentType() const { return experimentType_; }
    void setExperimentType(const QString& type);
    const QString& description() const { return description_; }
    void setDescription(const QString& text);
    int worlds() const { return worlds_; }
    void setWorlds(int count);
    const std::vector<int>& levels() const { return settings_.levels; }
    void setLevels(const std::vector<int>& statesPerLevel);
    long trainingSteps() const { return settings_.trainingSteps; }
    void setTrainingSteps(long steps);
    long evaluationInterval() const { return settings_.evaluationInterval; }
    void setEvaluationInterval(long steps);
    long phaseTwoStart() const { return settings_.learning.phaseTwoStart; }
    void setPhaseTwoStart(long step);
    double destinationWeight() const { return settings_.destinationWeight; }
    void setDestinationWeight(double alpha);
    double actionInstructorRate() const { return settings_.learning.actionInstructorRate; }
    void setActionInstructorRate(double rate);
    // Terms of a contraction below this fraction of the largest are dropped
    // (HnnNetwork::setRelativeCutoff); 0 computes every term.
    double messageCutoff() const { return settings_.messageCutoff; }
    void setMessageCutoff(double cutoff);
    int randomActions() const { return settings_.exploration.randomActions; }
    void setRandomActions(int count);
    int stepsPerGoal() const { return settings_.exploration.stepsPerGoal; }
    void setStepsPerGoal(int steps);
    qint64 seed() const { return seed_; }
    void setSeed(qint64 seed);
    /// @}

    static constexpr int maximumWorlds = 1000000;
    static constexpr long maximumSteps = 1000000000L;
    static constexpr double maximumCutoff = 0.5;

    // The run's settings with the world's noise filled in.
    HnnRunSettings runSettings() const;
    // World i's transition table (thread-safe: it only reads this object).
    NavigationGraph worldGraph(int index) const;

    struct RunOptions {
        int firstWorlds = -1;  // run worlds [0, firstWorlds) only; -1 = all
        int shard = 0, shards = 1;  // of those, the indices i with i % shards == shard
        int threads = 0;            // 0 = every core
        std::function<void(int index, const NavigationGraph&, const HnnRunResult&)> finished;
    };
    // Runs the experiment; throws FWError. metrics() and worldSummaries() hold the result.
    void run(const RunOptions& options, const Log& log = {}, const std::atomic<bool>* cancel = nullptr);

    const QJsonObject& metrics() const { return metrics_; }
    const std::vector<HnnWorldSummary>& worldSummaries() const { return summaries_; }

private:
    NavigationWorld* world_ = nullptr;
    QString experimentType_ = QStringLiteral("hnn-random");
    QString description_;
    int worlds_ = 1000;
    qint64 seed_ = 1;
    HnnRunSettings settings_;
    QJsonObject metrics_;
    std::vector<HnnWorldSummary> summaries_;
};
