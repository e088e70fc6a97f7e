#include "gui/app/ImageFiles.h"

#include "framework/FWError.h"
#include "storage/AtomicFile.h"

#include <QBuffer>
#include <QFileInfo>
#include <QImage>
#include <QPageSize>
#include <QPainter>
#include <QPdfWriter>
#include <QPixmap>
#include <QSvgGenerator>
#include <QWidget>

namespace {
void writeAll(const QString& path, const QByteArray& bytes) {
    writeFileAtomically(path.toStdString(), std::string_view(bytes.constData(), static_cast<std::size_t>(bytes.size())));
}

[[noreturn]] void cannot(const QString& path, const char* what) {
    throw FWError::inFile(path.toStdString(), -1, what);
}

QByteArray svgBytes(const QSize& size, const QString& title, const ImageFiles::Painting& paint, const QString& path) {
    QByteArray bytes;
    QBuffer buffer(&bytes);
    buffer.open(QIODevice::WriteOnly);
    QSvgGenerator generator;
    generator.setOutputDevice(&buffer);
    generator.setSize(size);
    generator.setViewBox(QRect(QPoint(0, 0), size));
    generator.setTitle(title);
    generator.setDescription(QStringLiteral("Exported from FGControl"));
    QPainter painter;
    if (!painter.begin(&generator)) cannot(path, "cannot render the figure as SVG");
    paint(painter);
    if (!painter.end()) cannot(path, "cannot render the figure as SVG");
    return bytes;
}

QByteArray pngBytes(const QSize& size, const ImageFiles::Painting& paint, const QString& path) {
    QImage image(size, QImage::Format_ARGB32_Premultiplied);
    if (image.isNull()) cannot(path, "the image is too large to render");
    image.fill(Qt::white);
    QPainter painter(&image);
    painter.setRenderHint(QPainter::Antialiasing);
    paint(painter);
    painter.end();
    QByteArray bytes;
    QBuffer buffer(&bytes);
    buffer.open(QIODevice::WriteOnly);
    if (!image.save(&buffer, "PNG")) cannot(path, "cannot encode the image as PNG");
    return bytes;
}

QByteArray pdfBytes(const QSize& size, const QString& title, const ImageFiles::Painting& paint, const QString& path) {
    QByteArray bytes;
    QBuffer buffer(&bytes);
    buffer.open(QIODevice::WriteOnly);
    {
        QPdfWriter writer(&buffer);
        writer.setTitle(title);
        writer.setCreator(QStringLiteral("FGControl"));
        writer.setResolution(72);  // one point per unit of the drawing
        writer.setPageSize(QPageSize(QSizeF(size), QPageSize::Point, QString(), QPageSize::ExactMatch));
        writer.setPageMargins(QMarginsF(0, 0, 0, 0));
        QPainter painter;
        if (!painter.begin(&writer)) cannot(path, "cannot render the figure as PDF");
        painter.setRenderHint(QPainter::Antialiasing);
        paint(painter);
        if (!painter.end()) cannot(path, "cannot render the figure as PDF");
    }
    return bytes;
}
}  // namespace

namespace ImageFiles {

void savePng(const QPixmap& pixmap, const QString& path) {
    QByteArray bytes;
    QBuffer buffer(&bytes);
    buffer.open(QIODevice::WriteOnly);
    if (pixmap.isNull() || !pixmap.save(&buffer, "PNG")) cannot(path, "cannot encode the image as PNG");
    writeAll(path, bytes);
}

void saveSvg(QWidget& widget, const QString& title, const QString& path) {
    writeAll(path, svgBytes(widget.size(), title, [&widget](QPainter& p) { widget.render(&p); }, path));
}

void saveWidgetPng(QWidget& widget, const QString& path) {
    writeAll(path, pngBytes(widget.size(), [&widget](QPainter& p) { widget.render(&p); }, path));
}

void saveDrawing(const QSize& size, const QString& title, const Painting& paint, const QString& path) {
    if (size.isEmpty()) cannot(path, "there is nothing to draw");
    const QString suffix = QFileInfo(path).suffix().toLower();
    if (suffix == QLatin1String("svg"))
        writeAll(path, svgBytes(size, title, paint, path));
    else if (suffix == QLatin1String("png"))
        writeAll(path, pngBytes(size, paint, path));
    else if (suffix == QLatin1String("pdf"))
        writeAll(path, pdfBytes(size, title, paint, path));
    else
        throw FWError::inFile(path.toStdString(), -1,
                              "unknown image format '." + QFileInfo(path).suffix().toStdString() +
                                  "' (expected .svg, .png or .pdf)");
}

QString drawingFilter() {
    return QStringLiteral("SVG images (*.svg);;PNG images (*.png);;PDF documents (*.pdf)");
}

}  // namespace ImageFiles
