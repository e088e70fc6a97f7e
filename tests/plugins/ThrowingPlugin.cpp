// Registers ThrowingThing while it is loaded, then throws in
// registerModule: the plugin is refused and ThrowingThing dropped.
#include "TestPluginClasses.h"

#include "framework/FWModulePlugin.h"
#include "framework/FWSerializableFactory.h"

#include <stdexcept>

FGC_TEST_PLUGIN_CLASS(ThrowingThing)
REGISTER_SERIALIZABLE(ThrowingThing, FWSerializable)

class ThrowingPlugin : public QObject, public FWModulePlugin {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID FWModulePlugin_iid FILE "throwing.json")
    Q_INTERFACES(FWModulePlugin)

public:
    void registerModule() override { throw std::runtime_error("its calibration table is missing"); }
};

#include "ThrowingPlugin.moc"
