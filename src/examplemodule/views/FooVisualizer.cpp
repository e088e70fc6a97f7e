#include "examplemodule/views/FooVisualizer.h"

#include "examplemodule/Foo.h"
#include "gui/views/ViewRegistry.h"

#include <QLabel>
#include <QVBoxLayout>

REGISTER_VISUALIZER(Foo, FooVisualizer, "foo", "Foo content")

FooVisualizer::FooVisualizer(Foo* foo, QWidget* parentWidget) : BasicSerializableVisualizer(foo, parentWidget) {
    label = new QLabel(foo ? foo->content : QString());
    this->getLayout()->addWidget(label);
}

FooVisualizer::~FooVisualizer() = default;

void FooVisualizer::serializableChanged(FWSerializable* serializable) {
    Foo* foo = dynamic_cast<Foo*>(getConnectedSerializable());
    if (serializable == foo && foo) label->setText(foo->content);
}

QString FooVisualizer::shownText() const { return label->text(); }
