// A plugin of views (host "editor") that registers a second dialog for
// FactorGraph, which has one: the editor refuses it, the CLI skips it.
#include "framework/FWModulePlugin.h"
#include "gui/views/ViewRegistry.h"

namespace {
const bool registeredTwice = ViewRegistry::instance().registerDialog(
    QStringLiteral("FactorGraph"), [](FWSerializable*, EditorContext*, QWidget*) -> SerializableDialog* { return nullptr; });
}

class DuplicateViewsPlugin : public QObject, public FWModulePlugin {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID FWModulePlugin_iid FILE "duplicateviews.json")
    Q_INTERFACES(FWModulePlugin)

public:
    void registerModule() override {}
};

#include "DuplicateViewsPlugin.moc"
