#pragma once

// Small serializable classes that exercise every feature of the framework.

#include "framework/ExtendedConnectorClass.h"
#include "framework/FWParameterSynchronizationInterface.h"
#include "framework/FWSerializableReference.h"

#include <QPointF>
#include <QSizeF>

// Every parameter type, plus bulk data.
class TestAllTypes : public FWConnectorClass {
public:
    enum class Mode { Alpha, Beta, Gamma };

    TestAllTypes(const QString& name = QString(), FWSerializable* parent = nullptr) : FWConnectorClass(name, parent) {}
    QString getType() const override { return QStringLiteral("TestAllTypes"); }
    void serializeParameters(FWParameterSynchronizationInterface& archive) override;
    void serializeData(FWParameterSynchronizationInterface& archive) override;
    void establishConnections() override { other.resolve(root(), QString(), this, QStringLiteral("other")); }

    bool flag = false;
    int count = 3;
    qint64 big = 1;
    double ratio = 0.5;
    QString text = QStringLiteral("hello");
    Mode mode = Mode::Alpha;
    QPointF position;
    QSizeF extent{1, 1};
    QStringList words;
    std::vector<int> integers;
    std::vector<double> reals;
    QVector<double> qreals;
    FWSerializableReference other;
    std::vector<double> trace;  // bulk, in .data
    int traceLength = 0;        // the shape of `trace`, in XML
};

// A class hierarchy for polymorphic restore (§2.4.2): a list of base pointers.
class TestShape : public FWConnectorClass {
public:
    TestShape(const QString& name = QString(), FWSerializable* parent = nullptr) : FWConnectorClass(name, parent) {}
    void serializeParameters(FWParameterSynchronizationInterface& archive) override;
    virtual double area() const = 0;
    double scale = 1;
};

class TestSquare : public TestShape {
public:
    TestSquare(const QString& name = QString(), FWSerializable* parent = nullptr) : TestShape(name, parent) {}
    QString getType() const override { return QStringLiteral("TestSquare"); }
    void serializeParameters(FWParameterSynchronizationInterface& archive) override;
    double area() const override { return scale * side * side; }
    double side = 2;
};

class TestCircle : public TestShape {
public:
    TestCircle(const QString& name = QString(), FWSerializable* parent = nullptr) : TestShape(name, parent) {}
    QString getType() const override { return QStringLiteral("TestCircle"); }
    void serializeParameters(FWParameterSynchronizationInterface& archive) override;
    double area() const override { return scale * 3.0 * radius * radius; }
    double radius = 1;
};

// Holds shapes as children and keeps a typed list of them.
class TestDrawing : public FWConnectorClass {
public:
    TestDrawing(const QString& name = QString(), FWSerializable* parent = nullptr) : FWConnectorClass(name, parent) {}
    QString getType() const override { return QStringLiteral("TestDrawing"); }
    std::vector<TestShape*> shapes() const { return childrenOfType<TestShape>(); }
    int structureChanges = 0;

protected:
    void childrenChanged() override { ++structureChanges; }
};

// A declared link, as Foo has one.
class TestLinker : public ExtendedConnectorClass {
public:
    TestLinker(const QString& name = QString(), FWSerializable* parent = nullptr);
    QString getType() const override { return QStringLiteral("TestLinker"); }
    void serializeParameters(FWParameterSynchronizationInterface& archive) override;
    TestDrawing* drawing = nullptr;
    TestLinker* peer = nullptr;
};
