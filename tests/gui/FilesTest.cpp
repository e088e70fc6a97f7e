// Save, reopen and compare; the layout comes back; a load error keeps the setup.
#include "GuiTestSupport.h"

#include "datasources/DataModel.h"
#include "datasources/TraceCsv.h"
#include "factorgraph/FactorGraph.h"
#include "factorgraph/FactorNode.h"
#include "factorgraph/VariableNode.h"
#include "framework/FWSetupFile.h"
#include "gui/views/BasicSerializableVisualizer.h"
#include "gui/app/EditorContext.h"
#include "gui/app/MainWindow.h"
#include "gui/app/ScreenshotScript.h"
#include "gui/canvas/FactorGraphScene.h"
#include "gui/canvas/MessageDisplayItem.h"
#include "gui/commands/FactorContentsCommand.h"
#include "support/SmallTmpfs.h"

#include <QApplication>
#include <QFile>
#include <QFileInfo>
#include <QLineEdit>
#include <QFileDialog>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QPushButton>
#include <QRegularExpression>
#include <QSettings>
#include <QStandardPaths>
#include <QSignalSpy>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTimer>
#include <QUndoStack>
#include <QtTest>

#include <memory>

class FilesTest : public QObject {
    Q_OBJECT
private slots:
    void saveAndReopenGivesTheSameSetupAndLayout();
    void loadErrorIsReportedAndTheCurrentSetupStays();
    void openingADataFileLoadsDataIntoTheCurrentSetup();
    void titleShowsNameAndModifiedMarker();
    void aMissingDataFileAsksAndOpensTheXmlAloneOnRequest();
    void saveAndExportsOnAFullDiskKeepThePreviousFiles();
    void messageDisplaysStayWithTheirGraphAcrossSwitchesAndSaves();
    void tracesAreImportedAndExportedThroughTheFileMenu();
    void openingADataFileFromTheFileMenuMarksTheSetupModified();
    void screenshotRunsLeaveTheRecentFilesAlone();
};

namespace {
QByteArray withoutGui(QByteArray xml) {
    return QString::fromUtf8(xml).remove(QRegularExpression(QStringLiteral("<gui>.*</gui>"),
                                                            QRegularExpression::DotMatchesEverythingOption)).toUtf8();
}
QByteArray readFile(const QString& path) {
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}
// Every save draws a new revision; the rest of the XML is deterministic.
QByteArray withoutRevision(QByteArray xml) {
    return QString::fromUtf8(xml).remove(QRegularExpression(QStringLiteral(" dataRevision=\"[^\"]*\""))).toUtf8();
}
// Answers the next file dialog with `path`: typed into its file name field, then Open.
void answerFileDialogWith(const QString& path) {
    auto* poll = new QTimer;
    QObject::connect(poll, &QTimer::timeout, poll, [poll, path] {
        auto* dialog = qobject_cast<QFileDialog*>(QApplication::activeModalWidget());
        if (!dialog) return;
        poll->stop();
        poll->deleteLater();
        auto* name = dialog->findChild<QLineEdit*>(QStringLiteral("fileNameEdit"));
        QVERIFY(name);
        name->setText(path);
        QTest::keyClick(name, Qt::Key_Return);
    });
    poll->start(20);
}
QAction* fileMenuAction(MainWindow& window, const QString& text) {
    for (QAction* a : window.findChildren<QAction*>())
        if (a->text() == text) return a;
    return nullptr;
}
}  // namespace

void FilesTest::saveAndReopenGivesTheSameSetupAndLayout() {
    QTemporaryDir dir;
    const QString first = dir.filePath(QStringLiteral("first.xml"));
    const QString second = dir.filePath(QStringLiteral("second.xml"));
    qint64 factorId = 0, variableId = 0;
    std::vector<double> table;
    {
        MainWindow window;
        GuiTest::prepare(window);
        QVERIFY(window.openFileAndWait(GuiTest::example(QStringLiteral("default.xml"))));
        FactorGraph* g = window.context()->canvasGraph();
        FactorNode* f = g->factors().back();
        factorId = f->id();
        variableId = f->variables().front()->id();
        QVERIFY(window.context()->push(new FactorContentsCommand(window.context(), factorId, QStringLiteral("random"),
                                                                 [](FactorNode* n) { n->fillRandom(11); })));
        table = f->table();
        QVERIFY(window.openVisualizer(f, QStringLiteral("contents")));
        QVERIFY(window.canvas()->addMessageDisplay(factorId, variableId, InferenceResults::Direction::VariableToFactor,
                                                   QPointF(300, 300)));
        QVERIFY(window.isWindowModified());
        QVERIFY(window.saveTo(first));
        QVERIFY(!window.isWindowModified());
        QVERIFY(QFile::exists(FWSetupFile::dataPathFor(first)));
    }
    MainWindow window;
    GuiTest::prepare(window);
    QVERIFY2(window.openFileAndWait(first), qPrintable(window.lastError()));
    auto* f = dynamic_cast<FactorNode*>(window.context()->findById(factorId));
    QVERIFY(f);
    QCOMPARE(f->table(), table);
    // The visualizer and the message display came back.
    QCOMPARE(window.visualizers().size(), 1);
    QCOMPARE(window.visualizers().first()->kind(), QStringLiteral("contents"));
    QCOMPARE(window.visualizers().first()->getConnectedSerializable(), static_cast<FWSerializable*>(f));
    QCOMPARE(window.canvas()->messageDisplays().size(), 1);
    QCOMPARE(window.canvas()->messageDisplays().first()->variableId(), variableId);
    // Saving again gives the same objects and data.
    QVERIFY(window.saveTo(second));
    QCOMPARE(withoutRevision(withoutGui(readFile(second))), withoutRevision(withoutGui(readFile(first))));
    // The .data files differ only in the revision each save writes.
    const QByteArray firstData = readFile(FWSetupFile::dataPathFor(first));
    const QByteArray secondData = readFile(FWSetupFile::dataPathFor(second));
    QCOMPARE(secondData.size(), firstData.size());
    QVERIFY(FWSetupFile::open(second).dataRead == FWSetupFile::dataPathFor(second));
}

void FilesTest::loadErrorIsReportedAndTheCurrentSetupStays() {
    QTemporaryDir dir;
    const QString bad = dir.filePath(QStringLiteral("bad.xml"));
    {
        QFile f(bad);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("<?xml version=\"1.0\"?>\n<fgcontrol-setup formatVersion=\"1\" rootId=\"1\">\n"
                " <object type=\"NoSuchClass\" name=\"x\" id=\"5\"/>\n</fgcontrol-setup>\n");
    }
    MainWindow window;
    GuiTest::prepare(window);
    QVERIFY(window.openFileAndWait(GuiTest::example(QStringLiteral("default.xml"))));
    FWRoot* root = window.context()->root();
    const QByteArray before = FWSetupFile::toXml(*root);
    QVERIFY(!window.openFileAndWait(bad));
    QVERIFY2(window.lastError().contains(QStringLiteral("NoSuchClass")), qPrintable(window.lastError()));
    QVERIFY(window.lastError().contains(QStringLiteral("bad.xml:3")));
    QCOMPARE(window.context()->root(), root);
    QCOMPARE(FWSetupFile::toXml(*root), before);
    QVERIFY(!window.openFileAndWait(dir.filePath(QStringLiteral("missing.xml"))));
    QCOMPARE(window.context()->root(), root);
}

void FilesTest::openingADataFileLoadsDataIntoTheCurrentSetup() {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("setup.xml"));
    MainWindow window;
    GuiTest::prepare(window);
    QVERIFY(window.openFileAndWait(GuiTest::example(QStringLiteral("default.xml"))));
    FactorNode* f = window.context()->canvasGraph()->factors().back();
    const std::vector<double> saved = f->table();
    QVERIFY(window.saveTo(path));
    f->fillUniform();
    QVERIFY(f->table() != saved);
    QVERIFY2(window.openFileAndWait(FWSetupFile::dataPathFor(path)), qPrintable(window.lastError()));
    QCOMPARE(window.context()->canvasGraph()->factors().back(), f);  // same objects, new data
    QCOMPARE(f->table(), saved);
    // A damaged .data file is refused and changes nothing.
    QFile damaged(dir.filePath(QStringLiteral("damaged.data")));
    QVERIFY(damaged.open(QIODevice::WriteOnly));
    damaged.write("not a data file");
    damaged.close();
    f->fillUniform();
    QVERIFY(!window.openFileAndWait(damaged.fileName()));
    QCOMPARE(f->table(), std::vector<double>(f->tableSize(), 1.0));
}

void FilesTest::titleShowsNameAndModifiedMarker() {
    MainWindow window;
    GuiTest::prepare(window);
    QVERIFY(window.windowTitle().contains(QStringLiteral("untitled")));
    QVERIFY(!window.isWindowModified());
    window.canvas()->createNode(QStringLiteral("VariableNode"), QPointF(0, 0));
    QVERIFY(window.isWindowModified());
    window.context()->undoStack()->undo();
    QVERIFY(!window.isWindowModified());
    QVERIFY(window.openFileAndWait(GuiTest::example(QStringLiteral("default.xml"))));
    QVERIFY(window.windowTitle().startsWith(QStringLiteral("default")));
}

void FilesTest::aMissingDataFileAsksAndOpensTheXmlAloneOnRequest() {
    QTemporaryDir dir;
    MainWindow window;
    GuiTest::prepare(window);
    const QString path = dir.filePath(QStringLiteral("lonely.xml"));
    QVERIFY(window.openFileAndWait(GuiTest::example(QStringLiteral("default.xml"))));
    QVERIFY(window.saveTo(path));
    QVERIFY(QFile::remove(FWSetupFile::dataPathFor(path)));
    FWRoot* before = window.context()->root();

    // The user opens the XML: the editor refuses to load uniform tables
    // silently and asks instead.
    QVERIFY(!window.openFileAndWait(path));
    QVERIFY2(window.lastError().contains(QStringLiteral("lonely.data")), qPrintable(window.lastError()));
    QCOMPARE(window.context()->root(), before);
    QMessageBox* question = nullptr;
    QTRY_VERIFY((question = window.findChild<QMessageBox*>(QStringLiteral("missingDataQuestion"))) != nullptr);
    auto* withoutData = question->findChild<QPushButton*>(QStringLiteral("openWithoutData"));
    QVERIFY(withoutData);
    QSignalSpy opened(&window, &MainWindow::openFinished);
    QTest::mouseClick(withoutData, Qt::LeftButton);
    QTRY_COMPARE(opened.count(), 1);
    QCOMPARE(opened.first().first().toBool(), true);
    QVERIFY(window.context()->root() != before);
    auto* status = window.statusBar();
    QVERIFY2(status->currentMessage().contains(QStringLiteral("without data")), qPrintable(status->currentMessage()));
}

void FilesTest::saveAndExportsOnAFullDiskKeepThePreviousFiles() {
    SmallTmpfs disk(1 << 20);
    if (!disk.mounted()) QSKIP(disk.whyNot().c_str());
    MainWindow window;
    GuiTest::prepare(window);
    QVERIFY(window.openFileAndWait(GuiTest::example(QStringLiteral("default.xml"))));
    const QString xml = disk.filePath(QStringLiteral("s.xml")), svg = disk.filePath(QStringLiteral("f.svg"));
    QVERIFY(window.saveTo(xml));
    FactorNode* f = window.context()->canvasGraph()->factors().front();
    QVERIFY(window.openVisualizer(f, QStringLiteral("contents")));
    BasicSerializableVisualizer* view = window.visualizers().first();
    view->exportSvg(svg);
    const QByteArray xmlBefore = readFile(xml), dataBefore = readFile(FWSetupFile::dataPathFor(xml)),
                     svgBefore = readFile(svg);
    QVERIFY(!svgBefore.isEmpty());
    disk.fill();

    // An edit, then Save: refused with "disk full", the files as they were.
    QVERIFY(window.context()->push(FactorContentsCommand::setTable(window.context(), f->id(), QStringLiteral("halves"),
                                                                   std::vector<double>(f->tableSize(), 0.5))));
    QVERIFY(!window.saveTo(xml));
    QVERIFY2(window.lastError().contains(QStringLiteral("disk full")), qPrintable(window.lastError()));
    QVERIFY(window.isWindowModified());
    QCOMPARE(readFile(xml), xmlBefore);
    QCOMPARE(readFile(FWSetupFile::dataPathFor(xml)), dataBefore);
    try {
        view->exportSvg(svg);
        QFAIL("the SVG export reported success on a full disk");
    } catch (const FWError& e) {
        QVERIFY2(QString::fromStdString(e.what()).contains(QStringLiteral("disk full")), e.what());
    }
    QCOMPARE(readFile(svg), svgBefore);
    try {
        window.screenshot(disk.filePath(QStringLiteral("shot.png")));
        QFAIL("the screenshot reported success on a full disk");
    } catch (const FWError& e) {
        QVERIFY2(QString::fromStdString(e.what()).contains(QStringLiteral("disk full")), e.what());
    }
    QVERIFY(!QFile::exists(disk.filePath(QStringLiteral("shot.png"))));
}

void FilesTest::messageDisplaysStayWithTheirGraphAcrossSwitchesAndSaves() {
    QTemporaryDir dir;
    const QString file = dir.filePath(QStringLiteral("two-graphs.xml"));
    qint64 firstId = 0, secondId = 0, factorId = 0, variableId = 0;
    {
        MainWindow window;
        GuiTest::prepare(window);
        QVERIFY(window.openFileAndWait(GuiTest::example(QStringLiteral("default.xml"))));
        EditorContext* context = window.context();
        FactorGraph* first = context->canvasGraph();
        QVERIFY(first);
        firstId = first->id();
        auto* second = new FactorGraph(QStringLiteral("second"), context->root());
        VariableNode* v = second->addVariable(QStringLiteral("v"), 2);
        second->addFactor(QStringLiteral("f"), {v});
        secondId = second->id();
        FactorNode* f = first->factors().back();
        factorId = f->id();
        variableId = f->variables().front()->id();
        QVERIFY(window.canvas()->addMessageDisplay(factorId, variableId, InferenceResults::Direction::FactorToVariable,
                                                   QPointF(250, 150)));
        // Another graph and back: the display is back where it was.
        context->setCanvasGraph(second);
        QCOMPARE(window.canvas()->messageDisplays().size(), 0);
        context->setCanvasGraph(first);
        QCOMPARE(window.canvas()->messageDisplays().size(), 1);
        QCOMPARE(window.canvas()->messageDisplays().first()->factorId(), factorId);
        QCOMPARE(window.canvas()->messageDisplays().first()->pos(), QPointF(250, 150));
        // Saved while the other graph is shown, it is saved all the same.
        context->setCanvasGraph(second);
        QVERIFY(window.saveTo(file));
    }
    MainWindow window;
    GuiTest::prepare(window);
    QVERIFY2(window.openFileAndWait(file), qPrintable(window.lastError()));
    EditorContext* context = window.context();
    QCOMPARE(context->canvasGraph()->id(), secondId);
    QCOMPARE(window.canvas()->messageDisplays().size(), 0);
    context->setCanvasGraph(dynamic_cast<FactorGraph*>(context->findById(firstId)));
    QCOMPARE(window.canvas()->messageDisplays().size(), 1);
    QCOMPARE(window.canvas()->messageDisplays().first()->variableId(), variableId);
    QCOMPARE(window.canvas()->messageDisplays().first()->pos(), QPointF(250, 150));
}

void FilesTest::tracesAreImportedAndExportedThroughTheFileMenu() {
    QTemporaryDir dir;
    MainWindow window;
    GuiTest::prepare(window);
    QVERIFY(window.openFileAndWait(GuiTest::example(QStringLiteral("pendulum-d.xml"))));
    EditorContext* context = window.context();
    auto* model = GuiTest::findFirst<DataModel>(context->root());
    QVERIFY(model);
    QCOMPARE(model->recordedSteps(), 0);
    context->select(model);
    auto* importAction = window.findChild<QAction*>(QStringLiteral("importTraceCsv"));
    auto* exportAction = window.findChild<QAction*>(QStringLiteral("exportTraceCsv"));
    QVERIFY(importAction && exportAction);
    QMenu* fileMenu = window.menuBar()->actions().front()->menu();
    QVERIFY(fileMenu && fileMenu->actions().contains(importAction) && fileMenu->actions().contains(exportAction));
    MainWindow::TraceFileChoice choice;
    bool askedAboutTheModel = true;
    window.setTraceFileChooser([&](bool, const DataModel& asked) {
        askedAboutTheModel = askedAboutTheModel && &asked == model;
        return choice;
    });
    auto write = [&](const QString& name, const QByteArray& text) {
        QFile f(dir.filePath(name));
        QVERIFY(f.open(QIODevice::WriteOnly));
        QCOMPARE(f.write(text), qint64(text.size()));
    };

    // A good file: one undo step, the setup is modified.
    write(QStringLiteral("good.csv"), "angle,speed,motor\n10,20,0.5\n30,-40,-1\n");
    choice.path = dir.filePath(QStringLiteral("good.csv"));
    QVERIFY(context->undoStack()->isClean());
    importAction->trigger();
    QCOMPARE(model->trace(), (std::vector<double>{10, 20, 0.5, 30, -40, -1}));
    QVERIFY(!context->undoStack()->isClean());
    QVERIFY(window.isWindowModified());
    QCOMPARE(context->undoStack()->count(), 1);
    context->undo();
    QCOMPARE(model->recordedSteps(), 0);
    context->redo();
    QCOMPARE(model->trace(), (std::vector<double>{10, 20, 0.5, 30, -40, -1}));

    // A bad file: the one-line message in the error dialog, nothing changes.
    write(QStringLiteral("bad.csv"), "angle,speed,motor\n10,20,0.5\n10,abc,0\n");
    choice.path = dir.filePath(QStringLiteral("bad.csv"));
    importAction->trigger();
    QCOMPARE(window.lastError(), choice.path + QStringLiteral(":3:4: 'abc' is not a number (column 'speed')"));
    QCOMPARE(model->trace(), (std::vector<double>{10, 20, 0.5, 30, -40, -1}));
    QCOMPARE(context->undoStack()->count(), 1);

    // Out of range (S covers +-350 deg/s): refused, or clamped when the box is ticked.
    write(QStringLiteral("fast.csv"), "angle,speed,motor\n10,500,0.5\n");
    choice.path = dir.filePath(QStringLiteral("fast.csv"));
    importAction->trigger();
    QVERIFY2(window.lastError().contains(QStringLiteral("fast.csv:2:4: speed = 500 lies outside the range [-350, 350]")),
             qPrintable(window.lastError()));
    QCOMPARE(model->recordedSteps(), 2);
    choice.clamp = true;
    importAction->trigger();
    QCOMPARE(model->trace(), (std::vector<double>{10, 350, 0.5}));
    QVERIFY2(window.statusBar()->currentMessage().contains(QStringLiteral("clamped 1 value(s)")),
             qPrintable(window.statusBar()->currentMessage()));
    QCOMPARE(context->undoStack()->count(), 2);

    // Export writes what the model holds, in the shared format.
    choice.path = dir.filePath(QStringLiteral("out.csv"));
    exportAction->trigger();
    QCOMPARE(readFile(choice.path), TraceCsv::format(*model));
    QCOMPARE(readFile(choice.path), QByteArray("angle,speed,motor\n10,350,0.5\n"));
    QVERIFY(askedAboutTheModel);
}

void FilesTest::openingADataFileFromTheFileMenuMarksTheSetupModified() {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("setup.xml"));
    MainWindow window;
    GuiTest::prepare(window);
    QVERIFY(window.openFileAndWait(GuiTest::example(QStringLiteral("default.xml"))));
    QVERIFY(window.saveTo(path));
    QVERIFY(!window.isWindowModified());
    QAction* open = fileMenuAction(window, QStringLiteral("&Open..."));
    QVERIFY(open);
    // A damaged .data file changes nothing, so the setup stays unmodified.
    QFile damaged(dir.filePath(QStringLiteral("damaged.data")));
    QVERIFY(damaged.open(QIODevice::WriteOnly));
    damaged.write("not a data file");
    damaged.close();
    answerFileDialogWith(damaged.fileName());
    open->trigger();
    QVERIFY(!window.lastError().isEmpty());
    QVERIFY(!window.isWindowModified());
    // The setup's own .data read into it: no longer what the file holds as
    // far as the editor can tell, so modified until saved.
    answerFileDialogWith(FWSetupFile::dataPathFor(path));
    open->trigger();
    QVERIFY(window.statusBar()->currentMessage().startsWith(QStringLiteral("Loaded data from")));
    QVERIFY(window.isWindowModified());
    QVERIFY(window.saveTo(path));
    QVERIFY(!window.isWindowModified());
}

void FilesTest::screenshotRunsLeaveTheRecentFilesAlone() {
    // The user's settings in a temporary place for this test.
    QTemporaryDir settingsDir, dir;
    QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, settingsDir.path());
    const QStringList earlier = {QStringLiteral("/somewhere/earlier.xml")};
    QSettings().setValue(QStringLiteral("recentFiles"), earlier);
    const QString setup = QFileInfo(GuiTest::example(QStringLiteral("default.xml"))).absoluteFilePath();
    {
        MainWindow window;
        ScreenshotScript script;
        script.output = dir.filePath(QStringLiteral("shot.png"));
        script.setup = setup;
        QCOMPARE(script.run(window), 0);
        QVERIFY(QFile::exists(script.output));
    }
    QCOMPARE(QSettings().value(QStringLiteral("recentFiles")).toStringList(), earlier);
    {
        // A user's window does remember what it opened, in File -> Open recent.
        MainWindow window;
        window.show();
        QVERIFY(window.openFileAndWait(setup));
        QCOMPARE(QSettings().value(QStringLiteral("recentFiles")).toStringList(), QStringList({setup}) + earlier);
        QMenu* recent = nullptr;
        for (QMenu* m : window.findChildren<QMenu*>())
            if (m->title() == QStringLiteral("Open &recent")) recent = m;
        QVERIFY(recent);
        QCOMPARE(recent->actions().size(), 2);
        QCOMPARE(recent->actions().first()->text(), setup);
    }
    QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope,
                       QStandardPaths::writableLocation(QStandardPaths::GenericConfigLocation));
}

std::unique_ptr<QObject> makeFilesTest() { return std::make_unique<FilesTest>(); }

#include "FilesTest.moc"
