#include "TestObjects.h"

#include "framework/FWSerializableFactory.h"

#include <algorithm>

REGISTER_SERIALIZABLE(TestAllTypes, FWConnectorClass)
REGISTER_ABSTRACT_SERIALIZABLE(TestShape, FWConnectorClass)
REGISTER_SERIALIZABLE(TestSquare, TestShape)
REGISTER_SERIALIZABLE(TestCircle, TestShape)
REGISTER_SERIALIZABLE(TestDrawing, FWConnectorClass)
REGISTER_SERIALIZABLE(TestLinker, ExtendedConnectorClass)

void TestAllTypes::serializeParameters(FWParameterSynchronizationInterface& archive) {
    FWConnectorClass::serializeParameters(archive);
    if (archive.openSection(QStringLiteral("TestAllTypes")) == ARCHIVE_OK) {
        archive.synchronize(QStringLiteral("flag"), flag);
        archive.synchronize(QStringLiteral("count"), count, FWParameterOptions::range(0, 100));
        archive.synchronize(QStringLiteral("big"), big);
        archive.synchronize(QStringLiteral("ratio"), ratio, FWParameterOptions::range(0, 1));
        archive.synchronize(QStringLiteral("text"), text);
        archive.synchronize(QStringLiteral("mode"), mode, {"alpha", "beta", "gamma"});
        archive.synchronize(QStringLiteral("position"), position);
        archive.synchronize(QStringLiteral("extent"), extent);
        archive.synchronize(QStringLiteral("words"), words);
        archive.synchronize(QStringLiteral("integers"), integers);
        archive.synchronize(QStringLiteral("reals"), reals);
        archive.synchronize(QStringLiteral("qreals"), qreals);
        archive.synchronize(QStringLiteral("other"), other);
        archive.synchronize(QStringLiteral("traceLength"), traceLength, FWParameterOptions::range(0, 1e8));
        archive.closeSection();
    }
}

void TestAllTypes::serializeData(FWParameterSynchronizationInterface& archive) {
    if (archive.openSection(QStringLiteral("TestAllTypes")) == ARCHIVE_OK) {
        archive.synchronizeArray(QStringLiteral("trace"), trace, static_cast<std::size_t>(traceLength));
        archive.closeSection();
    }
}

void TestShape::serializeParameters(FWParameterSynchronizationInterface& archive) {
    FWConnectorClass::serializeParameters(archive);
    if (archive.openSection(QStringLiteral("TestShape")) == ARCHIVE_OK) {
        archive.synchronize(QStringLiteral("scale"), scale);
        archive.closeSection();
    }
}

void TestSquare::serializeParameters(FWParameterSynchronizationInterface& archive) {
    TestShape::serializeParameters(archive);
    if (archive.openSection(QStringLiteral("TestSquare")) == ARCHIVE_OK) {
        archive.synchronize(QStringLiteral("side"), side);
        archive.closeSection();
    }
}

void TestCircle::serializeParameters(FWParameterSynchronizationInterface& archive) {
    TestShape::serializeParameters(archive);
    if (archive.openSection(QStringLiteral("TestCircle")) == ARCHIVE_OK) {
        archive.synchronize(QStringLiteral("radius"), radius);
        archive.closeSection();
    }
}

TestLinker::TestLinker(const QString& name, FWSerializable* parent) : ExtendedConnectorClass(name, parent) {
    declareConnectedSerializable(QStringLiteral("drawing"), QStringLiteral("TestDrawing"), &drawing,
                                 QStringLiteral("connected drawing:"));
    declareConnectedSerializable(QStringLiteral("peer"), QStringLiteral("TestLinker"), &peer,
                                 QStringLiteral("peer:"));
}

void TestLinker::serializeParameters(FWParameterSynchronizationInterface& archive) {
    ExtendedConnectorClass::serializeParameters(archive);
    if (archive.openSection(QStringLiteral("TestLinker")) == ARCHIVE_OK) {
        synchronizeConnectedSerializable(archive, &drawing);
        synchronizeConnectedSerializable(archive, &peer);
        archive.closeSection();
    }
}
