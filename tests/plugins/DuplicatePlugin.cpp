// Registers HalfRegisteredThing and, under a name the framework has
// already, FactorGraph: the plugin is refused and neither stays.
#include "TestPluginClasses.h"

#include "framework/FWModulePlugin.h"
#include "framework/FWSerializableFactory.h"

FGC_TEST_PLUGIN_CLASS(HalfRegisteredThing)
REGISTER_SERIALIZABLE(HalfRegisteredThing, FWSerializable)

namespace {
const bool registeredTwice = FWSerializableFactory::instance().registerClass(
    QStringLiteral("FactorGraph"), QStringLiteral("FWSerializable"),
    [](const QString& name, FWSerializable* parent) -> FWSerializable* { return new HalfRegisteredThing(name, parent); });
}

class DuplicatePlugin : public QObject, public FWModulePlugin {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID FWModulePlugin_iid FILE "duplicate.json")
    Q_INTERFACES(FWModulePlugin)

public:
    void registerModule() override {}
};

#include "DuplicatePlugin.moc"
