#pragma once

#include "gui/views/BasicSerializableVisualizer.h"

class Foo;
class QLabel;

// The visualizer of the example class Foo (Listing 2.3, Fig. 2.7).
class FooVisualizer : public BasicSerializableVisualizer {
    Q_OBJECT
    QLabel* label;

public:
    FooVisualizer(Foo* foo, QWidget* parentWidget);
    ~FooVisualizer() override;
    void serializableChanged(FWSerializable* serializable) override;
    QString shownText() const;
};
