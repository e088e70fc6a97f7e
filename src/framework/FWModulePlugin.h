#pragma once

#include <QtPlugin>

// The entry point of a module plugin (docs/extending.md). A plugin is a
// shared library built with Qt's plugin macros:
//
//   class MyPlugin : public QObject, public FWModulePlugin {
//       Q_OBJECT
//       Q_PLUGIN_METADATA(IID FWModulePlugin_iid FILE "mymodule.json")
//       Q_INTERFACES(FWModulePlugin)
//   public:
//       void registerModule() override {}
//   };
//
// Its classes and views register with the usual REGISTER_* macros while the
// library is loaded; registerModule() runs right after, for whatever needs
// code (it may throw: the plugin is then refused). Everything it registered
// is one transaction: kept together or dropped together.
//
// The metadata (fgcontrol_add_plugin writes it) is read before any of the
// plugin's code runs: "name", "framework" (the FGControl version it was
// built against), "host" ("any", or "editor" for a plugin of views) and
// "classes" (what it provides, named in errors when it is not loaded).
class FWModulePlugin {
public:
    virtual ~FWModulePlugin() = default;
    virtual void registerModule() = 0;
};

#define FWModulePlugin_iid "org.fgcontrol.FWModulePlugin/1"
Q_DECLARE_INTERFACE(FWModulePlugin, FWModulePlugin_iid)
