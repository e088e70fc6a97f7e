// The plugin entry of the example module: loading examplemodule.so loads
// libfgc_examplemodule, whose REGISTER_SERIALIZABLE(Foo, ...) registers Foo.
#include "framework/FWModulePlugin.h"

#include <QObject>

class ExampleModulePlugin : public QObject, public FWModulePlugin {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID FWModulePlugin_iid FILE "examplemodule.json")
    Q_INTERFACES(FWModulePlugin)

public:
    void registerModule() override {}
};

#include "ExampleModulePlugin.moc"
