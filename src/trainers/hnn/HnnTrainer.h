#pragma once

#include "framework/ExtendedConnectorClass.h"
#include "trainers/hnn/HnnLearner.h"

class FactorGraph;
class FactorNode;
class HnnGraphBinding;
class NavigationWorld;

// The HNN counterpart of GraphTrainer (§4.5.1): trains the HNN held by a
// FactorGraph (HnnGraphBinding) on a NavigationWorld, through its children,
// one node trainer per learning node (V, W, F, G), which hold that node's
// rule settings and can be disabled one by one. GraphTrainer's factor
// trainers see batches of data points; these rules learn online from one
// stream, step by step, so they have their own base class.
//
// The training loop itself (the exploration controller of §4.5.2 choosing
// the actions, the learner, the evaluations) is in src/control
// (trainHnnGraph), as the pendulum's exploration is; this object is what a
// setup saves and the trainer dock and the CLI configure.

// One learning node's settings, bound to its node by the link `node`.
class HnnNodeTrainer : public ExtendedConnectorClass {
public:
    explicit HnnNodeTrainer(const QString& name = QString(), FWSerializable* parent = nullptr);

    void serializeParameters(FWParameterSynchronizationInterface& archive) override;

    FactorNode* node() const { return node_; }
    void setNode(FactorNode* node);  // an HNN map, instructor or G node
    bool enabled() const { return enabled_; }
    void setEnabled(bool enabled);

private:
    FactorNode* node_ = nullptr;
    bool enabled_ = true;
};

// V(h) or W(h): the clustering rule of eqs. 4.9-4.12 in its two phases.
class HnnMapTrainer : public HnnNodeTrainer {
public:
    explicit HnnMapTrainer(const QString& name = QString(), FWSerializable* parent = nullptr);
    QString getType() const override { return QStringLiteral("HnnMapTrainer"); }
    void serializeParameters(FWParameterSynchronizationInterface& archive) override;

    const HnnLearningSettings::MapPhases& rates() const { return rates_; }
    // Every value in [0, 1]; throws FWError naming the parameter.
    void setRates(const HnnLearningSettings::MapPhases& rates);

private:
    HnnLearningSettings::MapPhases rates_{0.002, {0.88, 0.4}, {0.0015, 0.0001}};
};

// F(h) (eqs. 4.13, 4.14) or G: one learning rate.
class HnnInstructorTrainer : public HnnNodeTrainer {
public:
    explicit HnnInstructorTrainer(const QString& name = QString(), FWSerializable* parent = nullptr);
    QString getType() const override { return QStringLiteral("HnnInstructorTrainer"); }
    void serializeParameters(FWParameterSynchronizationInterface& archive) override;

    double rate() const { return rate_; }
    void setRate(double rate);  // in [0, 1]

private:
    double rate_ = 1.5e-4;
};

class HnnTrainer : public ExtendedConnectorClass {
public:
    explicit HnnTrainer(const QString& name = QString(), FWSerializable* parent = nullptr);

    QString getType() const override { return QStringLiteral("HnnTrainer"); }
    void serializeParameters(FWParameterSynchronizationInterface& archive) override;

    /// @name Links and parameters (setters throw FWError naming the parameter)
    /// @{
    FactorGraph* graph() const { return graph_; }
    void setGraph(FactorGraph* graph);
    NavigationWorld* world() const { return world_; }
    void setWorld(NavigationWorld* world);
    long trainingSteps() const { return trainingSteps_; }  // per training run
    void setTrainingSteps(long steps);
    long evaluationInterval() const { return evaluationInterval_; }  // 0: only at the end
    void setEvaluationInterval(long steps);
    long phaseTwoStart() const { return phaseTwoStart_; }  // step of the run
    void setPhaseTwoStart(long step);
    int randomActions() const { return randomActions_; }
    void setRandomActions(int count);
    int stepsPerGoal() const { return stepsPerGoal_; }
    void setStepsPerGoal(int steps);
    qint64 seed() const { return seed_; }
    void setSeed(qint64 seed);
    // Steps trained so far over all runs (read-only in the properties).
    long stepsTrained() const { return stepsTrained_; }
    void addStepsTrained(long steps);
    // Sets the count back (undoing a training run); throws FWError when negative.
    void setStepsTrained(long steps);
    /// @}

    static constexpr long maximumSteps = 1000000000L;

    // Replaces the children by one trainer per learning node of the graph's
    // HNN, with the values of §4.6 for its level. Throws FWError when the
    // graph holds no complete HNN.
    void createNodeTrainers();
    // The rules' settings for the graph's network: each node's from its
    // trainer; a node without an enabled trainer does not learn.
    HnnLearningSettings learningSettings(const HnnGraphBinding& binding) const;

private:
    FactorGraph* graph_ = nullptr;
    NavigationWorld* world_ = nullptr;
    long trainingSteps_ = 70000;
    long evaluationInterval_ = 2000;
    long phaseTwoStart_ = 35000;
    int randomActions_ = 3;
    int stepsPerGoal_ = 72;
    qint64 seed_ = 1;
    long stepsTrained_ = 0;
};
