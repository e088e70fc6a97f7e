#pragma once

#include "factorgraph/FactorNode.h"

// A factor that says "all my variables are in the same state", with its own
// message rule instead of a table: the message to one variable is the
// product of the messages from the others, state by state. Its variables
// must have the same number of states.
class AgreementNode : public FactorNode {
public:
    explicit AgreementNode(const QString& name = QString(), FWSerializable* parent = nullptr);
    QString getType() const override { return QStringLiteral("AgreementNode"); }
    std::shared_ptr<const FactorMessageRule> messageRule() const override;
};
