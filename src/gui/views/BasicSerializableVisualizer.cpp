#include "gui/views/BasicSerializableVisualizer.h"

#include "framework/FWError.h"
#include "framework/FWSerializable.h"
#include "gui/app/ChangeCoalescer.h"
#include "gui/app/EditorContext.h"
#include "gui/app/ImageFiles.h"

#include <QContextMenuEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenu>
#include <QMessageBox>
#include <QPainter>
#include <QVBoxLayout>

#include <memory>

BasicSerializableVisualizer::BasicSerializableVisualizer(FWSerializable* serializable, QWidget* parentWidget)
    : QWidget(parentWidget), serializable_(serializable), layout_(new QVBoxLayout(this)),
      coalescer_(new ChangeCoalescer(this)) {
    layout_->setContentsMargins(4, 4, 4, 4);
    connect(coalescer_, &ChangeCoalescer::changed, this, [this](const QList<FWSerializable*>& objects) {
        ++deliveries_;
        for (FWSerializable* o : objects) serializableChanged(o);
    });
    connect(coalescer_, &ChangeCoalescer::watchedDestroyed, this,
            [this](FWSerializable* gone) { serializableDestroyed(gone); });
    if (serializable_) coalescer_->watch(serializable_);
}

BasicSerializableVisualizer::~BasicSerializableVisualizer() = default;

void BasicSerializableVisualizer::watch(FWSerializable* other) { coalescer_->watch(other); }

void BasicSerializableVisualizer::serializableDestroyed(FWSerializable* serializable) {
    if (serializable != serializable_) return;
    serializable_ = nullptr;
    coalescer_->unwatchAll();
    emit connectedSerializableDestroyed();
}

namespace {
BasicSerializableVisualizer::ExportFileChooser& exportFileChooser() {
    static BasicSerializableVisualizer::ExportFileChooser chooser;
    return chooser;
}
}  // namespace

void BasicSerializableVisualizer::setExportFileChooser(ExportFileChooser chooser) {
    exportFileChooser() = std::move(chooser);
}

void BasicSerializableVisualizer::exportSvg(const QString& path) {
    ImageFiles::saveSvg(*this, serializable_ ? serializable_->name() : QString(), path);
}

void BasicSerializableVisualizer::exportPng(const QString& path) { ImageFiles::saveWidgetPng(*this, path); }

QMenu* BasicSerializableVisualizer::createContextMenu() {
    auto* menu = new QMenu(this);
    QAction* svg = menu->addAction(tr("Export as SVG..."), this, [this] { askAndExport(QStringLiteral("svg")); });
    svg->setObjectName(QStringLiteral("exportSvg"));
    QAction* png = menu->addAction(tr("Export as PNG..."), this, [this] { askAndExport(QStringLiteral("png")); });
    png->setObjectName(QStringLiteral("exportPng"));
    return menu;
}

void BasicSerializableVisualizer::askAndExport(const QString& format) {
    QString path;
    if (exportFileChooser()) {
        path = exportFileChooser()(format);
    } else {
        const QString filter = format == QLatin1String("png") ? tr("PNG images (*.png)") : tr("SVG files (*.svg)");
        path = QFileDialog::getSaveFileName(this, tr("Export figure"), QString(), filter);
        if (!path.isEmpty() && QFileInfo(path).suffix().isEmpty()) path += QLatin1Char('.') + format;
    }
    if (path.isEmpty()) return;
    try {
        if (format == QLatin1String("png"))
            exportPng(path);
        else
            exportSvg(path);
    } catch (const FWError& e) {
        QMessageBox::critical(this, tr("Cannot export"), QString::fromStdString(e.what()));
    }
}

QString BasicSerializableVisualizer::errorText(const FWError& error) const {
    return context_ ? context_->errorText(error) : QString::fromStdString(error.what());
}

void BasicSerializableVisualizer::contextMenuEvent(QContextMenuEvent* event) {
    std::unique_ptr<QMenu> menu(createContextMenu());
    menu->exec(event->globalPos());
}
