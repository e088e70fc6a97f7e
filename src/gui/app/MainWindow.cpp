#include "gui/app/MainWindow.h"

#include "datasources/DataModel.h"
#include "datasources/DataVariable.h"
#include "datasources/TraceCsv.h"
#include "factorgraph/FactorGraph.h"
#include "framework/FWError.h"
#include "framework/FWSetupFile.h"
#include "gui/views/BasicSerializableVisualizer.h"
#include "gui/configuration/ConfigurationScene.h"
#include "gui/app/EditorContext.h"
#include "gui/app/ImageFiles.h"
#include "gui/app/ModelFiles.h"
#include "gui/jobs/InferenceResults.h"
#include "gui/jobs/InferenceRunner.h"
#include "gui/properties/PropertiesWindow.h"
#include "gui/commands/AutoLayoutCommand.h"
#include "gui/commands/CreateTrainersCommand.h"
#include "gui/commands/DeleteNodesCommand.h"
#include "gui/commands/ImportModelCommand.h"
#include "gui/commands/ImportTraceCommand.h"
#include "gui/dialogs/CreateTrainersDialog.h"
#include "gui/dialogs/SerializableDialog.h"
#include "gui/dialogs/TraceImportDialog.h"
#include "gui/views/ViewRegistry.h"
#include "gui/app/ZoomableView.h"
#include "gui/canvas/CanvasRegistry.h"
#include "gui/canvas/FactorGraphScene.h"
#include "gui/canvas/GraphLayout.h"
#include "gui/canvas/NodeClipboard.h"
#include "factorgraph/FactorNode.h"
#include "factorgraph/Node.h"
#include "trainers/AbstractTrainer.h"
#include "trainers/GraphTrainer.h"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QClipboard>
#include <QCloseEvent>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QInputDialog>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QPainter>
#include <QProgressBar>
#include <QPushButton>
#include <QSettings>
#include <QScreen>
#include <QStyle>
#include <QStatusBar>
#include <QToolBar>
#include <QUndoStack>
#include <QtConcurrent/QtConcurrentRun>

#include <algorithm>
#include <functional>
#include <set>

namespace {
const char layoutGeometry[] = "window/geometry";
const char layoutState[] = "window/state";
const char layoutVisualizers[] = "window/visualizers";
const char layoutConfiguration[] = "configuration/positions";
const char layoutCanvasGraph[] = "canvas/graph";
const char layoutMessages[] = "canvas/messageDisplays";
const char layoutZoom[] = "canvas/zoom";
constexpr int maxRecentFiles = 8;

QIcon icon(const char* name) { return QIcon(QStringLiteral(":/icons/%1.svg").arg(QLatin1String(name))); }
}  // namespace

MainWindow::MainWindow(QWidget* parent)
    : QMainWindow(parent), context_(new EditorContext(this)), runner_(new InferenceRunner(context_, this)) {
    canvas_ = new FactorGraphScene(context_, this);
    canvasView_ = new ZoomableView(canvas_, this);
    setCentralWidget(canvasView_);
    createDocks();
    createActions();

    jobLabel_ = new QLabel(this);
    jobProgress_ = new QProgressBar(this);
    jobProgress_->setRange(0, 0);  // how many sweeps BP needs is not known: a busy indicator
    jobProgress_->setMaximumWidth(160);
    jobCancel_ = new QPushButton(tr("Cancel"), this);
    statusBar()->addPermanentWidget(jobLabel_);
    statusBar()->addPermanentWidget(jobProgress_);
    statusBar()->addPermanentWidget(jobCancel_);
    setJobRunning(false, QString());
    connect(jobCancel_, &QPushButton::clicked, this, [this] {
        if (runner_->isRunning()) runner_->cancel();
        if (loader_.isRunning()) {
            loadCancelled_ = true;
            setJobRunning(false, QString());
            setStatus(tr("Loading cancelled; the current setup stays"));
        }
    });

    connect(context_, &EditorContext::statusMessage, this, &MainWindow::setStatus);
    connect(context_, &EditorContext::dialogRequested, this, &MainWindow::openDialog);
    connect(context_, &EditorContext::visualizerRequested, this,
            [this](FWSerializable* o, const QString& kind) { openVisualizer(o, kind); });
    connect(context_, &EditorContext::childrenRequested, this, &MainWindow::showChildren);
    connect(context_, &EditorContext::inferenceRequested, runner_, &InferenceRunner::start);
    connect(context_->undoStack(), &QUndoStack::cleanChanged, this, &MainWindow::updateTitle);
    connect(runner_, &InferenceRunner::started, this, [this](const QString& name) {
        inferenceGraphName_ = name;
        setJobRunning(true, tr("Inference on '%1'...").arg(name));
    });
    connect(runner_, &InferenceRunner::progress, this, [this](int iterations, double maxDiff) {
        jobLabel_->setText(tr("Inference on '%1': sweep %2, largest change %3")
                               .arg(inferenceGraphName_)
                               .arg(iterations)
                               .arg(maxDiff, 0, 'g', 3));
    });
    connect(runner_, &InferenceRunner::finished, this, [this](bool ok, const QString& message) {
        setJobRunning(false, QString());
        setStatus(message);
        if (!ok && !message.contains(QLatin1String("cancelled"))) lastError_ = message;
    });
    connect(&loader_, &QFutureWatcherBase::finished, this, [this] {
        const LoadOutcome outcome = loader_.result();
        std::unique_ptr<FWRoot> root(outcome.root);
        if (loadCancelled_) return;
        setJobRunning(false, QString());
        if (!root) {
            if (outcome.dataMissing)
                askToOpenWithoutData(loadingPath_, outcome.error);
            else
                showError(tr("Cannot open %1").arg(QFileInfo(loadingPath_).fileName()), outcome.error);
            emit openFinished(false);
            return;
        }
        installLoadedRoot(std::move(root), loadingPath_, outcome.dataRead, outcome.skippedBlocks);
        emit openFinished(true);
    });

    resize(defaultWidth, defaultHeight);
    newSetup();
}

MainWindow::~MainWindow() {
    if (loader_.isRunning()) {
        loader_.waitForFinished();
        delete loader_.result().root;
    }
    runner_->waitForFinished();
    // Views observe model objects: close them while the tree still exists.
    for (const QPointer<QDockWidget>& d : visualizerDocks_) delete d.data();
    for (const QPointer<QDockWidget>& d : childInspectors_) delete d.data();
}

void MainWindow::createDocks() {
    configuration_ = new ConfigurationScene(context_, 0, this);
    configurationView_ = new ZoomableView(configuration_, this);
    configurationDock_ = new QDockWidget(tr("Configuration"), this);
    configurationDock_->setObjectName(QStringLiteral("configuration"));
    configurationDock_->setWidget(configurationView_);
    addDockWidget(Qt::LeftDockWidgetArea, configurationDock_);

    properties_ = new PropertiesWindow(context_, true, this);
    propertiesDock_ = new QDockWidget(tr("Properties"), this);
    propertiesDock_->setObjectName(QStringLiteral("properties"));
    propertiesDock_->setWidget(properties_);
    addDockWidget(Qt::LeftDockWidgetArea, propertiesDock_);
    resizeDocks({configurationDock_}, {380}, Qt::Horizontal);
}

void MainWindow::createActions() {
    QMenu* file = menuBar()->addMenu(tr("&File"));
    QToolBar* tools = addToolBar(tr("Main"));
    tools->setObjectName(QStringLiteral("mainToolBar"));
    tools->setIconSize(QSize(22, 22));

    QAction* newAction = file->addAction(icon("new"), tr("&New"), this, [this] {
        if (maybeSave()) newSetup();
    });
    newAction->setShortcut(QKeySequence::New);
    QAction* openAction = file->addAction(icon("open"), tr("&Open..."), this, &MainWindow::open);
    openAction->setShortcut(QKeySequence::Open);
    file->addAction(tr("Open &without data..."), this, [this] {
        if (!maybeSave()) return;
        const QString path = QFileDialog::getOpenFileName(this, tr("Open a setup's XML alone"),
                                                          QFileInfo(path_).path(), tr("Setups (*.xml)"));
        if (!path.isEmpty()) openFile(path, FWSetupFile::DataUse::Ignore);
    });
    recentMenu_ = file->addMenu(tr("Open &recent"));
    QAction* saveAction = file->addAction(icon("save"), tr("&Save"), this, &MainWindow::save);
    saveAction->setShortcut(QKeySequence::Save);
    QAction* saveAsAction = file->addAction(icon("save-as"), tr("Save &as..."), this, &MainWindow::saveAs);
    saveAsAction->setShortcut(QKeySequence::SaveAs);
    file->addSeparator();
    QAction* importTrace = file->addAction(tr("&Import trace (CSV)..."), this, &MainWindow::askAndImportTrace);
    importTrace->setObjectName(QStringLiteral("importTraceCsv"));
    importTrace->setToolTip(tr("Replace the selected data model's recorded trace by a CSV file's"));
    QAction* exportTrace = file->addAction(tr("&Export trace (CSV)..."), this, &MainWindow::askAndExportTrace);
    exportTrace->setObjectName(QStringLiteral("exportTraceCsv"));
    exportTrace->setToolTip(tr("Write the selected data model's recorded trace as a CSV file"));
    file->addSeparator();
    QAction* importModel = file->addAction(tr("Import &model (.fg, .uai)..."), this, &MainWindow::askAndImportModel);
    importModel->setObjectName(QStringLiteral("importModel"));
    importModel->setToolTip(tr("Add a factor graph read from a libDAI .fg or UAI .uai file to the setup"));
    QAction* exportModel = file->addAction(tr("Export m&odel (.fg, .uai)..."), this, &MainWindow::askAndExportModel);
    exportModel->setObjectName(QStringLiteral("exportModel"));
    exportModel->setToolTip(tr("Write the factor graph on the canvas as a libDAI .fg or UAI .uai file"));
    QAction* exportCanvas = file->addAction(tr("Export &canvas (SVG, PNG, PDF)..."), this, &MainWindow::askAndExportCanvas);
    exportCanvas->setObjectName(QStringLiteral("exportCanvas"));
    exportCanvas->setToolTip(tr("Save what the canvas shows, or the whole graph, as an image"));
    file->addSeparator();
    file->addAction(tr("&Quit"), this, &QWidget::close)->setShortcut(QKeySequence::Quit);
    tools->addAction(newAction);
    tools->addAction(openAction);
    tools->addAction(saveAction);
    tools->addAction(saveAsAction);
    tools->addSeparator();

    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    QUndoStack* stack = context_->undoStack();
    // Own actions rather than QUndoStack::createUndoAction: undo and redo
    // follow the busy rule (EditorContext::undo).
    undoAction_ = edit->addAction(icon("undo"), tr("&Undo"), this, [this] { context_->undo(); });
    undoAction_->setShortcut(QKeySequence::Undo);
    redoAction_ = edit->addAction(icon("redo"), tr("&Redo"), this, [this] { context_->redo(); });
    redoAction_->setShortcut(QKeySequence::Redo);
    auto updateUndo = [this, stack] {
        undoAction_->setEnabled(stack->canUndo());
        redoAction_->setEnabled(stack->canRedo());
        undoAction_->setText(stack->canUndo() ? tr("&Undo %1").arg(stack->undoText()) : tr("&Undo"));
        redoAction_->setText(stack->canRedo() ? tr("&Redo %1").arg(stack->redoText()) : tr("&Redo"));
    };
    connect(stack, &QUndoStack::indexChanged, this, updateUndo);
    connect(stack, &QUndoStack::cleanChanged, this, updateUndo);
    updateUndo();
    QAction* deleteAction = edit->addAction(icon("delete"), tr("&Delete"), this, [this] {
        if (configurationView_->hasFocus())
            configuration_->deleteSelection();
        else
            canvas_->deleteSelection();
    });
    deleteAction->setShortcut(QKeySequence::Delete);
    deleteAction->setShortcutContext(Qt::WidgetWithChildrenShortcut);
    canvasView_->addAction(deleteAction);
    configurationView_->addAction(deleteAction);
    // Canvas nodes only, so the shortcuts act on the canvas and leave Ctrl+C
    // in text fields of the docks alone.
    cutAction_ = edit->addAction(tr("Cu&t nodes"), this, [this] { cutNodes(); });
    cutAction_->setObjectName(QStringLiteral("cutNodes"));
    cutAction_->setShortcut(QKeySequence::Cut);
    copyAction_ = edit->addAction(tr("&Copy nodes"), this, [this] { copyNodes(); });
    copyAction_->setObjectName(QStringLiteral("copyNodes"));
    copyAction_->setShortcut(QKeySequence::Copy);
    pasteAction_ = edit->addAction(tr("&Paste nodes"), this, [this] { pasteNodes(); });
    pasteAction_->setObjectName(QStringLiteral("pasteNodes"));
    pasteAction_->setShortcut(QKeySequence::Paste);
    for (QAction* a : {cutAction_, copyAction_, pasteAction_}) {
        a->setShortcutContext(Qt::WidgetWithChildrenShortcut);
        canvasView_->addAction(a);
    }
    cutAction_->setToolTip(tr("Move the selected nodes to the clipboard, with their tables and connections"));
    copyAction_->setToolTip(tr("Copy the selected nodes, with their tables and the connections among them"));
    pasteAction_->setToolTip(tr("Add the nodes on the clipboard to the graph on the canvas"));
    edit->addSeparator();
    createTrainersAction_ = edit->addAction(tr("Create &trainers for the selected factors..."), this,
                                            [this] { askToCreateTrainers(canvas_->selectedFactorIds()); });
    createTrainersAction_->setObjectName(QStringLiteral("createTrainers"));
    createTrainersAction_->setToolTip(tr("One trainer (EM, counting, gradient ascent, ...) per selected factor, in one step"));
    connect(canvas_, &FactorGraphScene::trainersRequested, this, &MainWindow::askToCreateTrainers);
    connect(canvas_, &QGraphicsScene::selectionChanged, this, &MainWindow::updateClipboardActions);
    connect(context_, &EditorContext::canvasGraphChanged, this, &MainWindow::updateClipboardActions);
    connect(context_, &EditorContext::setupReplaced, this, &MainWindow::updateClipboardActions);
    connect(context_, &EditorContext::modelEdited, this, &MainWindow::updateClipboardActions);
    connect(QApplication::clipboard(), &QClipboard::dataChanged, this, &MainWindow::updateClipboardActions);
    updateClipboardActions();
    edit->addSeparator();
    QAction* layoutAction = edit->addAction(tr("Auto &layout"), this, [this] { autoLayout(); });
    layoutAction->setObjectName(QStringLiteral("autoLayout"));
    layoutAction->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_L));
    layoutAction->setToolTip(tr("Place every node of the graph with Graphviz (dot for trees, neato or sfdp otherwise)"));

    QMenu* view = menuBar()->addMenu(tr("&Canvas"));
    modes_ = new QActionGroup(this);
    // The modes: select, one "add" mode per node type of the palette
    // (CanvasRegistry), connect. An action's data says which mode it is:
    // "select", "connect" or the node type name.
    auto addMode = [this, view, tools](const QIcon& modeIcon, const QString& text, const QString& tooltip,
                                       const QString& key, const QString& which, std::function<void()> enter) {
        QAction* a = view->addAction(modeIcon, text);
        a->setCheckable(true);
        if (!tooltip.isEmpty()) a->setToolTip(tooltip);
        if (!key.isEmpty()) a->setShortcut(QKeySequence(key));
        a->setShortcutContext(Qt::WidgetWithChildrenShortcut);
        canvasView_->addAction(a);
        a->setData(which);
        modes_->addAction(a);
        tools->addAction(a);
        connect(a, &QAction::triggered, this, std::move(enter));
        return a;
    };
    addMode(icon("hand"), tr("Select and move"), QString(), QStringLiteral("S"), QStringLiteral("select"),
            [this] { canvas_->setMode(FactorGraphScene::Mode::Select); })
        ->setChecked(true);
    for (const CanvasRegistry::PaletteEntry& e : CanvasRegistry::instance().palette()) {
        const QString type = e.type;
        addMode(CanvasRegistry::instance().iconFor(e), e.label.isEmpty() ? tr("Add %1").arg(type) : e.label, e.tooltip,
                e.shortcut, type, [this, type] { canvas_->setAddMode(type); });
    }
    addMode(icon("connect"), tr("Connect nodes"), QString(), QStringLiteral("C"), QStringLiteral("connect"),
            [this] { canvas_->setMode(FactorGraphScene::Mode::Connect); });
    connect(canvas_, &FactorGraphScene::modeChanged, this,
            [this](FactorGraphScene::Mode mode, const QString& nodeType) {
                const QString which = mode == FactorGraphScene::Mode::Select    ? QStringLiteral("select")
                                      : mode == FactorGraphScene::Mode::Connect ? QStringLiteral("connect")
                                                                                : nodeType;
                for (QAction* a : modes_->actions()) a->setChecked(a->data().toString() == which);
            });
    tools->addSeparator();
    view->addSeparator();
    QAction* zoomIn = view->addAction(icon("zoom-in"), tr("Zoom in"), this, [this] { canvasView_->zoomBy(1.25); });
    zoomIn->setShortcut(QKeySequence::ZoomIn);
    QAction* zoomOut = view->addAction(icon("zoom-out"), tr("Zoom out"), this, [this] { canvasView_->zoomBy(0.8); });
    zoomOut->setShortcut(QKeySequence::ZoomOut);
    QAction* zoomFit = view->addAction(icon("zoom-fit"), tr("Zoom to fit"), this, [this] { canvasView_->zoomToFit(); });
    zoomFit->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_0));
    tools->addAction(zoomIn);
    tools->addAction(zoomOut);
    tools->addAction(zoomFit);
    QAction* beliefs = view->addAction(tr("Show beliefs on variables"));
    beliefs->setCheckable(true);
    beliefs->setChecked(true);
    connect(beliefs, &QAction::toggled, canvas_, &FactorGraphScene::setShowBeliefs);
    tools->addSeparator();

    QMenu* inference = menuBar()->addMenu(tr("&Inference"));
    QAction* run = inference->addAction(icon("run-inference"), tr("&Run inference"), this, &MainWindow::runInference);
    run->setShortcut(QKeySequence(Qt::Key_F5));
    tools->addAction(run);
    tools->addAction(undoAction_);
    tools->addAction(redoAction_);

    QMenu* windows = menuBar()->addMenu(tr("&Window"));
    windows->addAction(configurationDock_->toggleViewAction());
    windows->addAction(propertiesDock_->toggleViewAction());
    windows->addAction(icon("visualizer"), tr("Create visualizer for the selection"), this, [this] {
        if (context_->selected()) openVisualizer(context_->selected());
    });
    updateRecentMenu();
}

void MainWindow::updateClipboardActions() {
    if (!copyAction_) return;
    const bool nodesSelected = !canvas_->selectedNodeIds().empty();
    copyAction_->setEnabled(nodesSelected);
    createTrainersAction_->setEnabled(!canvas_->selectedFactorIds().empty());
    cutAction_->setEnabled(nodesSelected);
    // Text may be a fragment too (sent by mail, say); paste checks it.
    const QMimeData* data = QApplication::clipboard()->mimeData();
    pasteAction_->setEnabled(context_->canvasGraph() && data &&
                             (data->hasFormat(NodeClipboard::mimeType()) || data->hasText()));
}

bool MainWindow::copyNodes() {
    FactorGraph* graph = context_->canvasGraph();
    const std::vector<qint64> ids = canvas_->selectedNodeIds();
    if (!graph || ids.empty()) {
        setStatus(tr("Select the nodes to copy on the canvas first"));
        return false;
    }
    QByteArray fragment;
    try {
        fragment = NodeClipboard::write(*graph, ids);
    } catch (const FWError& e) {
        lastError_ = tr("Cannot copy: %1").arg(QString::fromStdString(e.what()));
        setStatus(lastError_);
        return false;
    }
    QApplication::clipboard()->setMimeData(NodeClipboard::mimeDataFor(fragment));
    setStatus(tr("Copied %n node(s)", nullptr, static_cast<int>(ids.size())));
    return true;
}

bool MainWindow::cutNodes() {
    FactorGraph* graph = context_->canvasGraph();
    const std::vector<qint64> ids = canvas_->selectedNodeIds();
    if (!graph || ids.empty()) {
        setStatus(tr("Select the nodes to cut on the canvas first"));
        return false;
    }
    if (context_->refuseIfBusy(graph, tr("cut"))) {
        lastError_ = context_->lastRefusal();
        return false;
    }
    if (!copyNodes()) return false;
    if (!canvas_->deleteNodes(ids, {}, {}, tr("Cut %n node(s)", nullptr, static_cast<int>(ids.size())))) {
        lastError_ = context_->lastRefusal();
        return false;
    }
    setStatus(tr("Cut %n node(s)", nullptr, static_cast<int>(ids.size())));
    return true;
}

bool MainWindow::pasteNodes() {
    const QByteArray fragment = NodeClipboard::fragmentOf(QApplication::clipboard()->mimeData());
    std::vector<qint64> ids;
    try {
        const QPointF centre = canvasView_->mapToScene(canvasView_->viewport()->rect().center());
        ids = canvas_->pasteFragment(fragment, centre);
    } catch (const FWError& e) {
        lastError_ = tr("Cannot paste: %1").arg(QString::fromStdString(e.what()));
        setStatus(lastError_);
        return false;
    }
    if (ids.empty()) {
        lastError_ = context_->lastRefusal();
        return false;
    }
    setStatus(tr("Pasted %n node(s)", nullptr, static_cast<int>(ids.size())));
    return true;
}

void MainWindow::askToCreateTrainers(const std::vector<qint64>& factorIds) {
    FactorGraph* graph = context_->canvasGraph();
    if (!graph || factorIds.empty()) {
        setStatus(tr("Select the factors to train on the canvas first"));
        return;
    }
    auto* dialog = new CreateTrainersDialog(context_->root(), graph, factorIds, this);
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    dialog->setWindowModality(Qt::WindowModal);
    connect(dialog, &QDialog::accepted, this, [this, dialog] {
        createTrainers(dialog->factorIds(), dialog->trainerType(), dialog->graphTrainerId(),
                       dialog->newGraphTrainerName());
    });
    dialog->open();
}

bool MainWindow::createTrainers(const std::vector<qint64>& factorIds, const QString& type, qint64 graphTrainerId,
                                const QString& newGraphTrainerName) {
    const QString title = tr("Cannot create trainers");
    FactorGraph* graph = context_->canvasGraph();
    if (!graph) {
        showError(title, tr("There is no factor graph on the canvas"));
        return false;
    }
    QSet<QString> taken;
    std::set<qint64> trained;  // factors the graph trainer already trains
    if (graphTrainerId) {
        auto* graphTrainer = dynamic_cast<GraphTrainer*>(context_->findById(graphTrainerId));
        if (!graphTrainer) {
            showError(title, tr("The graph trainer no longer exists"));
            return false;
        }
        for (FWSerializable* child : graphTrainer->children()) taken.insert(child->name());
        for (AbstractTrainer* t : graphTrainer->trainers())
            if (t->factor()) trained.insert(t->factor()->id());
    }
    std::vector<CreateTrainersCommand::Trainer> trainers;
    QStringList skipped;
    for (qint64 id : factorIds) {
        auto* factor = dynamic_cast<FactorNode*>(context_->findById(id));
        if (!factor || factor->graph() != graph) continue;
        if (trained.count(id)) {
            skipped << factor->name();
            continue;
        }
        QString name = tr("%1 trainer").arg(factor->name());
        for (int i = 2; taken.contains(name); ++i) name = tr("%1 trainer %2").arg(factor->name()).arg(i);
        taken.insert(name);
        trainers.push_back({id, name});
    }
    if (trainers.empty()) {
        showError(title, skipped.isEmpty() ? tr("No factor of the canvas graph was chosen")
                                           : tr("Every chosen factor already has a trainer there"));
        return false;
    }
    const int count = static_cast<int>(trainers.size());
    auto* command = new CreateTrainersCommand(context_, graph->id(), graphTrainerId, newGraphTrainerName, type,
                                              std::move(trainers));
    if (!context_->push(command)) {
        showError(title, context_->lastRefusal());
        return false;
    }
    const FWSerializable* graphTrainer = context_->findById(command->graphTrainerId());
    QString done = tr("Created %n %1(s) under '%2'", nullptr, count).arg(type, graphTrainer ? graphTrainer->name() : QString());
    if (!skipped.isEmpty()) done += tr("; already trained there: %1").arg(skipped.join(QStringLiteral(", ")));
    setStatus(done);
    return true;
}

void MainWindow::setStatus(const QString& message) { statusBar()->showMessage(message, 15000); }

void MainWindow::showError(const QString& title, const QString& message) {
    lastError_ = message;
    setStatus(title + QStringLiteral(": ") + message);
    if (interactive_) QMessageBox::critical(this, title, message);
}

void MainWindow::setJobRunning(bool running, const QString& what) {
    jobLabel_->setText(what);
    jobLabel_->setVisible(running);
    jobProgress_->setVisible(running);
    jobCancel_->setVisible(running);
}

void MainWindow::updateTitle() {
    const QString name = path_.isEmpty() ? tr("untitled") : QFileInfo(path_).completeBaseName();
    setWindowModified(!context_->undoStack()->isClean());
    setWindowTitle(QStringLiteral("%1[*] \u2014 FGControl").arg(name));
}

void MainWindow::updateRecentMenu() {
    recentMenu_->clear();
    const QStringList files = QSettings().value(QStringLiteral("recentFiles")).toStringList();
    for (const QString& f : files) recentMenu_->addAction(f, this, [this, f] {
            if (maybeSave()) openFile(f);
        });
    recentMenu_->setEnabled(!files.isEmpty());
}

void MainWindow::addRecentFile(const QString& path) {
    // The list is the user's: runs without one (--screenshot, tests) leave it alone.
    if (!interactive_) return;
    QSettings settings;
    QStringList files = settings.value(QStringLiteral("recentFiles")).toStringList();
    const QString absolute = QFileInfo(path).absoluteFilePath();
    files.removeAll(absolute);
    files.prepend(absolute);
    while (files.size() > maxRecentFiles) files.removeLast();
    settings.setValue(QStringLiteral("recentFiles"), files);
    updateRecentMenu();
}

bool MainWindow::maybeSave() {
    if (context_->undoStack()->isClean() || !interactive_) return true;
    const auto answer = QMessageBox::warning(this, tr("Unsaved changes"),
                                             tr("The setup has unsaved changes. Save them first?"),
                                             QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel);
    if (answer == QMessageBox::Cancel) return false;
    if (answer == QMessageBox::Save) {
        save();
        return context_->undoStack()->isClean();
    }
    return true;
}

void MainWindow::closeEvent(QCloseEvent* event) {
    if (maybeSave())
        event->accept();
    else
        event->ignore();
}

void MainWindow::newSetup() {
    for (const QPointer<QDockWidget>& d : visualizerDocks_) delete d.data();
    visualizerDocks_.clear();
    auto root = std::make_unique<FWRoot>();
    // A new user starts with an empty graph to draw in.
    new FactorGraph(QStringLiteral("graph"), root.get());
    path_.clear();
    context_->replaceRoot(std::move(root));
    context_->undoStack()->setClean();
    configurationView_->centerOn(configuration_->itemsBoundingRect().center());
    canvasView_->centerOn(0, 0);
    updateTitle();
}

void MainWindow::open() {
    if (!maybeSave()) return;
    const QString path = QFileDialog::getOpenFileName(this, tr("Open setup or data"), QFileInfo(path_).path(),
                                                      tr("Setups, data and models (*.xml *.data *.fg *.uai);;Setups (*.xml);;"
                                                         "Data (*.data);;Models (*.fg *.uai)"));
    if (!path.isEmpty()) openFile(path);
}

void MainWindow::askToOpenWithoutData(const QString& path, const QString& message) {
    lastError_ = message;
    setStatus(tr("Cannot open %1: %2").arg(QFileInfo(path).fileName(), message));
    // Window-modal and non-blocking, so that a test can answer it as a user would.
    auto* box = new QMessageBox(QMessageBox::Warning, tr("Cannot open %1").arg(QFileInfo(path).fileName()),
                                tr("%1\n\nOpen the XML alone? Its factor tables are then uniform and its recorded "
                                   "data empty; saving writes a new .data file.")
                                    .arg(message),
                                QMessageBox::Cancel, this);
    box->setObjectName(QStringLiteral("missingDataQuestion"));
    box->setAttribute(Qt::WA_DeleteOnClose);
    QPushButton* withoutData = box->addButton(tr("Open Without Data"), QMessageBox::AcceptRole);
    withoutData->setObjectName(QStringLiteral("openWithoutData"));
    connect(withoutData, &QPushButton::clicked, this, [this, path] { openFile(path, FWSetupFile::DataUse::Ignore); });
    box->setWindowModality(Qt::WindowModal);
    box->open();
}

void MainWindow::openFile(const QString& path, FWSetupFile::DataUse use) {
    if (ModelFiles::isModelFile(path)) {
        openModel(path);
        return;
    }
    if (path.endsWith(QLatin1String(".data"), Qt::CaseInsensitive)) {
        // Non-structural data into the current setup (§2.3.1): all or nothing.
        if (context_->canvasGraph() && context_->refuseIfBusy(context_->canvasGraph(), tr("load data"))) {
            emit openFinished(false);
            return;
        }
        try {
            QStringList skipped;
            FWSetupFile::loadData(*context_->root(), path, &skipped);
            context_->root()->forEachDescendant([](FWSerializable* o) { o->contentsChanged(); });
            // Data loaded from disk is not an undoable edit; the old undo
            // steps would restore tables over it, so they go. The setup now
            // differs from its file, though: it stays modified until saved.
            context_->undoStack()->clear();
            context_->undoStack()->resetClean();
            context_->results()->clearAll();
            setStatus(skipped.isEmpty() ? tr("Loaded data from %1").arg(path)
                                        : tr("Loaded data from %1 (%2 blocks for unknown objects skipped)")
                                              .arg(path)
                                              .arg(skipped.size()));
            emit openFinished(true);
        } catch (const FWError& e) {
            // The objects named are those of the current setup.
            showError(tr("Cannot load %1").arg(QFileInfo(path).fileName()), context_->errorText(e));
            emit openFinished(false);
        }
        return;
    }
    if (loader_.isRunning()) {
        setStatus(tr("A file is being loaded already"));
        return;
    }
    loadingPath_ = path;
    loadCancelled_ = false;
    setJobRunning(true, tr("Loading %1...").arg(QFileInfo(path).fileName()));
    // FWSetupFile::open builds a new tree aside; the current setup is not
    // touched until it succeeded.
    loader_.setFuture(QtConcurrent::run([path, use]() {
        LoadOutcome outcome;
        try {
            FWSetupFile::OpenedSetup opened = FWSetupFile::open(path, use);
            outcome.dataRead = opened.dataRead;
            outcome.skippedBlocks = opened.skippedBlocks.size();
            outcome.root = opened.root.release();
        } catch (const FWSetupFile::MissingDataError& e) {
            outcome.error = QString::fromStdString(e.what());
            outcome.dataMissing = true;
        } catch (const FWError& e) {
            outcome.error = QString::fromStdString(e.what());
        } catch (const std::exception& e) {
            outcome.error = QString::fromLocal8Bit(e.what());
        }
        return outcome;
    }));
}

bool MainWindow::openFileAndWait(const QString& path, FWSetupFile::DataUse use) {
    bool result = false;
    QMetaObject::Connection c = connect(this, &MainWindow::openFinished, this, [&result](bool ok) { result = ok; });
    lastError_.clear();
    openFile(path, use);
    if (loader_.isRunning() || loader_.isStarted()) {
        loader_.waitForFinished();
        QApplication::processEvents();  // delivers QFutureWatcher::finished
        QApplication::sendPostedEvents();
        QApplication::processEvents();
    }
    disconnect(c);
    return result;
}

void MainWindow::installLoadedRoot(std::unique_ptr<FWRoot> root, const QString& path, const QString& dataRead,
                                   int skippedBlocks) {
    for (const QPointer<QDockWidget>& d : visualizerDocks_) delete d.data();
    visualizerDocks_.clear();
    for (const QPointer<QDockWidget>& d : childInspectors_) delete d.data();
    childInspectors_.clear();
    path_ = path;
    context_->replaceRoot(std::move(root));
    context_->undoStack()->setClean();
    restoreLayout();
    addRecentFile(path);
    updateTitle();
    // Say what was really read: the XML alone is not the same setup.
    if (!dataRead.isEmpty() && skippedBlocks > 0)
        setStatus(tr("Opened %1 and %2 (%3 blocks for unknown objects skipped)")
                      .arg(path, dataRead)
                      .arg(skippedBlocks));
    else if (!dataRead.isEmpty())
        setStatus(tr("Opened %1 and %2").arg(path, dataRead));
    else
        setStatus(tr("Opened %1 without data (no .data file read)").arg(path));
}

void MainWindow::storeLayout() {
    QMap<QString, QString>& layout = context_->root()->guiLayout();
    layout[QLatin1String(layoutGeometry)] = QString::fromLatin1(saveGeometry().toBase64());
    layout[QLatin1String(layoutState)] = QString::fromLatin1(saveState().toBase64());
    QStringList open;
    for (BasicSerializableVisualizer* v : visualizers())
        if (v->getConnectedSerializable())
            open << QStringLiteral("%1:%2").arg(v->getConnectedSerializable()->id()).arg(v->kind());
    layout[QLatin1String(layoutVisualizers)] = open.join(QLatin1Char(';'));
    layout[QLatin1String(layoutConfiguration)] = configuration_->positionsLayout();
    layout[QLatin1String(layoutMessages)] = canvas_->messageDisplayLayout();
    layout[QLatin1String(layoutZoom)] = QString::number(canvasView_->zoom());
    layout[QLatin1String(layoutCanvasGraph)] =
        context_->canvasGraph() ? QString::number(context_->canvasGraph()->id()) : QString();
}

void MainWindow::restoreLayout() {
    const QMap<QString, QString> layout = context_->root()->guiLayout();
    if (auto* g = dynamic_cast<FactorGraph*>(context_->findById(layout.value(QLatin1String(layoutCanvasGraph)).toLongLong())))
        context_->setCanvasGraph(g);
    canvas_->sync();
    for (const QString& entry : layout.value(QLatin1String(layoutVisualizers)).split(QLatin1Char(';'), Qt::SkipEmptyParts)) {
        const QStringList parts = entry.split(QLatin1Char(':'));
        if (parts.size() != 2) continue;
        if (FWSerializable* o = context_->findById(parts[0].toLongLong())) openVisualizer(o, parts[1]);
    }
    if (layout.contains(QLatin1String(layoutGeometry)))
        restoreGeometry(QByteArray::fromBase64(layout.value(QLatin1String(layoutGeometry)).toLatin1()));
    if (layout.contains(QLatin1String(layoutState)))
        restoreState(QByteArray::fromBase64(layout.value(QLatin1String(layoutState)).toLatin1()));
    configuration_->restorePositions(layout.value(QLatin1String(layoutConfiguration)));
    canvas_->restoreMessageDisplays(layout.value(QLatin1String(layoutMessages)));
    // Every top-level object and the whole graph in view: the saved zoom
    // where it shows everything, else fitted.
    configurationView_->centerOn(configuration_->itemsBoundingRect().center());
    configurationView_->fitUnlessAllShown();
    const double zoom = layout.value(QLatin1String(layoutZoom)).toDouble();
    if (zoom > 0) {
        canvasView_->zoomBy(zoom / canvasView_->zoom());
        canvasView_->centerOn(canvas_->itemsBoundingRect().center());
        canvasView_->fitUnlessAllShown();
    } else {
        canvasView_->zoomToFit();
    }
}

bool MainWindow::saveTo(const QString& xmlPath) {
    const QString dataPath = FWSetupFile::dataPathFor(xmlPath);
    storeLayout();
    try {
        FWSetupFile::save(*context_->root(), xmlPath, dataPath);
    } catch (const FWError& e) {
        showError(tr("Cannot save"), QString::fromStdString(e.what()));
        return false;
    }
    path_ = xmlPath;
    context_->undoStack()->setClean();
    addRecentFile(xmlPath);
    updateTitle();
    setStatus(tr("Saved %1 and %2").arg(xmlPath, dataPath));
    return true;
}

void MainWindow::save() {
    if (path_.isEmpty())
        saveAs();
    else
        saveTo(path_);
}

void MainWindow::saveAs() {
    QString path = QFileDialog::getSaveFileName(this, tr("Save setup (writes NAME.xml and NAME.data)"), path_,
                                                tr("Setups (*.xml)"));
    if (path.isEmpty()) return;
    if (!path.endsWith(QLatin1String(".xml"), Qt::CaseInsensitive)) path += QLatin1String(".xml");
    saveTo(path);
}

DataModel* MainWindow::traceModel() const {
    FWSerializable* selected = context_->selected();
    if (auto* model = dynamic_cast<DataModel*>(selected)) return model;
    if (auto* variable = dynamic_cast<DataVariable*>(selected))
        if (variable->model()) return variable->model();
    const std::vector<FWSerializable*> models = context_->root()->findByType(QStringLiteral("DataModel"));
    return models.size() == 1 ? static_cast<DataModel*>(models.front()) : nullptr;
}

MainWindow::TraceFileChoice MainWindow::askForTraceFile(bool importing, const DataModel& model) {
    if (traceFileChooser_) return traceFileChooser_(importing, model);
    const QString directory = QFileInfo(path_).path();
    TraceFileChoice choice;
    if (importing) {
        TraceImportDialog dialog(model.name(), directory, this);
        if (dialog.exec() == QDialog::Accepted) {
            choice.path = dialog.path();
            choice.clamp = dialog.clamp();
        }
        return choice;
    }
    choice.path = QFileDialog::getSaveFileName(this, tr("Export the trace of '%1'").arg(model.name()), directory,
                                               tr("CSV files (*.csv)"));
    if (!choice.path.isEmpty() && QFileInfo(choice.path).suffix().isEmpty()) choice.path += QLatin1String(".csv");
    return choice;
}

void MainWindow::askAndImportTrace() {
    const DataModel* model = traceModel();
    if (!model) {
        showError(tr("Cannot import a trace"), tr("Select the data model to import into first"));
        return;
    }
    const TraceFileChoice choice = askForTraceFile(true, *model);
    if (!choice.path.isEmpty()) importTrace(choice.path, choice.clamp);
}

void MainWindow::askAndExportTrace() {
    const DataModel* model = traceModel();
    if (!model) {
        showError(tr("Cannot export a trace"), tr("Select the data model whose trace to export first"));
        return;
    }
    const TraceFileChoice choice = askForTraceFile(false, *model);
    if (!choice.path.isEmpty()) exportTrace(choice.path);
}

bool MainWindow::importTrace(const QString& csvPath, bool clamp) {
    DataModel* model = traceModel();
    const QString title = tr("Cannot import the trace");
    if (!model) {
        showError(title, tr("Select the data model to import into first"));
        return false;
    }
    TraceCsv::Imported imported;
    try {
        imported = TraceCsv::read(csvPath, *model, clamp);
    } catch (const FWError& e) {
        showError(title, context_->errorText(e));
        return false;
    }
    const int steps = imported.trace.steps();
    auto* command = new ImportTraceCommand(context_, tr("import trace into '%1'").arg(model->name()), model->id(),
                                           TraceCsv::current(*model), std::move(imported.trace));
    if (!context_->push(command)) {
        showError(title, context_->lastRefusal());
        return false;
    }
    QString done = tr("Imported %1 steps from %2 into '%3'").arg(steps).arg(csvPath, model->name());
    if (imported.clamped > 0)
        done += tr("; warning: %1").arg(QString::fromStdString(imported.clampWarning()));
    setStatus(done);
    return true;
}

bool MainWindow::exportTrace(const QString& csvPath) {
    const DataModel* model = traceModel();
    const QString title = tr("Cannot export the trace");
    if (!model) {
        showError(title, tr("Select the data model whose trace to export first"));
        return false;
    }
    try {
        TraceCsv::write(*model, csvPath);
    } catch (const FWError& e) {
        showError(title, context_->errorText(e));
        return false;
    }
    setStatus(tr("Wrote %1 steps of '%2' to %3").arg(model->recordedSteps()).arg(model->name(), csvPath));
    return true;
}

void MainWindow::openModel(const QString& path) {
    // Small enough to read on the GUI thread: the readers refuse tables
    // beyond FWMemoryLimits, and laying out needs the canvas items anyway.
    auto root = std::make_unique<FWRoot>();
    QString layoutNote;
    try {
        ModelFiles::buildLaidOut(ModelFiles::read(path), path, root.get(), &layoutNote);
    } catch (const FWError& e) {
        showError(tr("Cannot open %1").arg(QFileInfo(path).fileName()), QString::fromStdString(e.what()));
        emit openFinished(false);
        return;
    }
    for (const QPointer<QDockWidget>& d : visualizerDocks_) delete d.data();
    visualizerDocks_.clear();
    for (const QPointer<QDockWidget>& d : childInspectors_) delete d.data();
    childInspectors_.clear();
    // Not a setup: Save asks where to write the new setup's .xml.
    path_.clear();
    context_->replaceRoot(std::move(root));
    context_->undoStack()->setClean();
    growCanvasToFitGraph();
    canvasView_->zoomToFit();
    updateTitle();
    setStatus(tr("Opened the model %1 (%2); Save writes it as a setup").arg(path, layoutNote));
    emit openFinished(true);
}

bool MainWindow::importModel(const QString& path) {
    const QString title = tr("Cannot import %1").arg(QFileInfo(path).fileName());
    FWRoot aside;
    FactorGraph* graph = nullptr;
    QString layoutNote;
    try {
        graph = ModelFiles::buildLaidOut(ModelFiles::read(path), path, &aside, &layoutNote);
    } catch (const FWError& e) {
        showError(title, QString::fromStdString(e.what()));
        return false;
    }
    const int variables = static_cast<int>(graph->variables().size());
    const int factors = static_cast<int>(graph->factors().size());
    if (!context_->push(new ImportModelCommand(context_, graph, QFileInfo(path).fileName()))) {
        showError(title, context_->lastRefusal());
        return false;
    }
    growCanvasToFitGraph();
    canvasView_->zoomToFit();
    setStatus(tr("Imported %1: %2 variables, %3 factors, %4").arg(path).arg(variables).arg(factors).arg(layoutNote));
    return true;
}

bool MainWindow::exportModel(const QString& path) {
    const QString title = tr("Cannot export the model");
    FactorGraph* graph = context_->canvasGraph();
    if (!graph) {
        showError(title, tr("There is no factor graph on the canvas"));
        return false;
    }
    try {
        ModelFiles::write(graph->toDiscreteModel(), path);
    } catch (const FWError& e) {
        showError(title, QString::fromStdString(e.what()));
        return false;
    }
    setStatus(tr("Wrote '%1' to %2").arg(graph->name(), path));
    return true;
}

void MainWindow::askAndImportModel() {
    QString path;
    if (modelFileChooser_)
        path = modelFileChooser_(true);
    else
        path = QFileDialog::getOpenFileName(this, tr("Import a factor graph"), QFileInfo(path_).path(),
                                            tr("Models (*.fg *.uai);;libDAI (*.fg);;UAI (*.uai)"));
    if (!path.isEmpty()) importModel(path);
}

void MainWindow::askAndExportModel() {
    if (!context_->canvasGraph()) {
        showError(tr("Cannot export the model"), tr("There is no factor graph on the canvas"));
        return;
    }
    QString path;
    if (modelFileChooser_) {
        path = modelFileChooser_(false);
    } else {
        QString filter;
        path = QFileDialog::getSaveFileName(this, tr("Export '%1'").arg(context_->canvasGraph()->name()),
                                            QFileInfo(path_).path(), tr("libDAI (*.fg);;UAI (*.uai)"), &filter);
        if (!path.isEmpty() && QFileInfo(path).suffix().isEmpty())
            path += filter.contains(QLatin1String("uai")) ? QLatin1String(".uai") : QLatin1String(".fg");
    }
    if (!path.isEmpty()) exportModel(path);
}

bool MainWindow::autoLayout() {
    const QString title = tr("Cannot lay out the graph");
    FactorGraph* graph = context_->canvasGraph();
    if (!graph) {
        showError(title, tr("There is no factor graph on the canvas"));
        return false;
    }
    if (context_->refuseIfBusy(graph, tr("lay out the graph"))) {
        lastError_ = context_->lastRefusal();
        return false;
    }
    GraphLayout::Engine engine = GraphLayout::Engine::Dot;
    std::map<qint64, QPointF> positions;
    try {
        positions = GraphLayout::layOut(*graph, &engine);
    } catch (const FWError& e) {
        showError(title, QString::fromStdString(e.what()));
        return false;
    }
    std::map<qint64, MoveNodesCommand::Move> moves;
    for (const auto& [id, to] : positions)
        if (auto* node = dynamic_cast<Node*>(context_->findById(id))) moves[id] = {node->position(), to};
    if (moves.empty()) {
        setStatus(tr("The graph has no nodes to lay out"));
        return true;
    }
    const int count = static_cast<int>(moves.size());
    if (!context_->push(new AutoLayoutCommand(context_, std::move(moves), GraphLayout::engineName(engine)))) {
        showError(title, context_->lastRefusal());
        return false;
    }
    growCanvasToFitGraph();
    canvasView_->zoomToFit();
    setStatus(tr("Laid out %1 nodes with %2").arg(count).arg(GraphLayout::engineName(engine)));
    return true;
}

void MainWindow::growCanvasToFitGraph() {
    canvas_->sync();
    const QRectF needed = canvas_->itemsBoundingRect().adjusted(-400, -400, 400, 400);
    if (!canvas_->sceneRect().contains(needed)) canvas_->setSceneRect(canvas_->sceneRect() | needed);
}

bool MainWindow::exportCanvas(const QString& path, CanvasExtent extent) {
    const QString title = tr("Cannot export the canvas");
    QRectF source;
    QSize size;
    if (extent == CanvasExtent::Screen) {
        const QRect visible = canvasView_->viewport()->rect();
        source = canvasView_->mapToScene(visible).boundingRect();
        size = visible.size();
    } else {
        source = canvas_->itemsBoundingRect().adjusted(-20, -20, 20, 20);
        // At the view's zoom (at least 100 %), so that the export looks as
        // the canvas does; at most maxSide pixels on the longer side.
        constexpr double maxSide = 10000;
        const double scale =
            std::min(std::max(canvasView_->zoom(), 1.0), maxSide / std::max(source.width(), source.height()));
        size = (source.size() * scale).toSize().expandedTo(QSize(1, 1));
    }
    const QString name = context_->canvasGraph() ? context_->canvasGraph()->name() : tr("canvas");
    try {
        ImageFiles::saveDrawing(size, name,
                                [&](QPainter& painter) {
                                    canvas_->render(&painter, QRectF(QPointF(0, 0), QSizeF(size)), source,
                                                    Qt::KeepAspectRatio);
                                },
                                path);
    } catch (const FWError& e) {
        showError(title, QString::fromStdString(e.what()));
        return false;
    }
    setStatus(tr("Exported the canvas (%1 x %2) to %3").arg(size.width()).arg(size.height()).arg(path));
    return true;
}

void MainWindow::askAndExportCanvas() {
    CanvasExportChoice choice;
    if (canvasExportChooser_) {
        choice = canvasExportChooser_();
    } else {
        const QStringList extents = {tr("The whole graph"), tr("What is on screen")};
        bool ok = false;
        const QString which = QInputDialog::getItem(this, tr("Export canvas"), tr("Export:"), extents, 0, false, &ok);
        if (!ok) return;
        choice.extent = which == extents[1] ? CanvasExtent::Screen : CanvasExtent::WholeGraph;
        QString filter;
        choice.path = QFileDialog::getSaveFileName(this, tr("Export canvas"), QFileInfo(path_).path(),
                                                   ImageFiles::drawingFilter(), &filter);
        if (!choice.path.isEmpty() && QFileInfo(choice.path).suffix().isEmpty())
            choice.path += filter.contains(QLatin1String("png"))   ? QLatin1String(".png")
                           : filter.contains(QLatin1String("pdf")) ? QLatin1String(".pdf")
                                                                   : QLatin1String(".svg");
    }
    if (!choice.path.isEmpty()) exportCanvas(choice.path, choice.extent);
}

QList<BasicSerializableVisualizer*> MainWindow::visualizers() const {
    QList<BasicSerializableVisualizer*> found;
    for (const QPointer<QDockWidget>& d : visualizerDocks_)
        if (d)
            if (auto* v = qobject_cast<BasicSerializableVisualizer*>(d->widget())) found << v;
    return found;
}

QDockWidget* MainWindow::openVisualizer(FWSerializable* object, const QString& kind) {
    if (!object) return nullptr;
    BasicSerializableVisualizer* visualizer = ViewRegistry::instance().createVisualizer(object, kind, context_, nullptr);
    if (!visualizer) return nullptr;
    QString label = visualizer->kind();
    for (const auto& k : ViewRegistry::instance().visualizersFor(object->getType()))
        if (k.kind == visualizer->kind()) label = k.label;
    auto* dock = new QDockWidget(QStringLiteral("%1 \u2014 %2").arg(object->name(), label), this);
    // A stable name per (object, kind), so that restoreState places it.
    dock->setObjectName(QStringLiteral("visualizer-%1-%2").arg(object->id()).arg(visualizer->kind()));
    dock->setAttribute(Qt::WA_DeleteOnClose);
    dock->setWidget(visualizer);
    addDockWidget(Qt::RightDockWidgetArea, dock);
    keepWithinScreen(dock);
    connect(visualizer, &BasicSerializableVisualizer::connectedSerializableDestroyed, dock, &QObject::deleteLater);
    visualizerDocks_ << dock;
    return dock;
}

void MainWindow::keepWithinScreen(QDockWidget* dock) {
    // Docks stacked on the right share the window's height: one that would
    // make the window taller than its screen (or than it is) goes into a
    // tab with the last of them instead, and is shown. The window's own
    // minimum is not up to date before the dock is shown, so the column is
    // added up here: per group of tabbed docks, its tallest minimum.
    const QScreen* screen = this->screen();
    if (!screen || !centralWidget()) return;
    const int chrome = frameGeometry().height() - geometry().height();
    const int room = std::max(height(), screen->availableGeometry().height() - chrome);
    const int column = centralWidget()->height() + (room - height());
    std::vector<QDockWidget*> docks;
    for (const QPointer<QDockWidget>& d : visualizerDocks_)
        if (d && !d->isFloating() && dockWidgetArea(d) == Qt::RightDockWidgetArea) docks.push_back(d);
    std::set<QDockWidget*> counted;
    int needed = dock->minimumSizeHint().height();
    for (QDockWidget* d : docks) {
        if (counted.count(d)) continue;
        int tallest = d->minimumSizeHint().height();
        counted.insert(d);
        for (QDockWidget* tab : tabifiedDockWidgets(d)) {
            counted.insert(tab);
            tallest = std::max(tallest, tab->minimumSizeHint().height());
        }
        needed += tallest + style()->pixelMetric(QStyle::PM_DockWidgetSeparatorExtent);
    }
    if (needed <= column || docks.empty()) return;
    tabifyDockWidget(docks.back(), dock);
    dock->show();
    dock->raise();
}

void MainWindow::openDialog(FWSerializable* object) {
    SerializableDialog* dialog = ViewRegistry::instance().createDialog(object, context_, this);
    if (!dialog) return;
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    dialog->setUpControls();
    dialog->show();
}

QDockWidget* MainWindow::showChildren(FWSerializable* object) {
    if (!object) return nullptr;
    auto* scene = new ConfigurationScene(context_, object->id());
    auto* view = new ZoomableView(scene);
    scene->setParent(view);
    auto* dock = new QDockWidget(tr("Children of %1").arg(object->name()), this);
    dock->setObjectName(QStringLiteral("children-%1").arg(object->id()));
    dock->setAttribute(Qt::WA_DeleteOnClose);
    dock->setWidget(view);
    addDockWidget(Qt::RightDockWidgetArea, dock);
    dock->setFloating(true);
    dock->resize(520, 380);
    childInspectors_ << dock;
    return dock;
}

void MainWindow::runInference() {
    FactorGraph* graph = dynamic_cast<FactorGraph*>(context_->selected());
    if (!graph) graph = context_->canvasGraph();
    if (!graph) {
        setStatus(tr("No factor graph to run inference on"));
        return;
    }
    runner_->start(graph);
}

void MainWindow::screenshot(const QString& path) {
    QApplication::processEvents();
    ImageFiles::savePng(grab(), path);
}

QList<QAction*> MainWindow::canvasModeActions() const { return modes_->actions(); }
