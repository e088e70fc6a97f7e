// File -> Export canvas as SVG, PNG and PDF (the screen or the whole
// graph), and a visualizer's right-click PNG export next to its SVG one.
#include "GuiTestSupport.h"

#include "factorgraph/FactorGraph.h"
#include "factorgraph/FactorNode.h"
#include "gui/app/EditorContext.h"
#include "gui/app/MainWindow.h"
#include "gui/app/ZoomableView.h"
#include "gui/views/BasicSerializableVisualizer.h"

#include <QDomDocument>
#include <QFile>
#include <QImage>
#include <QMenu>
#include <QMenuBar>
#include <QTemporaryDir>
#include <QtTest>

#include <memory>

class CanvasExportTest : public QObject {
    Q_OBJECT
private slots:
    void theCanvasIsExportedAsSvgPngAndPdf();
    void anUnwritableExportShowsOneLineAndWritesNothing();
    void aVisualizerIsExportedAsPng();
};

namespace {
QByteArray readFile(const QString& path) {
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}
const QByteArray pngMagic("\x89PNG\r\n\x1a\n", 8);
}  // namespace

void CanvasExportTest::theCanvasIsExportedAsSvgPngAndPdf() {
    QTemporaryDir dir;
    MainWindow window;
    GuiTest::prepare(window);
    QVERIFY(window.openFileAndWait(GuiTest::example(QStringLiteral("grid-4x4.xml"))));
    auto* exportAction = window.findChild<QAction*>(QStringLiteral("exportCanvas"));
    QVERIFY(exportAction);
    QVERIFY(window.menuBar()->actions().front()->menu()->actions().contains(exportAction));
    MainWindow::CanvasExportChoice choice;
    window.setCanvasExportChooser([&] { return choice; });
    // Zoomed in so far that the screen shows a part of the graph only.
    window.canvasView()->zoomToFit();
    window.canvasView()->zoomBy(4);
    auto exportAs = [&](const QString& name, MainWindow::CanvasExtent extent) {
        choice.path = dir.filePath(name);
        choice.extent = extent;
        exportAction->trigger();
        return readFile(choice.path);
    };

    const QByteArray screenPng = exportAs(QStringLiteral("screen.png"), MainWindow::CanvasExtent::Screen);
    const QByteArray wholePng = exportAs(QStringLiteral("whole.PNG"), MainWindow::CanvasExtent::WholeGraph);
    QVERIFY2(window.lastError().isEmpty(), qPrintable(window.lastError()));
    QVERIFY(screenPng.startsWith(pngMagic));
    QVERIFY(wholePng.startsWith(pngMagic));
    const QImage screen = QImage::fromData(screenPng, "PNG"), whole = QImage::fromData(wholePng, "PNG");
    QCOMPARE(screen.size(), window.canvasView()->viewport()->size());
    QVERIFY2(whole.width() > screen.width() && whole.height() > screen.height(),
             qPrintable(QStringLiteral("whole %1x%2, screen %3x%4")
                            .arg(whole.width()).arg(whole.height()).arg(screen.width()).arg(screen.height())));
    // Not a blank page: the nodes are drawn.
    int dark = 0;
    for (int y = 0; y < whole.height(); y += 4)
        for (int x = 0; x < whole.width(); x += 4) dark += qGray(whole.pixel(x, y)) < 128 ? 1 : 0;
    QVERIFY(dark > 0);

    const QByteArray svg = exportAs(QStringLiteral("whole.svg"), MainWindow::CanvasExtent::WholeGraph);
    QDomDocument document;
    QString problem;
    QVERIFY2(document.setContent(svg, &problem), qPrintable(problem));
    QCOMPARE(document.documentElement().tagName(), QStringLiteral("svg"));
    QVERIFY(svg.contains("<title>grid 4x4</title>"));

    const QByteArray screenPdf = exportAs(QStringLiteral("screen.pdf"), MainWindow::CanvasExtent::Screen);
    const QByteArray wholePdf = exportAs(QStringLiteral("whole.pdf"), MainWindow::CanvasExtent::WholeGraph);
    QVERIFY(screenPdf.startsWith("%PDF-"));
    QVERIFY(wholePdf.startsWith("%PDF-"));
    QVERIFY(wholePdf.trimmed().endsWith("%%EOF"));
    QVERIFY2(window.lastError().isEmpty(), qPrintable(window.lastError()));
}

void CanvasExportTest::anUnwritableExportShowsOneLineAndWritesNothing() {
    QTemporaryDir dir;
    MainWindow window;
    GuiTest::prepare(window);
    QVERIFY(window.openFileAndWait(GuiTest::example(QStringLiteral("default.xml"))));
    MainWindow::CanvasExportChoice choice;
    window.setCanvasExportChooser([&] { return choice; });
    auto* exportAction = window.findChild<QAction*>(QStringLiteral("exportCanvas"));
    for (const QString& name : {QStringLiteral("missing/canvas.png"), QStringLiteral("canvas.gif")}) {
        choice.path = dir.filePath(name);
        exportAction->trigger();
        QVERIFY2(window.lastError().startsWith(choice.path), qPrintable(window.lastError()));
        QVERIFY(!window.lastError().contains(QLatin1Char('\n')));
        QVERIFY(!QFile::exists(choice.path));
    }
}

void CanvasExportTest::aVisualizerIsExportedAsPng() {
    QTemporaryDir dir;
    MainWindow window;
    GuiTest::prepare(window);
    QVERIFY(window.openFileAndWait(GuiTest::example(QStringLiteral("default.xml"))));
    FactorNode* factor = window.context()->canvasGraph()->factors().front();
    QVERIFY(window.openVisualizer(factor, QStringLiteral("contents")));
    BasicSerializableVisualizer* view = window.visualizers().first();
    QApplication::processEvents();
    QString asked;
    BasicSerializableVisualizer::setExportFileChooser([&](const QString& format) {
        asked = format;
        return dir.filePath(QStringLiteral("figure.") + format);
    });
    std::unique_ptr<QMenu> menu(view->createContextMenu());
    auto* png = menu->findChild<QAction*>(QStringLiteral("exportPng"));
    auto* svg = menu->findChild<QAction*>(QStringLiteral("exportSvg"));
    QVERIFY(png && svg);
    QVERIFY(menu->actions().contains(png) && menu->actions().contains(svg));
    png->trigger();
    svg->trigger();
    BasicSerializableVisualizer::setExportFileChooser({});
    QCOMPARE(asked, QStringLiteral("svg"));
    const QByteArray bytes = readFile(dir.filePath(QStringLiteral("figure.png")));
    QVERIFY(bytes.startsWith(pngMagic));
    QCOMPARE(QImage::fromData(bytes, "PNG").size(), view->size());
    QDomDocument document;
    QVERIFY(document.setContent(readFile(dir.filePath(QStringLiteral("figure.svg")))));
    QCOMPARE(document.documentElement().tagName(), QStringLiteral("svg"));
}

std::unique_ptr<QObject> makeCanvasExportTest() { return std::make_unique<CanvasExportTest>(); }

#include "CanvasExportTest.moc"
