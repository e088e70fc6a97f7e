#include "gui/app/ScreenshotScript.h"

#include "datasources/ExplorableSource.h"
#include "factorgraph/FactorGraph.h"
#include "framework/FWError.h"
#include "factorgraph/FactorNode.h"
#include "factorgraph/VariableNode.h"
#include "gui/configuration/CreateObjectDialog.h"
#include "gui/app/ChangeCoalescer.h"
#include "gui/app/EditorContext.h"
#include "gui/app/ImageFiles.h"
#include "gui/jobs/InferenceRunner.h"
#include "gui/app/MainWindow.h"
#include "gui/properties/PropertiesWindow.h"
#include "gui/dialogs/SerializableDialog.h"
#include "gui/views/BasicSerializableVisualizer.h"
#include "gui/views/ViewRegistry.h"
#include "gui/app/ZoomableView.h"
#include "gui/canvas/ConnectionItem.h"
#include "gui/canvas/FactorGraphScene.h"
#include "gui/canvas/NodeItem.h"
#include "trainers/GraphTrainer.h"

#include <QApplication>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QRegularExpression>
#include <QTextStream>

#include <algorithm>

namespace {
void settle() {
    for (int i = 0; i < 5; ++i) QApplication::processEvents();
}

template <class T>
void collect(FWSerializable* object, std::vector<T*>& out) {
    if (auto* t = dynamic_cast<T*>(object)) out.push_back(t);
    for (FWSerializable* child : object->children()) collect(child, out);
}

bool savePng(QWidget* widget, const QString& path) {
    widget->show();
    settle();
    try {
        ImageFiles::savePng(widget->grab(), path);
    } catch (const FWError& e) {
        QTextStream(stderr) << "fgcontrol: " << e.what() << "\n";
        return false;
    }
    return true;
}
}  // namespace

int ScreenshotScript::run(MainWindow& window) const {
    QTextStream err(stderr);
    window.setInteractive(false);
    window.resize(size);
    window.show();
    settle();
    if (!setup.isEmpty() &&
        !window.openFileAndWait(setup, noData ? FWSetupFile::DataUse::Ignore : FWSetupFile::DataUse::Required)) {
        err << "fgcontrol: " << window.lastError() << "\n";
        return 2;
    }
    window.resize(size);
    settle();
    EditorContext* context = window.context();
    FWSerializable* selected = select.isEmpty() ? nullptr : context->root()->findByName(select);
    if (selected) context->select(selected);
    try {
        if (explore > 0) {
            // Every source that records its own data: a pendulum explores,
            // an arm makes reaching movements (seed 1).
            std::vector<ExplorableSource*> sources;
            collect(context->root(), sources);
            for (ExplorableSource* source : sources) source->explorePoints(explore, 1);
        }
        if (train > 0) {
            std::vector<GraphTrainer*> trainers;
            collect(context->root(), trainers);
            for (GraphTrainer* t : trainers) t->train(train);
        }
    } catch (const FWError& e) {
        err << "fgcontrol: " << e.what() << "\n";
        return 1;
    }
    for (const QString& name : visualize) {
        if (FWSerializable* o = context->root()->findByName(name)) {
            window.openVisualizer(o);
            continue;
        }
        // NAME:KIND opens that kind of visualizer.
        const int colon = name.lastIndexOf(QLatin1Char(':'));
        if (colon <= 0) continue;
        if (FWSerializable* o = context->root()->findByName(name.left(colon))) window.openVisualizer(o, name.mid(colon + 1));
    }
    if (runViews) {
        // Training docks and experiment views run with their own settings;
        // the others have nothing to run.
        for (BasicSerializableVisualizer* v : window.visualizers()) v->runAndWait(3600 * 1000);
        // The views hear of the run's changes through their coalescers.
        QElapsedTimer clock;
        clock.start();
        while (clock.elapsed() < 4 * ChangeCoalescer::intervalMs) QApplication::processEvents(QEventLoop::AllEvents, 10);
    }
    if (autoLayout && !window.autoLayout()) {
        err << "fgcontrol: " << window.lastError() << "\n";
        return 1;
    }
    if (infer) {
        window.runInference();
        window.inference()->waitForFinished();
    }
    if (messageDisplays > 0 && context->canvasGraph()) {
        // Drop displays for the first connections in a column beside the
        // graph, so that they cover no node (their titles name the message).
        const QRectF graphBounds = window.canvas()->itemsBoundingRect();
        int placed = 0;
        for (FactorNode* f : context->canvasGraph()->factors())
            for (VariableNode* v : f->variables()) {
                if (placed >= messageDisplays) break;
                ConnectionItem* c = window.canvas()->connectionItem(f->id(), v->id());
                if (!c) continue;
                const auto direction = placed % 2 == 0 ? ConnectionItem::Direction::FactorToVariable
                                                       : ConnectionItem::Direction::VariableToFactor;
                const QPointF spot(graphBounds.right() + 40 + 135.0 * (placed / 5), graphBounds.top() + 82.0 * (placed % 5));
                window.canvas()->addMessageDisplay(f->id(), v->id(), direction, spot);
                ++placed;
            }
    }
    // Fit once the docks have taken their room from the canvas.
    settle();
    window.canvasView()->zoomToFit();
    settle();

    if (part == QLatin1String("main")) return savePng(&window, output) ? 0 : 1;
    if (part == QLatin1String("properties")) return savePng(window.properties(), output) ? 0 : 1;
    if (part == QLatin1String("configuration"))
        return savePng(window.findChild<QDockWidget*>(QStringLiteral("configuration")), output) ? 0 : 1;
    if (part == QLatin1String("create-dialog")) {
        CreateObjectDialog dialog({QStringLiteral("FWConnectorClass")}, {QStringLiteral("Node")}, &window);
        dialog.selectType(QStringLiteral("Foo"));
        dialog.setName(QStringLiteral("myFoo"));
        return savePng(&dialog, output) ? 0 : 1;
    }
    if (part == QLatin1String("visualizer") || part.startsWith(QLatin1String("visualizer:"))) {
        QList<BasicSerializableVisualizer*> open = window.visualizers();
        if (open.isEmpty()) {
            err << "fgcontrol: no visualizer open (use --visualize NAME)\n";
            return 1;
        }
        const QList<QDockWidget*> docks =
            window.findChildren<QDockWidget*>(QRegularExpression(QStringLiteral("^visualizer-")));
        const QString kind = part.section(QLatin1Char(':'), 1);
        for (QDockWidget* dock : docks) {
            const auto* v = qobject_cast<BasicSerializableVisualizer*>(dock->widget());
            if (kind.isEmpty()) return savePng(dock, output) ? 0 : 1;
            if (!v || v->kind() != kind) continue;
            // A chosen view alone, at the size asked for.
            dock->setFloating(true);
            dock->resize(size);
            return savePng(dock, output) ? 0 : 1;
        }
        err << "fgcontrol: no '" << kind << "' visualizer open\n";
        return 1;
    }
    if (part == QLatin1String("dialog") || part == QLatin1String("factor-dialog")) {
        FWSerializable* target = selected;
        if (!target && context->canvasGraph()) {
            // The factor with the most axes shows the slice controls best.
            std::vector<FactorNode*> factors = context->canvasGraph()->factors();
            auto widest = std::max_element(factors.begin(), factors.end(), [](FactorNode* a, FactorNode* b) {
                return a->dimensionality() < b->dimensionality();
            });
            if (widest != factors.end()) target = *widest;
        }
        SerializableDialog* dialog = ViewRegistry::instance().createDialog(target, context, &window);
        if (!dialog) {
            err << "fgcontrol: nothing to show a dialog for\n";
            return 1;
        }
        dialog->setUpControls();
        const bool ok = savePng(dialog, output);
        delete dialog;
        return ok ? 0 : 1;
    }
    err << "fgcontrol: unknown part '" << part << "'\n";
    return 1;
}
