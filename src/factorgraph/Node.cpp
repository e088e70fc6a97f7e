#include "factorgraph/Node.h"

#include "factorgraph/FactorGraph.h"
#include "framework/FWSerializableFactory.h"

REGISTER_ABSTRACT_SERIALIZABLE(Node, ExtendedConnectorClass)

Node::Node(const QString& name, FWSerializable* parent) : ExtendedConnectorClass(name, parent) {}

void Node::serializeParameters(FWParameterSynchronizationInterface& archive) {
    ExtendedConnectorClass::serializeParameters(archive);
    if (archive.openSection(QStringLiteral("Node")) == ARCHIVE_OK) {
        archive.synchronize(QStringLiteral("position"), position_);
        archive.closeSection();
    }
}

FactorGraph* Node::graph() const { return dynamic_cast<FactorGraph*>(parent()); }

void Node::setPosition(const QPointF& position) {
    if (position == position_) return;
    position_ = position;
    reportChange(FWChange::Kind::ParameterChanged);
}

bool Node::acceptsParent(const FWSerializable& parent) const { return dynamic_cast<const FactorGraph*>(&parent); }
