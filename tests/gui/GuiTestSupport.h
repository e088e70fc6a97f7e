#pragma once

#include "framework/FWSerializable.h"

#include <QEvent>
#include <QGraphicsView>
#include <QString>
#include <QStringList>

class MainWindow;
class QSpinBox;

// Helpers shared by the GUI tests.
namespace GuiTest {

// examples/NAME (the directory comes from the FGC_EXAMPLES environment variable).
QString example(const QString& name);

// A synthetic mouse event on a view's viewport at a scene position; unlike
// QTest::mouseMove it carries the held buttons, which drags need.
void mouse(QGraphicsView* view, QEvent::Type type, Qt::MouseButton button, Qt::MouseButtons buttons,
           const QPointF& scenePos);
void click(QGraphicsView* view, const QPointF& scenePos);
void drag(QGraphicsView* view, Qt::MouseButton button, const QPointF& from, const QPointF& to);

// A shown main window without message boxes, at the default size.
void prepare(MainWindow& window);

// The first object of type T in the tree under `object` (itself included).
template <class T>
T* findFirst(FWSerializable* object) {
    if (!object) return nullptr;
    if (auto* t = dynamic_cast<T*>(object)) return t;
    for (FWSerializable* child : object->children())
        if (T* found = findFirst<T>(child)) return found;
    return nullptr;
}

// The pairs of nodes of the canvas graph whose items' scene rectangles
// meet, as "a/b" (empty: no two nodes overlap).
QStringList overlappingNodes(MainWindow& window);

// Clicks the enabled push button `objectName` inside `widget`; false (and
// a test warning) when there is none or it is disabled.
bool clickButton(QWidget* widget, const QString& objectName);
// Types `value` into a spin box as a user does (select all, type, Enter).
void typeInto(QSpinBox* box, int value);

}  // namespace GuiTest
