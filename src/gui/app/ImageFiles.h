#pragma once

#include <QString>

class QPixmap;
class QWidget;

// Exports the editor writes (PNG screenshots, SVG figures), rendered in memory
// and then written through AtomicFile: a full disk or a kill never leaves a
// truncated image in place of the previous one. Both throw FWError naming the
// file.
namespace ImageFiles {

void savePng(const QPixmap& pixmap, const QString& path);
// `widget` rendered as vector graphics; `title` goes into the SVG's <title>.
void saveSvg(QWidget& widget, const QString& title, const QString& path);

}  // namespace ImageFiles
