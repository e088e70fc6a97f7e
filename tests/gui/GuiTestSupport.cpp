#include "GuiTestSupport.h"

#include "gui/app/EditorContext.h"
#include "gui/app/MainWindow.h"
#include "gui/canvas/FactorGraphScene.h"
#include "gui/canvas/NodeItem.h"
#include "factorgraph/FactorGraph.h"

#include <QApplication>
#include <QDir>
#include <QMouseEvent>
#include <QPushButton>
#include <QSpinBox>
#include <QtTest>

namespace GuiTest {

QString example(const QString& name) {
    return QDir(qEnvironmentVariable("FGC_EXAMPLES", QStringLiteral("examples"))).filePath(name);
}

void mouse(QGraphicsView* view, QEvent::Type type, Qt::MouseButton button, Qt::MouseButtons buttons,
           const QPointF& scenePos) {
    const QPoint local = view->mapFromScene(scenePos);
    QMouseEvent event(type, local, view->viewport()->mapToGlobal(local), button, buttons, Qt::NoModifier);
    QApplication::sendEvent(view->viewport(), &event);
}

void click(QGraphicsView* view, const QPointF& scenePos) {
    mouse(view, QEvent::MouseButtonPress, Qt::LeftButton, Qt::LeftButton, scenePos);
    mouse(view, QEvent::MouseButtonRelease, Qt::LeftButton, Qt::NoButton, scenePos);
}

void drag(QGraphicsView* view, Qt::MouseButton button, const QPointF& from, const QPointF& to) {
    mouse(view, QEvent::MouseButtonPress, button, button, from);
    for (int i = 1; i <= 5; ++i) mouse(view, QEvent::MouseMove, Qt::NoButton, button, from + (to - from) * (i / 5.0));
    mouse(view, QEvent::MouseButtonRelease, button, Qt::NoButton, to);
}

void prepare(MainWindow& window) {
    window.setInteractive(false);
    window.resize(MainWindow::defaultWidth, MainWindow::defaultHeight);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QApplication::processEvents();
}

QStringList overlappingNodes(MainWindow& window) {
    QStringList overlaps;
    std::vector<NodeItem*> items;
    for (FWSerializable* child : window.context()->canvasGraph()->children())
        if (NodeItem* item = window.canvas()->itemFor(child->id())) items.push_back(item);
    for (std::size_t i = 0; i < items.size(); ++i)
        for (std::size_t j = i + 1; j < items.size(); ++j)
            if (items[i]->sceneBoundingRect().intersects(items[j]->sceneBoundingRect()))
                overlaps << items[i]->name() + QStringLiteral("/") + items[j]->name();
    return overlaps;
}

bool clickButton(QWidget* widget, const QString& objectName) {
    auto* button = widget->findChild<QPushButton*>(objectName);
    if (!button || !button->isEnabled()) {
        qWarning("no enabled button '%s'", qPrintable(objectName));
        return false;
    }
    QTest::mouseClick(button, Qt::LeftButton);
    return true;
}

void typeInto(QSpinBox* box, int value) {
    box->selectAll();
    QTest::keyClicks(box, QString::number(value));
    QTest::keyClick(box, Qt::Key_Enter);
}

}  // namespace GuiTest
