#include "gui/views/BasicSerializableVisualizer.h"

#include "framework/FWError.h"
#include "framework/FWSerializable.h"
#include "gui/app/ChangeCoalescer.h"
#include "gui/app/ImageFiles.h"

#include <QContextMenuEvent>
#include <QFileDialog>
#include <QMenu>
#include <QMessageBox>
#include <QPainter>
#include <QVBoxLayout>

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

void BasicSerializableVisualizer::exportSvg(const QString& path) {
    ImageFiles::saveSvg(*this, serializable_ ? serializable_->name() : QString(), path);
}

void BasicSerializableVisualizer::contextMenuEvent(QContextMenuEvent* event) {
    QMenu menu(this);
    QAction* exportAction = menu.addAction(tr("Export as SVG..."));
    if (menu.exec(event->globalPos()) != exportAction) return;
    const QString path = QFileDialog::getSaveFileName(this, tr("Export figure"), QString(), tr("SVG files (*.svg)"));
    if (path.isEmpty()) return;
    try {
        exportSvg(path);
    } catch (const FWError& e) {
        QMessageBox::critical(this, tr("Cannot export"), QString::fromStdString(e.what()));
    }
}
