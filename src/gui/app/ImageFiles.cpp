#include "gui/app/ImageFiles.h"

#include "framework/FWError.h"
#include "storage/AtomicFile.h"

#include <QBuffer>
#include <QPainter>
#include <QPixmap>
#include <QSvgGenerator>
#include <QWidget>

namespace {
void writeAll(const QString& path, const QByteArray& bytes) {
    writeFileAtomically(path.toStdString(), std::string_view(bytes.constData(), static_cast<std::size_t>(bytes.size())));
}
}  // namespace

namespace ImageFiles {

void savePng(const QPixmap& pixmap, const QString& path) {
    QByteArray bytes;
    QBuffer buffer(&bytes);
    buffer.open(QIODevice::WriteOnly);
    if (pixmap.isNull() || !pixmap.save(&buffer, "PNG"))
        throw FWError::inFile(path.toStdString(), -1, "cannot encode the image as PNG");
    writeAll(path, bytes);
}

void saveSvg(QWidget& widget, const QString& title, const QString& path) {
    QByteArray bytes;
    QBuffer buffer(&bytes);
    buffer.open(QIODevice::WriteOnly);
    QSvgGenerator generator;
    generator.setOutputDevice(&buffer);
    generator.setSize(widget.size());
    generator.setViewBox(widget.rect());
    generator.setTitle(title);
    generator.setDescription(QStringLiteral("Exported from FGControl"));
    QPainter painter;
    if (!painter.begin(&generator)) throw FWError::inFile(path.toStdString(), -1, "cannot render the figure as SVG");
    widget.render(&painter);
    if (!painter.end()) throw FWError::inFile(path.toStdString(), -1, "cannot render the figure as SVG");
    writeAll(path, bytes);
}

}  // namespace ImageFiles
