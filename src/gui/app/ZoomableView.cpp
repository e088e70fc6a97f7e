#include "gui/app/ZoomableView.h"

#include <QMouseEvent>
#include <QScrollBar>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>

ZoomableView::ZoomableView(QGraphicsScene* scene, QWidget* parent) : QGraphicsView(scene, parent) {
    setRenderHints(QPainter::Antialiasing | QPainter::TextAntialiasing);
    setTransformationAnchor(QGraphicsView::AnchorUnderMouse);
    setDragMode(QGraphicsView::RubberBandDrag);
    setContextMenuPolicy(Qt::NoContextMenu);  // the scenes show their menus on right-click release
}

void ZoomableView::zoomBy(double factor) {
    const double next = std::clamp(zoom() * factor, 0.05, 20.0);
    const double applied = next / zoom();
    scale(applied, applied);
}

void ZoomableView::zoomToFit() {
    QRectF bounds = scene()->itemsBoundingRect();
    if (bounds.isEmpty()) bounds = QRectF(-200, -150, 400, 300);
    fitInView(bounds.adjusted(-40, -40, 40, 40), Qt::KeepAspectRatio);
    if (zoom() > 1.5) {
        const double back = 1.5 / zoom();
        scale(back, back);
    }
}

bool ZoomableView::showsAllItems() const {
    const QRectF bounds = scene()->itemsBoundingRect();
    if (bounds.isEmpty()) return true;
    const QRectF visible = mapToScene(viewport()->rect()).boundingRect();
    return visible.contains(bounds);
}

void ZoomableView::fitUnlessAllShown() {
    if (!showsAllItems()) zoomToFit();
}

void ZoomableView::wheelEvent(QWheelEvent* event) {
    // As in most editors: the wheel scrolls, Ctrl+wheel zooms.
    if (!(event->modifiers() & Qt::ControlModifier)) {
        QGraphicsView::wheelEvent(event);
        return;
    }
    const double steps = event->angleDelta().y() / 120.0;
    if (steps != 0) zoomBy(std::pow(1.15, steps));
    event->accept();
}

void ZoomableView::mousePressEvent(QMouseEvent* event) {
    if (event->button() == Qt::MiddleButton) {
        panning_ = true;
        panFrom_ = event->pos();
        setCursor(Qt::ClosedHandCursor);
        event->accept();
        return;
    }
    QGraphicsView::mousePressEvent(event);
}

void ZoomableView::mouseMoveEvent(QMouseEvent* event) {
    if (panning_) {
        const QPoint delta = event->pos() - panFrom_;
        panFrom_ = event->pos();
        horizontalScrollBar()->setValue(horizontalScrollBar()->value() - delta.x());
        verticalScrollBar()->setValue(verticalScrollBar()->value() - delta.y());
        event->accept();
        return;
    }
    QGraphicsView::mouseMoveEvent(event);
}

void ZoomableView::mouseReleaseEvent(QMouseEvent* event) {
    if (panning_ && event->button() == Qt::MiddleButton) {
        panning_ = false;
        unsetCursor();
        event->accept();
        return;
    }
    QGraphicsView::mouseReleaseEvent(event);
}
