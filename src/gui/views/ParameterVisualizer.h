#pragma once

#include "gui/views/BasicSerializableVisualizer.h"

class QTreeWidget;

// The fallback visualizer: any object's parameters, read-only, refreshed
// at the coalesced rate (the properties window is the place to edit).
class ParameterVisualizer : public BasicSerializableVisualizer {
    Q_OBJECT
public:
    ParameterVisualizer(FWSerializable* serializable, QWidget* parentWidget);
    void serializableChanged(FWSerializable* serializable) override;

private:
    void rebuild();
    QTreeWidget* tree_;
};
