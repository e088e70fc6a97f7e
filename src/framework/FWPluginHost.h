#pragma once

#include <QString>
#include <QStringList>

#include <functional>
#include <map>
#include <vector>

// Loads the module plugins at start-up (docs/architecture.md, "Plugins").
// The search path is the folders of FGC_PLUGIN_PATH (colon-separated), then
// the default folder next to the executables. Every *.so there is tried in
// file-name order; a file is refused with a reason when it is not an
// FGControl plugin, was built for another framework version, needs a host
// this program is not, has the name of a plugin already loaded, throws while
// registering, or registers a name that exists already. A refused plugin
// leaves nothing registered and is unloaded; the others load normally.
class FWPluginHost {
public:
    // A registry besides FWSerializableFactory that takes part in each
    // plugin's transaction (the editor's view registries).
    struct Registry {
        std::function<void()> begin;
        std::function<QStringList()> conflicts;  // names registered twice
        std::function<void()> commit;
        std::function<void()> rollback;
    };
    // One line of `fgcontrol-cli plugins`.
    struct Record {
        QString status;  // "loaded", "refused" or "skipped"
        QString name;    // "-" when the file has no usable metadata
        QString file;    // absolute path
        QString detail;  // loaded: the classes it registered; else the reason
    };

    static FWPluginHost& instance();

    void addRegistry(Registry registry);
    // host: "cli" or "editor"; plugins of "host": "editor" load only there.
    // Loads plugins of any host first, then the editor's (which may build on
    // them). Returns the refusals, one line each, for the program to report.
    QStringList loadAll(const QString& host);
    // One path: what loadAll searches, the folders in order.
    static QStringList searchPath();
    // The default folder: <bin>/FGC_PLUGIN_DIR_FROM_BINDIR when that exists
    // (an installed program), else the build tree's plugins folder when the
    // program runs from its build tree.
    static QString defaultFolder();
    const std::vector<Record>& records() const { return records_; }

    // The plugin that declares `type` in its metadata but is not loaded;
    // empty when none does.
    QString unloadedProviderOf(const QString& type) const;

private:
    void loadFile(const QString& file, const QString& host, bool editorPass);
    void refuse(const QString& file, const QString& name, const QString& reason);
    void remember(const QString& name, const QStringList& classes);

    std::vector<Registry> registries_;
    std::vector<Record> records_;
    std::map<QString, QString> declaredBy_;  // class -> plugin, of plugins not loaded
    std::map<QString, QString> loadedFrom_;  // plugin name -> file
};
