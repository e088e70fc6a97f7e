#pragma once

#include <QGraphicsView>

// A QGraphicsView with the editor's navigation: the wheel scrolls,
// Ctrl+wheel zooms around the cursor, the middle button pans, zoom
// in/out/fit. Used for the
// factor-graph canvas and the configuration window alike.
class ZoomableView : public QGraphicsView {
    Q_OBJECT
public:
    explicit ZoomableView(QGraphicsScene* scene, QWidget* parent = nullptr);

    void zoomBy(double factor);
    void zoomToFit();
    // Whether every item is inside the viewport at the current zoom.
    bool showsAllItems() const;
    // zoomToFit when some item is outside the viewport.
    void fitUnlessAllShown();
    double zoom() const { return transform().m11(); }

protected:
    void wheelEvent(QWheelEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;

private:
    bool panning_ = false;
    QPoint panFrom_;
};
