#include "gui/app/EditorPlugins.h"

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
    return host.loadAll(QStringLiteral("editor"));
}
