#include "factorgraph/hnn/HnnNodes.h"

#include "factorgraph/FactorGraph.h"
#include "factorgraph/hnn/HnnMessageRules.h"
#include "framework/FWParameterCheck.h"
#include "framework/FWParameterSynchronizationInterface.h"
#include "framework/FWSerializableFactory.h"

#include <string>

REGISTER_ABSTRACT_SERIALIZABLE(HnnVariableNode, VariableNode)
REGISTER_SERIALIZABLE(HnnPositionNode, HnnVariableNode)
REGISTER_SERIALIZABLE(HnnDestinationNode, HnnVariableNode)
REGISTER_SERIALIZABLE(HnnSubgoalNode, HnnVariableNode)
REGISTER_SERIALIZABLE(HnnInstructionNode, HnnVariableNode)
REGISTER_SERIALIZABLE(HnnActionNode, VariableNode)
REGISTER_ABSTRACT_SERIALIZABLE(HnnFactorNode, FactorNode)
REGISTER_SERIALIZABLE(HnnPositionMapNode, HnnFactorNode)
REGISTER_SERIALIZABLE(HnnDestinationMapNode, HnnFactorNode)
REGISTER_SERIALIZABLE(HnnInstructorNode, HnnFactorNode)
REGISTER_SERIALIZABLE(HnnSumNode, HnnFactorNode)
REGISTER_SERIALIZABLE(HnnActionInstructorNode, FactorNode)

namespace {

// One rule object per kind serves every node (the rules keep no state).
const std::shared_ptr<const FactorMessageRule>& mapRule() {
    static const std::shared_ptr<const FactorMessageRule> rule = std::make_shared<hnn::MapRule>();
    return rule;
}

const std::shared_ptr<const FactorMessageRule>& instructorRule() {
    static const std::shared_ptr<const FactorMessageRule> rule = std::make_shared<hnn::InstructorRule>();
    return rule;
}

// The level parameter of both abstract bases, in a section of their own.
template <class NodeClass>
void synchronizeLevel(NodeClass& node, FWParameterSynchronizationInterface& archive, const QString& section) {
    if (archive.openSection(section) == ARCHIVE_OK) {
        int level = node.level();
        archive.synchronize(QStringLiteral("level"), level,
                            FWParameterOptions::range(node.minimumLevel(), NodeClass::maximumLevel));
        archive.closeSection();
        if (archive.isLoading()) node.setLevel(level);
    }
}

template <class NodeClass>
void checkLevel(const NodeClass& node, int level) {
    FWParameterCheck::inRange(node, "level", "the level", level, node.minimumLevel(), NodeClass::maximumLevel);
}

}  // namespace

HnnVariableNode::HnnVariableNode(const QString& name, FWSerializable* parent) : VariableNode(name, parent) {}

void HnnVariableNode::serializeParameters(FWParameterSynchronizationInterface& archive) {
    VariableNode::serializeParameters(archive);
    synchronizeLevel(*this, archive, QStringLiteral("HnnVariableNode"));
}

void HnnVariableNode::setLevel(int level) {
    checkLevel(*this, level);
    if (level == level_) return;
    level_ = level;
    reportChange(FWChange::Kind::ParameterChanged);
}

HnnFactorNode::HnnFactorNode(const QString& name, FWSerializable* parent) : FactorNode(name, parent) {}

void HnnFactorNode::serializeParameters(FWParameterSynchronizationInterface& archive) {
    FactorNode::serializeParameters(archive);
    synchronizeLevel(*this, archive, QStringLiteral("HnnFactorNode"));
}

void HnnFactorNode::setLevel(int level) {
    checkLevel(*this, level);
    if (level == level_) return;
    level_ = level;
    reportChange(FWChange::Kind::ParameterChanged);
}

std::shared_ptr<const FactorMessageRule> HnnPositionMapNode::messageRule() const {
    return dimensionality() == 2 ? mapRule() : nullptr;
}

std::shared_ptr<const FactorMessageRule> HnnDestinationMapNode::messageRule() const {
    return dimensionality() == 2 ? mapRule() : nullptr;
}

std::shared_ptr<const FactorMessageRule> HnnInstructorNode::messageRule() const {
    return dimensionality() == 3 ? instructorRule() : nullptr;
}

std::shared_ptr<const FactorMessageRule> HnnActionInstructorNode::messageRule() const {
    return dimensionality() == 3 ? instructorRule() : nullptr;
}

HnnSumNode::HnnSumNode(const QString& name, FWSerializable* parent)
    : HnnFactorNode(name, parent), rule_(std::make_shared<hnn::SumRule>(alpha_)) {}

void HnnSumNode::serializeParameters(FWParameterSynchronizationInterface& archive) {
    HnnFactorNode::serializeParameters(archive);
    if (archive.openSection(QStringLiteral("HnnSumNode")) == ARCHIVE_OK) {
        double alpha = alpha_;
        archive.synchronize(QStringLiteral("destinationWeight"), alpha, FWParameterOptions::range(0, 1));
        archive.closeSection();
        if (archive.isLoading()) setDestinationWeight(alpha);
    }
}

void HnnSumNode::setDestinationWeight(double alpha) {
    FWParameterCheck::inRange(*this, "destinationWeight", "the destination weight", alpha, 0, 1);
    if (alpha == alpha_) return;
    alpha_ = alpha;
    rule_ = std::make_shared<hnn::SumRule>(alpha_);
    // The compiled graph holds the old rule.
    if (FactorGraph* g = graph()) g->structureChanged();
    reportChange(FWChange::Kind::ParameterChanged);
}

std::shared_ptr<const FactorMessageRule> HnnSumNode::messageRule() const {
    const int d = dimensionality();
    if (d != 2 && d != 3) return nullptr;
    const int n = variables()[0]->states();
    for (const VariableNode* v : variables())
        if (v->states() != n) return nullptr;
    return rule_;
}
