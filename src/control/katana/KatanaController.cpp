#include "control/katana/KatanaController.h"

#include "datasources/DataVariable.h"
#include "datasources/katana/KatanaBaseModel.h"
#include "factorgraph/FactorGraph.h"
#include "factorgraph/FactorNode.h"
#include "factorgraph/VariableNode.h"
#include "framework/FWError.h"
#include "framework/FWParameterCheck.h"
#include "framework/FWParameterSynchronizationInterface.h"
#include "framework/FWSerializableFactory.h"

#include <algorithm>
#include <cmath>

REGISTER_SERIALIZABLE(KatanaController, ExtendedConnectorClass)

namespace {
constexpr double pi = 3.14159265358979323846;
constexpr int cartesianCount = 3;  // X, Y, Z come first in standardVariableNames()
}  // namespace

KatanaController::KatanaController(const QString& name, FWSerializable* parent) : ExtendedConnectorClass(name, parent) {
    declareConnectedSerializable(QStringLiteral("graph"), QStringLiteral("FactorGraph"), &graph_,
                                 QStringLiteral("factor graph:"));
    declareConnectedSerializable(QStringLiteral("arm"), QStringLiteral("KatanaBaseModel"), &arm_,
                                 QStringLiteral("arm:"));
}

void KatanaController::serializeParameters(FWParameterSynchronizationInterface& archive) {
    ExtendedConnectorClass::serializeParameters(archive);
    if (archive.openSection(QStringLiteral("KatanaController")) == ARCHIVE_OK) {
        synchronizeConnectedSerializable(archive, &graph_);
        synchronizeConnectedSerializable(archive, &arm_);
        int iterations = iterations_;
        double change = assumedChangeDegrees_, decay = angleDecay_;
        TargetEncoding targetEncoding = targetEncoding_;
        archive.synchronize(QStringLiteral("iterations"), iterations, FWParameterOptions::range(1, maximumIterations));
        archive.synchronize(QStringLiteral("assumedChangeDegrees"), change, FWParameterOptions::range(1e-6, 180));
        archive.synchronize(QStringLiteral("angleDecay"), decay,
                            FWParameterOptions::range(DataVariable::minimumDecay, DataVariable::maximumDecay));
        archive.synchronize(QStringLiteral("targetEncoding"), targetEncoding, {"singleState", "linear"});
        archive.closeSection();
        if (archive.isLoading()) {
            setIterations(iterations);
            setAssumedChangeDegrees(change);
            setAngleDecay(decay);
            setTargetEncoding(targetEncoding);
        }
    }
}

void KatanaController::setGraph(FactorGraph* graph) { setConnectedSerializable(QStringLiteral("graph"), graph); }
void KatanaController::setArm(KatanaBaseModel* arm) { setConnectedSerializable(QStringLiteral("arm"), arm); }

void KatanaController::setIterations(int iterations) {
    FWParameterCheck::inRange(*this, "iterations", "the number of iterations", iterations, 1, maximumIterations);
    FWParameterCheck::assign(*this, iterations_, iterations);
}

void KatanaController::setAssumedChangeDegrees(double degrees) {
    FWParameterCheck::inRange(*this, "assumedChangeDegrees", "the assumed change per iteration", degrees, 1e-6, 180);
    FWParameterCheck::assign(*this, assumedChangeDegrees_, degrees);
}

void KatanaController::setAngleDecay(double decay) {
    FWParameterCheck::inRange(*this, "angleDecay", "the population code's decay", decay, DataVariable::minimumDecay,
                              DataVariable::maximumDecay);
    FWParameterCheck::assign(*this, angleDecay_, decay);
}

void KatanaController::setTargetEncoding(TargetEncoding encoding) {
    FWParameterCheck::assign(*this, targetEncoding_, encoding);
}

std::vector<KatanaController::Observed> KatanaController::observed() const {
    std::vector<Observed> vars;
    if (!graph_ || !arm_) return vars;
    for (const QString& name : KatanaBaseModel::standardVariableNames()) {
        Observed o;
        o.variable = arm_->variable(name);
        if (o.variable)
            for (VariableNode* node : graph_->variables())
                if (node->evidenceSourceObject() == o.variable) o.node = node;
        if (!o.variable || !o.node) return {};
        vars.push_back(o);
    }
    return vars;
}

void KatanaController::validate() const {
    const FWError::Location where = errorLocation();
    if (!graph_) throw FWError("no factor graph is linked", where);
    if (!arm_) throw FWError("no arm is linked", where);
    for (const QString& name : KatanaBaseModel::standardVariableNames()) {
        DataVariable* v = arm_->variable(name);
        if (!v) throw FWError("the arm has no data variable '" + name.toStdString() + "'", where);
        VariableNode* node = nullptr;
        for (VariableNode* n : graph_->variables())
            if (n->evidenceSourceObject() == v) node = n;
        if (!node)
            throw FWError("no variable node of the graph is linked to data variable '" + name.toStdString() + "'",
                          where);
        if (node->states() != v->states())
            throw FWError("variable node '" + node->name().toStdString() + "' has " + std::to_string(node->states()) +
                              " states, but data variable '" + name.toStdString() + "' encodes " +
                              std::to_string(v->states()),
                          where);
        if (node->connectedFactors().empty())
            throw FWError("variable node '" + node->name().toStdString() + "' is connected to no factor", where);
    }
}

bool KatanaController::infer(const std::vector<Observed>& vars, const katana::Point& target,
                             const katana::JointAngles& angles, katana::JointAngles& result) {
    const double cartesian[cartesianCount] = {target.x, target.y, target.z};
    for (int k = 0; k < cartesianCount; ++k) {
        if (targetEncoding_ == TargetEncoding::SingleState) {
            vars[k].variable->setValue(cartesian[k]);
        } else {
            vars[k].variable->clearValue();
            vars[k].node->setSoftEvidence(vars[k].variable->encode(cartesian[k], DataVariable::Encoding::Linear, 1));
        }
    }
    for (int j = 0; j < katana::jointCount; ++j) {
        const Observed& o = vars[cartesianCount + j];
        // The DataVariable stays without a value so that the node uses the
        // population code set on it.
        o.variable->clearValue();
        o.node->setSoftEvidence(o.variable->encode(angles[j], DataVariable::Encoding::PopulationCode, angleDecay_));
    }
    try {
        graph_->runInference();
    } catch (const FWError&) {
        return false;  // evidence of probability zero under the model
    }
    lastMessages_.inputs.assign(vars.size(), {});
    lastMessages_.outputs.assign(vars.size(), {});
    for (std::size_t k = 0; k < vars.size(); ++k) {
        const Observed& o = vars[k];
        lastMessages_.inputs[k] = o.node->evidence();
        std::vector<double> output(static_cast<std::size_t>(o.node->states()), 1.0);
        for (FactorNode* f : o.node->connectedFactors()) {
            const std::vector<double> m = graph_->factorToVariableMessage(f, o.node);
            if (m.size() != output.size()) return false;
            for (std::size_t i = 0; i < output.size(); ++i) output[i] *= m[i];
        }
        double total = 0;
        for (double x : output) total += x;
        if (!(total > 0) || !std::isfinite(total)) return false;
        for (double& x : output) x /= total;
        lastMessages_.outputs[k] = output;
        if (k >= cartesianCount) result[k - cartesianCount] = o.variable->decode(output);
    }
    return true;
}

katana::JointAngles KatanaController::decide(const katana::Point& target, const katana::JointAngles& current) {
    std::vector<Observed> vars = observed();
    if (vars.empty()) validate();  // throws with the reason
    const std::string outside = katana::workspaceProblem(target, arm_->collisionLimits());
    if (!outside.empty()) throw FWError(outside, errorLocation());
    const double assumedChange = assumedChangeDegrees_ * pi / 180;
    katana::JointAngles assumed = current, decided = current;
    lastDecisionFailed_ = false;
    for (int iteration = 0; iteration < iterations_; ++iteration) {
        katana::JointAngles result = assumed;
        if (!infer(vars, target, assumed, result)) {
            lastDecisionFailed_ = true;
            decided = current;
            break;
        }
        decided = katana::clampToRanges(result);
        if (iteration + 1 < iterations_) {
            // Where the arm would be after a move of `assumedChange` towards it.
            const double change = katana::largestChange(assumed, decided);
            assumed = change <= assumedChange ? decided
                                              : katana::interpolate(assumed, decided, assumedChange / change);
        }
    }
    // Leave the graph as the data variables describe it.
    for (int j = 0; j < katana::jointCount; ++j) vars[cartesianCount + j].node->clearEvidence();
    for (int k = 0; k < cartesianCount; ++k) {
        vars[k].variable->clearValue();
        if (targetEncoding_ == TargetEncoding::Linear) vars[k].node->clearEvidence();
    }
    return decided;
}
