#pragma once

#include "gui/views/BasicSerializableVisualizer.h"

class FactorNode;
class FactorTableWidget;

// The factor contents monitor: a factor's table as grey values, live
// (refreshed at the coalesced rate while a trainer changes it).
class FactorContentsVisualizer : public BasicSerializableVisualizer {
    Q_OBJECT
public:
    FactorContentsVisualizer(FactorNode* factor, QWidget* parentWidget);
    void serializableChanged(FWSerializable* serializable) override;
    void serializableDestroyed(FWSerializable* serializable) override;
    FactorTableWidget* table() const { return table_; }

private:
    FactorTableWidget* table_;
};
