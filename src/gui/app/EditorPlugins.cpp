#include "gui/app/EditorPlugins.h"

#include "control/ExperimentRunner.h"
#include "framework/FWPluginHost.h"
#include "gui/canvas/CanvasRegistry.h"
#include "gui/views/ViewRegistry.h"

QStringList loadEditorPlugins() {
    FWPluginHost& host = FWPluginHost::instance();
    ViewRegistry& views = ViewRegistry::instance();
    CanvasRegistry& canvas = CanvasRegistry::instance();
    host.addRegistry({[&views] { views.beginTransaction(); }, [&views] { return views.transactionConflicts(); },
                      [&views] { views.commitTransaction(); }, [&views] { views.rollbackTransaction(); }});
    host.addRegistry({[&canvas] { canvas.beginTransaction(); }, [&canvas] { return canvas.transactionConflicts(); },
                      [&canvas] { canvas.commitTransaction(); }, [&canvas] { canvas.rollbackTransaction(); }});
    // The modules' experiment runners come with their classes (the editor
    // does not use them, but a refused plugin must not leave one behind).
    host.addRegistry(ExperimentRunners::pluginRegistry());
    return host.loadAll(QStringLiteral("editor"));
}
