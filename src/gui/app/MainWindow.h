#pragma once

#include <QFutureWatcher>
#include <QMainWindow>
#include <QPointer>

#include "framework/FWSetupFile.h"

#include <functional>
#include <memory>

class BasicSerializableVisualizer;
class DataModel;
class ConfigurationScene;
class EditorContext;
class FactorGraphScene;
class FWRoot;
class FWSerializable;
class InferenceRunner;
class PropertiesWindow;
class QAction;
class QActionGroup;
class QDockWidget;
class QLabel;
class QMenu;
class QProgressBar;
class QPushButton;
class ZoomableView;

// The editor's main window (§2.3.1 "Interface basics"): the factor-graph
// canvas in the centre, the configuration and properties windows and any
// number of visualizers as docks, the toolbar, files, undo, inference.
class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    static constexpr int defaultWidth = 1600;
    static constexpr int defaultHeight = 1000;

    explicit MainWindow(QWidget* parent = nullptr);
    ~MainWindow() override;

    EditorContext* context() const { return context_; }
    FactorGraphScene* canvas() const { return canvas_; }
    ZoomableView* canvasView() const { return canvasView_; }
    ZoomableView* configurationView() const { return configurationView_; }
    // The canvas mode actions (Canvas menu, toolbar): select, one per palette
    // entry (data: the node type), connect.
    QList<QAction*> canvasModeActions() const;
    ConfigurationScene* configuration() const { return configuration_; }
    PropertiesWindow* properties() const { return properties_; }
    InferenceRunner* inference() const { return runner_; }
    QString currentPath() const { return path_; }

    // Tests and --screenshot run without message boxes: errors go to
    // lastError() and the status bar instead; and the files they open or
    // save do not enter the user's recent-files list.
    void setInteractive(bool interactive) { interactive_ = interactive; }
    QString lastError() const { return lastError_; }

    /// @name Files
    /// @{
    void newSetup();
    // An .xml replaces the setup (loaded on a worker thread) with its .data
    // (DataUse::Ignore: the XML alone); a .data loads data into the current
    // setup. Returns at once; openFinished follows. A missing .data asks
    // whether to open the XML alone (the box "missingDataQuestion").
    void openFile(const QString& path, FWSetupFile::DataUse use = FWSetupFile::DataUse::Required);
    // Opens and waits (tests, the command line). False: lastError() says why.
    bool openFileAndWait(const QString& path, FWSetupFile::DataUse use = FWSetupFile::DataUse::Required);
    bool saveTo(const QString& xmlPath);
    /// @}

    /// @name Traces as CSV (File menu; docs/file-formats.md, "Trace CSV")
    /// @{
    // The data model the trace actions work on: the selected one (or the
    // model of a selected data variable), else the setup's only one.
    DataModel* traceModel() const;
    // Replaces the trace of traceModel() by the CSV file's, as one undo step;
    // a refused file changes nothing (the error dialog; lastError()).
    bool importTrace(const QString& csvPath, bool clamp);
    bool exportTrace(const QString& csvPath);
    // What the File menu's trace actions ask: the file (empty: cancelled)
    // and, for an import, whether to clamp. Tests replace the dialogs.
    struct TraceFileChoice {
        QString path;
        bool clamp = false;
    };
    using TraceFileChooser = std::function<TraceFileChoice(bool importing, const DataModel& model)>;
    void setTraceFileChooser(TraceFileChooser chooser) { traceFileChooser_ = std::move(chooser); }
    /// @}

    /// @name Factor-graph models as .fg / .uai (docs/file-formats.md, "Interchange formats")
    /// @{
    // File -> Import model: the file's factor graph added to the setup as a
    // new FactorGraph (named after the file), laid out and shown on the
    // canvas, as one undo step. A bad file changes nothing and shows the
    // reader's message (file and line). (Opening a .fg or .uai instead
    // starts a new setup holding it; see openFile.)
    bool importModel(const QString& path);
    // File -> Export model: the canvas graph as .fg or .uai (by the suffix),
    // written atomically.
    bool exportModel(const QString& path);
    // What the model actions ask: the file (empty: cancelled). Tests replace it.
    using ModelFileChooser = std::function<QString(bool importing)>;
    void setModelFileChooser(ModelFileChooser chooser) { modelFileChooser_ = std::move(chooser); }
    /// @}

    /// @name Canvas
    /// @{
    // Edit -> Auto layout: every node of the canvas graph placed by
    // GraphLayout, as one undo step. False (with the reason in lastError())
    // when there is no graph or Graphviz failed.
    bool autoLayout();
    // File -> Export canvas: what is on screen (the visible part at the
    // view's size) or the whole graph (every item, at the view's zoom but
    // at least 100 %, at most 10000 pixels on the longer side), as
    // SVG, PNG or PDF by the suffix; written atomically.
    enum class CanvasExtent { Screen, WholeGraph };
    bool exportCanvas(const QString& path, CanvasExtent extent);
    struct CanvasExportChoice {
        QString path;  // empty: cancelled
        CanvasExtent extent = CanvasExtent::WholeGraph;
    };
    using CanvasExportChooser = std::function<CanvasExportChoice()>;
    void setCanvasExportChooser(CanvasExportChooser chooser) { canvasExportChooser_ = std::move(chooser); }
    /// @}

    /// @name Clipboard (Edit -> Cut, Copy, Paste of canvas nodes)
    /// @{
    // Copy: the selected nodes as a fragment (NodeClipboard) on the
    // clipboard. Cut: the same, then their deletion as one undo step.
    // Paste: the clipboard's nodes into the canvas graph at the view's
    // centre, one undo step; foreign or broken content is refused with one
    // status line (lastError()) and changes nothing. False when nothing was done.
    bool copyNodes();
    bool cutNodes();
    bool pasteNodes();
    /// @}

    /// @name Trainers (Fig. 2.5, left)
    /// @{
    // Opens the "Create trainers" dialog (window-modal, returns at once) for
    // these factors of the canvas graph; its Create makes one trainer per
    // factor as one undo step (createTrainers).
    void askToCreateTrainers(const std::vector<qint64>& factorIds);
    // One trainer of `type` per factor under the GraphTrainer (0: a new one
    // named newGraphTrainerName), named "FACTOR trainer"; a factor that
    // already has a trainer there is skipped. False: nothing was created
    // (lastError() says why).
    bool createTrainers(const std::vector<qint64>& factorIds, const QString& type, qint64 graphTrainerId,
                        const QString& newGraphTrainerName);
    /// @}

    /// @name Views
    /// @{
    QDockWidget* openVisualizer(FWSerializable* object, const QString& kind = QString());
    QList<BasicSerializableVisualizer*> visualizers() const;
    void openDialog(FWSerializable* object);
    QDockWidget* showChildren(FWSerializable* object);
    /// @}

    void runInference();
    // Lays the window out at `size` and renders it to a PNG.
    // The window as PNG; throws FWError naming the file.
    void screenshot(const QString& path);

signals:
    void openFinished(bool ok);

protected:
    void closeEvent(QCloseEvent* event) override;

private:
    // Tabs a new visualizer dock with the others when stacking it would make
    // the window taller than its screen (or than it is).
    void keepWithinScreen(QDockWidget* dock);
    void createActions();
    void createDocks();
    void updateTitle();
    void updateRecentMenu();
    void addRecentFile(const QString& path);
    bool maybeSave();
    void save();
    void saveAs();
    void open();
    void showError(const QString& title, const QString& message);
    void setStatus(const QString& message);
    void storeLayout();
    void restoreLayout();
    void installLoadedRoot(std::unique_ptr<FWRoot> root, const QString& path, const QString& dataRead,
                           int skippedBlocks);
    void askToOpenWithoutData(const QString& path, const QString& message);
    void setJobRunning(bool running, const QString& what);
    void askAndImportTrace();
    void askAndExportTrace();
    TraceFileChoice askForTraceFile(bool importing, const DataModel& model);
    void openModel(const QString& path);
    void askAndImportModel();
    void askAndExportModel();
    void askAndExportCanvas();
    // Lets the canvas scroll over every node after a layout moved them.
    void growCanvasToFitGraph();

    EditorContext* context_;
    InferenceRunner* runner_;
    FactorGraphScene* canvas_;
    ZoomableView* canvasView_;
    ConfigurationScene* configuration_;
    ZoomableView* configurationView_;
    PropertiesWindow* properties_;
    QDockWidget* configurationDock_;
    QDockWidget* propertiesDock_;
    QList<QPointer<QDockWidget>> visualizerDocks_;
    QList<QPointer<QDockWidget>> childInspectors_;

    QMenu* recentMenu_ = nullptr;
    QActionGroup* modes_ = nullptr;
    QAction* undoAction_ = nullptr;
    QAction* redoAction_ = nullptr;
    QAction* cutAction_ = nullptr;
    QAction* copyAction_ = nullptr;
    QAction* pasteAction_ = nullptr;
    QAction* createTrainersAction_ = nullptr;
    void updateClipboardActions();
    QLabel* jobLabel_;
    QString inferenceGraphName_;  // for the progress label
    QProgressBar* jobProgress_;
    QPushButton* jobCancel_;

    struct LoadOutcome {
        FWRoot* root = nullptr;  // owned by whoever takes the outcome
        QString error;
        bool dataMissing = false;  // the XML names a .data that is not there
        QString dataRead;          // the .data file read, if any
        int skippedBlocks = 0;     // .data blocks for objects the XML does not have
    };
    QFutureWatcher<LoadOutcome> loader_;
    QString loadingPath_;
    bool loadCancelled_ = false;

    TraceFileChooser traceFileChooser_;
    ModelFileChooser modelFileChooser_;
    CanvasExportChooser canvasExportChooser_;

    QString path_;
    bool interactive_ = true;
    QString lastError_;
};
