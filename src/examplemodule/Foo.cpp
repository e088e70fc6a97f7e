#include "examplemodule/Foo.h"

#include "factorgraph/FactorGraph.h"
#include "framework/FWSerializableFactory.h"

REGISTER_SERIALIZABLE(Foo, ExtendedConnectorClass)

Foo::Foo(const QString& name, FWSerializable* parent) : ExtendedConnectorClass(name, parent) {
    factorGraph = nullptr;
    declareConnectedSerializable(QStringLiteral("factorGraph"), QStringLiteral("FactorGraph"), &factorGraph,
                                 QStringLiteral("connected FactorGraph:"));
    content = QStringLiteral("Hello World!");
}

QString Foo::getType() const { return QStringLiteral("Foo"); }

void Foo::serializeParameters(FWParameterSynchronizationInterface& archive) {
    ExtendedConnectorClass::serializeParameters(archive);
    if (archive.openSection(QStringLiteral("Foo")) == ARCHIVE_OK) {
        synchronizeConnectedSerializable(archive, &factorGraph);
        archive.synchronize(QStringLiteral("content"), content);
        archive.closeSection();
    }
}

Foo::~Foo() = default;
