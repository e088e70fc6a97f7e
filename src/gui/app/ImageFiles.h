#pragma once

#include <QSize>
#include <QString>

#include <functional>

class QPainter;
class QPixmap;
class QWidget;

// Exports the editor writes (PNG screenshots, SVG, PNG and PDF figures),
// rendered in memory and then written through AtomicFile: a full disk or a
// kill never leaves a truncated image in place of the previous one. All
// throw FWError naming the file.
namespace ImageFiles {

void savePng(const QPixmap& pixmap, const QString& path);
// `widget` rendered as vector graphics; `title` goes into the SVG's <title>.
void saveSvg(QWidget& widget, const QString& title, const QString& path);
// `widget` as a PNG image of its size, on white.
void saveWidgetPng(QWidget& widget, const QString& path);

// A drawing of `size` units as SVG, PNG or PDF, by the suffix of `path`
// (.svg, .png, .pdf, any case; anything else is refused). `paint` draws
// into QRect(QPoint(0, 0), size) of the painter it is given: a PNG has one
// pixel per unit, an SVG one unit per user unit, a PDF page one point per
// unit. `title` is the SVG's <title> and the PDF's title.
using Painting = std::function<void(QPainter& painter)>;
void saveDrawing(const QSize& size, const QString& title, const Painting& paint, const QString& path);
// The suffixes saveDrawing accepts, as a file dialog filter.
QString drawingFilter();

}  // namespace ImageFiles
