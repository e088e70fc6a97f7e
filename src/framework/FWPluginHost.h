#pragma once

#include <QString>
#include <QStringList>

#include <functional>
#include <map>
#include <memory>
#include <vector>

class QPluginLoader;

// Loads the module plugins (docs/architecture.md, "Plugins"). The search
// path is the folders of FGC_PLUGIN_PATH (colon-separated), then the default
// folder next to the executables; every *.so there is a candidate, in
// file-name order. Their metadata (read without running any of their code)
// says which classes each provides, so a program may load all of them at
// once (loadAll: the editor) or only those it needs (loadOnDemand: the CLI,
// where a setup's unknown class loads the plugin that declares it).
//
// A file is refused with a reason when it is not an FGControl plugin, was
// built for another framework version, needs a host this program is not,
// has the name of a plugin found earlier in the path (these four from the
// metadata alone), throws while registering, or registers a name that
// exists already. A refused plugin leaves nothing registered and is
// unloaded; the others load normally.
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
        QString status;  // "loaded", "refused", "skipped", "missing" (a folder) or "not loaded" (not needed yet)
        QString name;    // "-" when the file has no usable metadata
        QString file;    // absolute path
        QString detail;  // loaded: the classes it registered; not loaded: those it declares; else the reason
    };

    static FWPluginHost& instance();

    void addRegistry(Registry registry);
    // host: "cli" or "editor"; plugins of "host": "editor" load only there.
    // Loads every plugin, those of any host first, then the editor's (which
    // may build on them). Returns every refusal, one line each, for the
    // program to report.
    QStringList loadAll(const QString& host);
    // From now on, ensureKnown() loads the plugin that provides a class, and
    // loadRemaining() all that are left; each refusal is given to `report`
    // (one line, naming the file and the reason) when that plugin is needed.
    // Nothing is read before then.
    void loadOnDemand(const QString& host, std::function<void(const QString& refusal)> report);
    // Whether FWSerializableFactory knows `type`, after loading on demand the
    // plugin whose metadata declares it. When no plugin declares it (or the
    // one that does registered other classes), every plugin not yet tried is
    // loaded: a plugin may register more classes than its metadata lists.
    // Without loadOnDemand, only asks the factory.
    bool ensureKnown(const QString& type);
    // On demand: loads every plugin not yet tried and reports every refusal
    // not reported yet (list-types, plugins). Does nothing otherwise.
    void loadRemaining();

    // One path: what loadAll searches, the folders in order.
    static QStringList searchPath();
    // The default folder: <bin>/FGC_PLUGIN_DIR_FROM_BINDIR when that exists
    // (an installed program), else the build tree's plugins folder when the
    // program runs from its build tree.
    static QString defaultFolder();
    // One per plugin file found (and per missing folder), in path order.
    const std::vector<Record>& records() const { return records_; }

    // The plugin that declares `type` in its metadata but is not loaded;
    // empty when none does.
    QString unloadedProviderOf(const QString& type) const;

private:
    enum class State { pending, loaded, refused, skipped };
    struct Candidate {
        QString file, name;
        bool forEditor = false;
        QStringList classes;  // from the metadata
        State state = State::pending;
        std::size_t record = 0;  // its line in records_
        bool reported = false;   // a refusal given to the reporter or returned by loadAll
        // Kept from reading the metadata to loading: Qt reads a file's
        // metadata again once no loader of it is left.
        std::shared_ptr<QPluginLoader> loader;
    };

    void scanOnce();
    void examine(const QString& file);
    void load(Candidate& c);
    void loadPending();
    void refuse(Candidate& c, const QString& reason);
    QString refusalLine(const Candidate& c) const;
    void report(Candidate& c);

    std::vector<Registry> registries_;
    std::vector<Record> records_;
    std::vector<Candidate> candidates_;
    std::map<QString, std::size_t> declaredBy_;  // class -> the first candidate declaring it
    QString host_;
    bool scanned_ = false;
    bool onDemand_ = false;
    std::function<void(const QString&)> reporter_;
};
