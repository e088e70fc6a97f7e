#pragma once

#include <QEvent>
#include <QGraphicsView>
#include <QString>

class MainWindow;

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

}  // namespace GuiTest
