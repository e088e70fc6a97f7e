#include "control/hnn/HnnExperiment.h"

#include "datasources/worlds/NavigationWorld.h"
#include "framework/FWError.h"
#include "framework/FWParameterCheck.h"
#include "framework/FWParameterSynchronizationInterface.h"
#include "framework/FWSerializableFactory.h"

#include <QElapsedTimer>

REGISTER_SERIALIZABLE(HnnExperiment, ExtendedConnectorClass)

HnnExperiment::HnnExperiment(const QString& name, FWSerializable* parent) : ExtendedConnectorClass(name, parent) {
    declareConnectedSerializable(QStringLiteral("world"), QStringLiteral("NavigationWorld"), &world_,
                                 QStringLiteral("world:"));
}

void HnnExperiment::serializeParameters(FWParameterSynchronizationInterface& archive) {
    ExtendedConnectorClass::serializeParameters(archive);
    if (archive.openSection(QStringLiteral("HnnExperiment")) == ARCHIVE_OK) {
        synchronizeConnectedSerializable(archive, &world_);
        QString type = experimentType_, text = description_;
        int worlds = worlds_;
        std::vector<int> levels = settings_.levels;
        qint64 steps = settings_.trainingSteps, interval = settings_.evaluationInterval;
        qint64 phaseTwo = settings_.learning.phaseTwoStart;
        double alpha = settings_.destinationWeight, actionRate = settings_.learning.actionInstructorRate;
        double cutoff = settings_.messageCutoff;
        int randomActions = settings_.exploration.randomActions, stepsPerGoal = settings_.exploration.stepsPerGoal;
        qint64 seed = seed_;
        archive.synchronize(QStringLiteral("experimentType"), type);
        archive.synchronize(QStringLiteral("description"), text);
        archive.synchronize(QStringLiteral("worlds"), worlds, FWParameterOptions::range(1, maximumWorlds));
        archive.synchronize(QStringLiteral("levels"), levels);
        archive.synchronize(QStringLiteral("trainingSteps"), steps, FWParameterOptions::range(1, maximumSteps));
        archive.synchronize(QStringLiteral("evaluationInterval"), interval,
                            FWParameterOptions::range(0, maximumSteps));
        archive.synchronize(QStringLiteral("phaseTwoStart"), phaseTwo, FWParameterOptions::range(0, maximumSteps));
        archive.synchronize(QStringLiteral("destinationWeight"), alpha, FWParameterOptions::range(0, 1));
        archive.synchronize(QStringLiteral("actionInstructorRate"), actionRate, FWParameterOptions::range(0, 1));
        archive.synchronize(QStringLiteral("messageCutoff"), cutoff, FWParameterOptions::range(0, maximumCutoff));
        archive.synchronize(QStringLiteral("randomActions"), randomActions, FWParameterOptions::range(1, 1000000));
        archive.synchronize(QStringLiteral("stepsPerGoal"), stepsPerGoal, FWParameterOptions::range(1, 1000000));
        archive.synchronize(QStringLiteral("seed"), seed);
        archive.closeSection();
        if (archive.isLoading()) {
            setExperimentType(type);
            setDescription(text);
            setWorlds(worlds);
            setLevels(levels);
            setTrainingSteps(steps);
            setEvaluationInterval(interval);
            setPhaseTwoStart(phaseTwo);
            setDestinationWeight(alpha);
            setActionInstructorRate(actionRate);
            setMessageCutoff(cutoff);
            setRandomActions(randomActions);
            setStepsPerGoal(stepsPerGoal);
            setSeed(seed);
        }
    }
}

void HnnExperiment::setWorld(NavigationWorld* world) { setConnectedSerializable(QStringLiteral("world"), world); }

void HnnExperiment::setExperimentType(const QString& type) { FWParameterCheck::assign(*this, experimentType_, type); }
void HnnExperiment::setDescription(const QString& text) { FWParameterCheck::assign(*this, description_, text); }

void HnnExperiment::setWorlds(int count) {
    FWParameterCheck::inRange(*this, "worlds", "the number of worlds", count, 1, maximumWorlds);
    FWParameterCheck::assign(*this, worlds_, count);
}

void HnnExperiment::setLevels(const std::vector<int>& statesPerLevel) {
    if (statesPerLevel.empty() || statesPerLevel.size() > 16)
        throw FWError("an HNN needs between 1 and 16 levels, not " + std::to_string(statesPerLevel.size()),
                      errorLocation("levels"));
    for (std::size_t h = 0; h < statesPerLevel.size(); ++h)
        FWParameterCheck::inRange(*this, "levels", "the number of states of level " + std::to_string(h),
                                  statesPerLevel[h], 1, 4096);
    FWParameterCheck::assign(*this, settings_.levels, statesPerLevel);
}

void HnnExperiment::setTrainingSteps(long steps) {
    FWParameterCheck::inRange(*this, "trainingSteps", "the number of training steps", static_cast<double>(steps), 1,
                              static_cast<double>(maximumSteps));
    FWParameterCheck::assign(*this, settings_.trainingSteps, steps);
}

void HnnExperiment::setEvaluationInterval(long steps) {
    FWParameterCheck::inRange(*this, "evaluationInterval", "the evaluation interval (0: only at the end)",
                              static_cast<double>(steps), 0, static_cast<double>(maximumSteps));
    FWParameterCheck::assign(*this, settings_.evaluationInterval, steps);
}

void HnnExperiment::setPhaseTwoStart(long step) {
    FWParameterCheck::inRange(*this, "phaseTwoStart", "the step at which phase 2 starts", static_cast<double>(step),
                              0, static_cast<double>(maximumSteps));
    FWParameterCheck::assign(*this, settings_.learning.phaseTwoStart, step);
}

void HnnExperiment::setDestinationWeight(double alpha) {
    FWParameterCheck::inRange(*this, "destinationWeight", "the + node's destination weight", alpha, 0, 1);
    FWParameterCheck::assign(*this, settings_.destinationWeight, alpha);
}

void HnnExperiment::setActionInstructorRate(double rate) {
    FWParameterCheck::inRange(*this, "actionInstructorRate", "G's learning rate", rate, 0, 1);
    FWParameterCheck::assign(*this, settings_.learning.actionInstructorRate, rate);
}

void HnnExperiment::setMessageCutoff(double cutoff) {
    FWParameterCheck::inRange(*this, "messageCutoff", "the relative cut of the network's messages", cutoff, 0,
                              maximumCutoff);
    FWParameterCheck::assign(*this, settings_.messageCutoff, cutoff);
}

void HnnExperiment::setRandomActions(int count) {
    FWParameterCheck::inRange(*this, "randomActions", "the number of random actions before a goal", count, 1,
                              1000000);
    FWParameterCheck::assign(*this, settings_.exploration.randomActions, count);
}

void HnnExperiment::setStepsPerGoal(int steps) {
    FWParameterCheck::inRange(*this, "stepsPerGoal", "the step limit per goal", steps, 1, 1000000);
    FWParameterCheck::assign(*this, settings_.exploration.stepsPerGoal, steps);
}

void HnnExperiment::setSeed(qint64 seed) { FWParameterCheck::assign(*this, seed_, seed); }

HnnRunSettings HnnExperiment::runSettings() const {
    HnnRunSettings s = settings_;
    if (world_) {
        s.trainingNoise = world_->trainingNoise();
        s.evaluationNoise = world_->evaluationNoise();
    }
    return s;
}

NavigationGraph HnnExperiment::worldGraph(int index) const {
    if (!world_) throw FWError("the experiment has no world", errorLocation("world"));
    if (worlds_ == 1 && index == 0) return world_->graph();
    return world_->generatedGraph(static_cast<std::uint64_t>(world_->seed()) + static_cast<std::uint64_t>(index));
}

void HnnExperiment::run(const RunOptions& options, const Log& log, const std::atomic<bool>* cancel) {
    if (!world_) throw FWError("the experiment has no world to run on", errorLocation("world"));
    if (options.shards < 1 || options.shard < 0 || options.shard >= options.shards)
        throw FWError("shard " + std::to_string(options.shard) + " of " + std::to_string(options.shards) +
                      " does not exist");
    // The network's size is known once the world is: refuse it before any
    // world is generated or any memory taken.
    const NavigationGraph& first = world_->graph();
    if (const std::string problem = HnnShape{first.positions, settings_.levels, first.actions}.problem();
        !problem.empty())
        throw FWError(problem, errorLocation("levels"));
    QElapsedTimer clock;
    clock.start();
    const int count = options.firstWorlds > 0 ? std::min(options.firstWorlds, worlds_) : worlds_;

    HnnBatchJob job;
    for (int i = options.shard; i < count; i += options.shards) job.worlds.push_back(i);
    job.world = [this](int index) { return worldGraph(index); };
    job.settings = runSettings();
    job.seed = static_cast<std::uint64_t>(seed_);
    job.threads = options.threads;
    job.cancel = cancel;
    job.finished = options.finished;
    // Reports every tenth, so that 1000 worlds give 10 lines.
    const int every = std::max(1, static_cast<int>(job.worlds.size()) / 10);
    job.progress = [&](int done, int total) {
        if (log && (done % every == 0 || done == total))
            log(QStringLiteral("%1 of %2 worlds done (%3 s)").arg(done).arg(total).arg(clock.elapsed() / 1000.0, 0, 'f', 1));
    };
    summaries_ = runHnnBatch(job);
    if (cancel && cancel->load()) throw FWError("the experiment was cancelled");
    metrics_ = hnnBatchMetrics(summaries_, settings_.trainingSteps, clock.elapsed() / 1000.0);
}
