// A plugin that loads: it registers GoodPluginThing.
#include "TestPluginClasses.h"

#include "framework/FWModulePlugin.h"
#include "framework/FWSerializableFactory.h"

FGC_TEST_PLUGIN_CLASS(GoodPluginThing)
REGISTER_SERIALIZABLE(GoodPluginThing, FWSerializable)

class GoodPlugin : public QObject, public FWModulePlugin {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID FWModulePlugin_iid FILE "goodplugin.json")
    Q_INTERFACES(FWModulePlugin)

public:
    void registerModule() override {}
};

#include "GoodPlugin.moc"
