#pragma once

#include <QGraphicsView>

// A QGraphicsView with the editor's navigation: mouse-wheel zoom around the
// cursor, panning with the middle button, zoom in/out/fit. Used for the
// factor-graph canvas and the configuration window alike.
class ZoomableView : public QGraphicsView {
    Q_OBJECT
public:
    explicit ZoomableView(QGraphicsScene* scene, QWidget* parent = nullptr);

    void zoomBy(double factor);
    void zoomToFit();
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
