#pragma once

#include "framework/FWSerializableObserver.h"

#include <QWidget>

#include <functional>

class ChangeCoalescer;
class EditorContext;
class FWError;
class FWSerializable;
class QMenu;
class QVBoxLayout;

// The base of every visualizer (Listing 2.3): a widget that watches one
// object. Subclasses reimplement serializableChanged() as in the listing;
// it is called through a ChangeCoalescer, so at most about 30 times a
// second however often the object changes. Right-click exports the view as
// an SVG figure (QSvgGenerator) or a PNG image.
class BasicSerializableVisualizer : public QWidget, public FWSerializableObserver {
    Q_OBJECT
public:
    BasicSerializableVisualizer(FWSerializable* serializable, QWidget* parentWidget);
    ~BasicSerializableVisualizer() override;

    FWSerializable* getConnectedSerializable() const { return serializable_; }
    QVBoxLayout* getLayout() const { return layout_; }

    EditorContext* context() const { return context_; }
    virtual void setContext(EditorContext* context) { context_ = context; }
    // An error worded for the user: objects named by their names, as the
    // editor's other messages do (EditorContext::errorText).
    QString errorText(const FWError& error) const;
    // The registry key of this visualizer ("contents", "beliefs", ...).
    QString kind() const { return kind_; }
    void setKind(const QString& kind) { kind_ = kind; }

    // Also watch `other` (e.g. a belief view watches its graph).
    void watch(FWSerializable* other);
    // How many coalesced deliveries reached serializableChanged (tests).
    int deliveries() const { return deliveries_; }

    // For `fgcontrol --screenshot --run`: a view that runs something of its
    // own (a training run, an experiment) starts it with its current
    // settings and returns when it has ended; true when it ran to the end.
    // The others have nothing to run and return false.
    virtual bool runAndWait(int timeoutMs) {
        (void)timeoutMs;
        return false;
    }

    // Throw FWError naming the file (ImageFiles).
    void exportSvg(const QString& path);
    void exportPng(const QString& path);
    // The right-click menu: "Export as SVG..." and "Export as PNG..."
    // (object names exportSvg, exportPng), each asking for the file through
    // the export file chooser. The caller owns the menu.
    QMenu* createContextMenu();
    // Asks where to export ("svg" or "png"); empty: cancelled. The default
    // is a file dialog; tests replace it. Shared by every visualizer.
    using ExportFileChooser = std::function<QString(const QString& format)>;
    static void setExportFileChooser(ExportFileChooser chooser);

    void serializableChanged(FWSerializable* serializable) override { (void)serializable; }
    void serializableDestroyed(FWSerializable* serializable) override;

signals:
    // The watched object is gone; the dock holding this view closes.
    void connectedSerializableDestroyed();

protected:
    void contextMenuEvent(QContextMenuEvent* event) override;

private:
    void askAndExport(const QString& format);

    FWSerializable* serializable_;
    EditorContext* context_ = nullptr;
    QVBoxLayout* layout_;
    ChangeCoalescer* coalescer_;
    QString kind_;
    int deliveries_ = 0;
};
