#include "trainers/hnn/HnnTrainer.h"

#include "datasources/worlds/NavigationWorld.h"
#include "factorgraph/FactorGraph.h"
#include "factorgraph/hnn/HnnGraphBinding.h"
#include "factorgraph/hnn/HnnNodes.h"
#include "framework/FWError.h"
#include "framework/FWParameterCheck.h"
#include "framework/FWParameterSynchronizationInterface.h"
#include "framework/FWSerializableFactory.h"

REGISTER_ABSTRACT_SERIALIZABLE(HnnNodeTrainer, ExtendedConnectorClass)
REGISTER_SERIALIZABLE(HnnMapTrainer, HnnNodeTrainer)
REGISTER_SERIALIZABLE(HnnInstructorTrainer, HnnNodeTrainer)
REGISTER_SERIALIZABLE(HnnTrainer, ExtendedConnectorClass)

namespace {
void checkSteps(const FWSerializable& o, const char* parameter, const char* what, long steps, long lo) {
    FWParameterCheck::inRange(o, parameter, what, static_cast<double>(steps), static_cast<double>(lo),
                              static_cast<double>(HnnTrainer::maximumSteps));
}
}  // namespace

HnnNodeTrainer::HnnNodeTrainer(const QString& name, FWSerializable* parent) : ExtendedConnectorClass(name, parent) {
    declareConnectedSerializable(QStringLiteral("node"), QStringLiteral("FactorNode"), &node_,
                                 QStringLiteral("trained HNN node:"));
}

void HnnNodeTrainer::serializeParameters(FWParameterSynchronizationInterface& archive) {
    ExtendedConnectorClass::serializeParameters(archive);
    if (archive.openSection(QStringLiteral("HnnNodeTrainer")) == ARCHIVE_OK) {
        synchronizeConnectedSerializable(archive, &node_);
        archive.synchronize(QStringLiteral("enabled"), enabled_);
        archive.closeSection();
    }
}

void HnnNodeTrainer::setNode(FactorNode* node) { setConnectedSerializable(QStringLiteral("node"), node); }
void HnnNodeTrainer::setEnabled(bool enabled) { FWParameterCheck::assign(*this, enabled_, enabled); }

HnnMapTrainer::HnnMapTrainer(const QString& name, FWSerializable* parent) : HnnNodeTrainer(name, parent) {}

void HnnMapTrainer::serializeParameters(FWParameterSynchronizationInterface& archive) {
    HnnNodeTrainer::serializeParameters(archive);
    if (archive.openSection(QStringLiteral("HnnMapTrainer")) == ARCHIVE_OK) {
        HnnLearningSettings::MapPhases r = rates_;
        const auto unit = FWParameterOptions::range(0, 1);
        archive.synchronize(QStringLiteral("statisticsRate"), r.statistics, unit);
        archive.synchronize(QStringLiteral("decayPhaseOne"), r.decay[0], unit);
        archive.synchronize(QStringLiteral("decayPhaseTwo"), r.decay[1], unit);
        archive.synchronize(QStringLiteral("incrementPhaseOne"), r.increment[0], unit);
        archive.synchronize(QStringLiteral("incrementPhaseTwo"), r.increment[1], unit);
        archive.closeSection();
        if (archive.isLoading()) setRates(r);
    }
}

void HnnMapTrainer::setRates(const HnnLearningSettings::MapPhases& rates) {
    FWParameterCheck::inRange(*this, "statisticsRate", "the statistics rate (alpha = beta)", rates.statistics, 0, 1);
    FWParameterCheck::inRange(*this, "decayPhaseOne", "gamma in phase 1", rates.decay[0], 0, 1);
    FWParameterCheck::inRange(*this, "decayPhaseTwo", "gamma in phase 2", rates.decay[1], 0, 1);
    FWParameterCheck::inRange(*this, "incrementPhaseOne", "epsilon in phase 1", rates.increment[0], 0, 1);
    FWParameterCheck::inRange(*this, "incrementPhaseTwo", "epsilon in phase 2", rates.increment[1], 0, 1);
    if (rates.statistics == rates_.statistics && rates.decay[0] == rates_.decay[0] &&
        rates.decay[1] == rates_.decay[1] && rates.increment[0] == rates_.increment[0] &&
        rates.increment[1] == rates_.increment[1])
        return;
    rates_ = rates;
    contentsChanged();
}

HnnInstructorTrainer::HnnInstructorTrainer(const QString& name, FWSerializable* parent)
    : HnnNodeTrainer(name, parent) {}

void HnnInstructorTrainer::serializeParameters(FWParameterSynchronizationInterface& archive) {
    HnnNodeTrainer::serializeParameters(archive);
    if (archive.openSection(QStringLiteral("HnnInstructorTrainer")) == ARCHIVE_OK) {
        double rate = rate_;
        archive.synchronize(QStringLiteral("rate"), rate, FWParameterOptions::range(0, 1));
        archive.closeSection();
        if (archive.isLoading()) setRate(rate);
    }
}

void HnnInstructorTrainer::setRate(double rate) {
    FWParameterCheck::inRange(*this, "rate", "the learning rate (eta)", rate, 0, 1);
    FWParameterCheck::assign(*this, rate_, rate);
}

HnnTrainer::HnnTrainer(const QString& name, FWSerializable* parent) : ExtendedConnectorClass(name, parent) {
    declareConnectedSerializable(QStringLiteral("graph"), QStringLiteral("FactorGraph"), &graph_,
                                 QStringLiteral("HNN graph:"));
    declareConnectedSerializable(QStringLiteral("world"), QStringLiteral("NavigationWorld"), &world_,
                                 QStringLiteral("world:"));
}

void HnnTrainer::serializeParameters(FWParameterSynchronizationInterface& archive) {
    ExtendedConnectorClass::serializeParameters(archive);
    if (archive.openSection(QStringLiteral("HnnTrainer")) == ARCHIVE_OK) {
        synchronizeConnectedSerializable(archive, &graph_);
        synchronizeConnectedSerializable(archive, &world_);
        qint64 steps = trainingSteps_, interval = evaluationInterval_, phaseTwo = phaseTwoStart_;
        qint64 trained = stepsTrained_, seed = seed_;
        int randomActions = randomActions_, stepsPerGoal = stepsPerGoal_;
        archive.synchronize(QStringLiteral("trainingSteps"), steps, FWParameterOptions::range(1, maximumSteps));
        archive.synchronize(QStringLiteral("evaluationInterval"), interval, FWParameterOptions::range(0, maximumSteps));
        archive.synchronize(QStringLiteral("phaseTwoStart"), phaseTwo, FWParameterOptions::range(0, maximumSteps));
        archive.synchronize(QStringLiteral("randomActions"), randomActions, FWParameterOptions::range(1, 1000000));
        archive.synchronize(QStringLiteral("stepsPerGoal"), stepsPerGoal, FWParameterOptions::range(1, 1000000));
        archive.synchronize(QStringLiteral("seed"), seed);
        archive.synchronize(QStringLiteral("stepsTrained"), trained, FWParameterOptions::readOnlyValue());
        archive.closeSection();
        if (archive.isLoading()) {
            setTrainingSteps(steps);
            setEvaluationInterval(interval);
            setPhaseTwoStart(phaseTwo);
            setRandomActions(randomActions);
            setStepsPerGoal(stepsPerGoal);
            setSeed(seed);
            if (trained < 0) throw FWError("the steps trained cannot be negative", errorLocation("stepsTrained"));
            stepsTrained_ = trained;
        }
    }
}

void HnnTrainer::setGraph(FactorGraph* graph) { setConnectedSerializable(QStringLiteral("graph"), graph); }
void HnnTrainer::setWorld(NavigationWorld* world) { setConnectedSerializable(QStringLiteral("world"), world); }

void HnnTrainer::setTrainingSteps(long steps) {
    checkSteps(*this, "trainingSteps", "the steps per training run", steps, 1);
    FWParameterCheck::assign(*this, trainingSteps_, steps);
}
void HnnTrainer::setEvaluationInterval(long steps) {
    checkSteps(*this, "evaluationInterval", "the evaluation interval", steps, 0);
    FWParameterCheck::assign(*this, evaluationInterval_, steps);
}
void HnnTrainer::setPhaseTwoStart(long step) {
    checkSteps(*this, "phaseTwoStart", "the step at which phase 2 starts", step, 0);
    FWParameterCheck::assign(*this, phaseTwoStart_, step);
}
void HnnTrainer::setRandomActions(int count) {
    FWParameterCheck::inRange(*this, "randomActions", "the random actions before a goal", count, 1, 1000000);
    FWParameterCheck::assign(*this, randomActions_, count);
}
void HnnTrainer::setStepsPerGoal(int steps) {
    FWParameterCheck::inRange(*this, "stepsPerGoal", "the step limit per goal", steps, 1, 1000000);
    FWParameterCheck::assign(*this, stepsPerGoal_, steps);
}
void HnnTrainer::setSeed(qint64 seed) { FWParameterCheck::assign(*this, seed_, seed); }
void HnnTrainer::setStepsTrained(long steps) {
    if (steps < 0) throw FWError("the steps trained cannot be negative", errorLocation("stepsTrained"));
    FWParameterCheck::assign(*this, stepsTrained_, steps);
}

void HnnTrainer::addStepsTrained(long steps) {
    if (steps <= 0) return;
    stepsTrained_ += steps;
    contentsChanged();
}

void HnnTrainer::createNodeTrainers() {
    if (!graph_) throw FWError("the trainer has no graph", errorLocation("graph"));
    const HnnGraphBinding binding(*graph_);
    for (FWSerializable* child : children()) delete child;
    const HnnLearningSettings defaults = HnnLearningSettings::dissertation();
    for (int h = -1; h + 1 < binding.levelCount(); ++h) {
        auto* v = new HnnMapTrainer(QStringLiteral("train ") + HnnGraphBinding::label(*binding.positionMap(h)), this);
        v->setNode(binding.positionMap(h));
        v->setRates(defaults.positionMap(h));
        auto* w = new HnnMapTrainer(QStringLiteral("train ") + HnnGraphBinding::label(*binding.destinationMap(h)), this);
        w->setNode(binding.destinationMap(h));
        w->setRates(defaults.destinationMap(h));
    }
    for (int h = 0; h + 1 < binding.levelCount(); ++h) {
        auto* f = new HnnInstructorTrainer(QStringLiteral("train ") + HnnGraphBinding::label(*binding.instructor(h)), this);
        f->setNode(binding.instructor(h));
        f->setRate(defaults.instructorRate(h));
    }
    auto* g = new HnnInstructorTrainer(QStringLiteral("train G"), this);
    g->setNode(binding.actionInstructor());
    g->setRate(defaults.actionInstructorRate);
    contentsChanged();
}

HnnLearningSettings HnnTrainer::learningSettings(const HnnGraphBinding& binding) const {
    // Start from "nothing learns" and let each enabled trainer switch its node on.
    HnnLearningSettings s = HnnLearningSettings::dissertation();
    s.phaseTwoStart = phaseTwoStart_;
    const int levels = binding.levelCount();
    const HnnLearningSettings::MapPhases frozen{0.0, {0.0, 0.0}, {0.0, 0.0}};
    s.positionMaps.assign(static_cast<std::size_t>(levels), frozen);
    s.destinationMaps.assign(static_cast<std::size_t>(levels), frozen);
    s.instructorRates.assign(static_cast<std::size_t>(std::max(1, levels - 1)), 0.0);
    s.actionInstructorRate = 0;
    for (FWSerializable* child : children()) {
        auto* t = dynamic_cast<HnnNodeTrainer*>(child);
        if (!t || !t->enabled() || !t->node()) continue;
        FactorNode* node = t->node();
        if (auto* m = dynamic_cast<HnnMapTrainer*>(t)) {
            for (int h = -1; h + 1 < levels; ++h) {
                if (node == binding.positionMap(h)) s.positionMaps[static_cast<std::size_t>(h + 1)] = m->rates();
                if (node == binding.destinationMap(h)) s.destinationMaps[static_cast<std::size_t>(h + 1)] = m->rates();
            }
        } else if (auto* r = dynamic_cast<HnnInstructorTrainer*>(t)) {
            for (int h = 0; h + 1 < levels; ++h)
                if (node == binding.instructor(h)) s.instructorRates[static_cast<std::size_t>(h)] = r->rate();
            if (node == binding.actionInstructor()) s.actionInstructorRate = r->rate();
        }
    }
    return s;
}
