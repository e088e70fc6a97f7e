#pragma once

#include "control/katana/KatanaPolicy.h"
#include "framework/ExtendedConnectorClass.h"

#include <vector>

class DataVariable;
class FactorGraph;
class KatanaBaseModel;
class VariableNode;

// The iterative factor-graph controller of §3.7.3. One decision:
//  1. clamp X, Y, Z to the target (single-state messages; with
//     targetEncoding Linear, weights on the two nearest states instead, so
//     that the graph sees where in its bin the target lies) and feed each
//     angle A1–A4 as a gradient-shaped population code around the current
//     angle (exp(−angleDecay · d / bin width), §3.5);
//  2. run BP on the linked graph and decode, for every angle, the message
//     arriving at its node (the graph's belief given all other inputs) with
//     the angle's DataVariable decoder into a target angle;
//  3. iterate `iterations` times (5), each time assuming that the arm has
//     moved `assumedChangeDegrees` (17°) of the largest joint change
//     towards the last result, and feed that configuration instead;
//  4. the last result is the target of the next linear move.
// The caller (KatanaEvaluation) moves for its `moveSeconds` (300 ms) and
// asks again. A target or configuration the model gives probability zero keeps
// the arm where it is (lastDecisionFailed()).
class KatanaController : public ExtendedConnectorClass, public KatanaPolicy {
public:
    explicit KatanaController(const QString& name = QString(), FWSerializable* parent = nullptr);

    QString getType() const override { return QStringLiteral("KatanaController"); }
    void serializeParameters(FWParameterSynchronizationInterface& archive) override;

    /// @name Links and parameters
    /// The setters throw FWError naming this object and the parameter for a
    /// value outside the range given.
    /// @{
    FactorGraph* graph() const { return graph_; }
    void setGraph(FactorGraph* graph);
    KatanaBaseModel* arm() const { return arm_; }
    void setArm(KatanaBaseModel* arm);
    // In [1, maximumIterations].
    int iterations() const { return iterations_; }
    void setIterations(int iterations);
    // In (0, 180].
    double assumedChangeDegrees() const { return assumedChangeDegrees_; }
    void setAssumedChangeDegrees(double degrees);
    // In [DataVariable::minimumDecay, DataVariable::maximumDecay].
    double angleDecay() const { return angleDecay_; }
    void setAngleDecay(double decay);
    // How the target's X, Y, Z enter: one state (§3.7.3, the default) or
    // the DataVariable's linear two-state code.
    enum class TargetEncoding { SingleState, Linear };
    TargetEncoding targetEncoding() const { return targetEncoding_; }
    void setTargetEncoding(TargetEncoding encoding);
    /// @}

    static constexpr int maximumIterations = 1000;

    // Checks links and that the graph observes X, Y, Z, A1–A4 of the arm.
    void validate() const;

    /// @name KatanaPolicy
    /// @{
    katana::JointAngles decide(const katana::Point& target, const katana::JointAngles& current) override;
    const char* policyName() const override { return "factor graph"; }
    /// @}

    bool lastDecisionFailed() const { return lastDecisionFailed_; }
    // The input and output messages of the last BP run per observed variable
    // (X, Y, Z, A1–A4), for the panel of Fig. 3.21.
    struct Messages {
        std::vector<std::vector<double>> inputs, outputs;
    };
    const Messages& lastMessages() const { return lastMessages_; }

private:
    struct Observed {
        DataVariable* variable = nullptr;
        VariableNode* node = nullptr;
    };
    // X, Y, Z, A1..A4; throws (via validate) when one is missing.
    std::vector<Observed> observed() const;
    // One BP pass from `angles`; false when the evidence has probability 0.
    bool infer(const std::vector<Observed>& vars, const katana::Point& target, const katana::JointAngles& angles,
               katana::JointAngles& result);

    FactorGraph* graph_ = nullptr;
    KatanaBaseModel* arm_ = nullptr;
    int iterations_ = 5;
    double assumedChangeDegrees_ = 17;
    double angleDecay_ = 1.0;
    TargetEncoding targetEncoding_ = TargetEncoding::SingleState;
    bool lastDecisionFailed_ = false;
    Messages lastMessages_;
};
