// Metadata for another framework version (wrongversion.json): refused
// before it is loaded, so WrongVersionThing never registers.
#include "TestPluginClasses.h"

#include "framework/FWModulePlugin.h"
#include "framework/FWSerializableFactory.h"

FGC_TEST_PLUGIN_CLASS(WrongVersionThing)
REGISTER_SERIALIZABLE(WrongVersionThing, FWSerializable)

class WrongVersionPlugin : public QObject, public FWModulePlugin {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID FWModulePlugin_iid FILE "wrongversion.json")
    Q_INTERFACES(FWModulePlugin)

public:
    void registerModule() override {}
};

#include "WrongVersionPlugin.moc"
