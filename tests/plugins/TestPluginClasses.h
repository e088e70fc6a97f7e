#pragma once

// The one class each test plugin registers (under its own name): enough
// for the factory, list-types and a setup to hold it.
#include "framework/FWSerializable.h"

#define FGC_TEST_PLUGIN_CLASS(Class)                                                              \
    class Class : public FWSerializable {                                                         \
    public:                                                                                       \
        Class(const QString& name, FWSerializable* parent) : FWSerializable(name, parent) {}      \
        QString getType() const override { return QStringLiteral(#Class); }                       \
    };
