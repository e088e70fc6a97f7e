#pragma once

// The extension example of §2.4.3 (Listings 2.1-2.2): the smallest class a
// user can create, with one string parameter and one managed link. Its
// visualizer and dialog live in src/gui (docs/extending.md walks through all).

#include "framework/ExtendedConnectorClass.h"

class FactorGraph;

class Foo : public ExtendedConnectorClass {
public:
    FactorGraph* factorGraph;
    QString content;

    Foo(const QString& name = QString(), FWSerializable* parent = nullptr);
    ~Foo() override;
    QString getType() const override;

protected:
    void serializeParameters(FWParameterSynchronizationInterface& archive) override;
};
