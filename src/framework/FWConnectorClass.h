#pragma once

#include "framework/FWSerializable.h"

// Objects a user may create in the configuration window (§2.4.3). How they
// look in the editor (visualizer, dialog, item) is registered on the GUI side
// by type name, so model classes stay free of widgets.
class FWConnectorClass : public FWSerializable {
public:
    explicit FWConnectorClass(const QString& name = QString(), FWSerializable* parent = nullptr)
        : FWSerializable(name, parent) {}
};
