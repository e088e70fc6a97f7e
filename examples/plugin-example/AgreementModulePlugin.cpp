// The plugin's entry point. AgreementNode and SineWaveSource register
// themselves (REGISTER_SERIALIZABLE) when FGControl loads the plugin.
#include "framework/FWModulePlugin.h"

#include <QObject>

class AgreementModulePlugin : public QObject, public FWModulePlugin {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID FWModulePlugin_iid FILE "agreement-module.json")
    Q_INTERFACES(FWModulePlugin)

public:
    void registerModule() override {}
};

#include "AgreementModulePlugin.moc"
