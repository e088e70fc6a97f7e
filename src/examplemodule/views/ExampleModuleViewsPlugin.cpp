// The editor's half of the example module: loading examplemodule-views.so
// loads libfgc_examplemodule_views, whose REGISTER_VISUALIZER and
// REGISTER_DIALOG give Foo its visualizer and dialog.
#include "framework/FWModulePlugin.h"

#include <QObject>

class ExampleModuleViewsPlugin : public QObject, public FWModulePlugin {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID FWModulePlugin_iid FILE "examplemodule-views.json")
    Q_INTERFACES(FWModulePlugin)

public:
    void registerModule() override {}
};

#include "ExampleModuleViewsPlugin.moc"
