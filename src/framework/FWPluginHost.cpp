#include "framework/FWPluginHost.h"

#include "framework/FWModulePlugin.h"
#include "framework/FWSerializableFactory.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonObject>
#include <QPluginLoader>

#include <exception>

FWPluginHost& FWPluginHost::instance() {
    static FWPluginHost host;
    return host;
}

void FWPluginHost::addRegistry(Registry registry) { registries_.push_back(std::move(registry)); }

QStringList FWPluginHost::searchPath() {
    QStringList folders = qEnvironmentVariable("FGC_PLUGIN_PATH").split(QLatin1Char(':'), Qt::SkipEmptyParts);
    const QString fallback = defaultFolder();
    if (!fallback.isEmpty()) folders << fallback;
    return folders;
}

QString FWPluginHost::defaultFolder() {
    const QString bin = QCoreApplication::applicationDirPath();
    if (bin.isEmpty()) return QString();
    const QString installed = QDir::cleanPath(bin + QStringLiteral("/" FGC_PLUGIN_DIR_FROM_BINDIR));
    if (QFileInfo(installed).isDir()) return installed;
    const QString buildTree = QDir::cleanPath(QStringLiteral(FGC_BUILD_TREE_DIR));
    if (bin.startsWith(buildTree + QLatin1Char('/'))) return QStringLiteral(FGC_BUILD_TREE_PLUGIN_DIR);
    return QString();
}

QStringList FWPluginHost::loadAll(const QString& host) {
    host_ = host;
    scanOnce();
    loadPending();
    QStringList refusals;
    for (Candidate& c : candidates_)
        if (c.state == State::refused) {
            refusals << refusalLine(c);
            c.reported = true;
        }
    return refusals;
}

void FWPluginHost::loadOnDemand(const QString& host, std::function<void(const QString&)> report) {
    host_ = host;
    onDemand_ = true;
    reporter_ = std::move(report);
}

bool FWPluginHost::ensureKnown(const QString& type) {
    const FWSerializableFactory& factory = FWSerializableFactory::instance();
    if (factory.isKnown(type) || !onDemand_) return factory.isKnown(type);
    scanOnce();
    auto declared = declaredBy_.find(type);
    if (declared != declaredBy_.end()) {
        Candidate& c = candidates_[declared->second];
        if (c.state == State::pending) load(c);
        if (c.state == State::refused) {
            // Only the plugin that was needed: the user fixes that one.
            report(c);
            return false;
        }
        if (factory.isKnown(type)) return true;
    }
    loadRemaining();
    return factory.isKnown(type);
}

void FWPluginHost::loadRemaining() {
    if (!onDemand_) return;
    scanOnce();
    loadPending();
    for (Candidate& c : candidates_)
        if (c.state == State::refused) report(c);
}

QString FWPluginHost::unloadedProviderOf(const QString& type) const {
    auto it = declaredBy_.find(type);
    if (it == declaredBy_.end() || candidates_[it->second].state == State::loaded) return QString();
    return candidates_[it->second].name;
}

void FWPluginHost::scanOnce() {
    if (scanned_) return;
    scanned_ = true;
    for (const QString& folder : searchPath()) {
        QDir dir(folder);
        if (!dir.exists()) {
            records_.push_back({QStringLiteral("missing"), QStringLiteral("-"), QDir::cleanPath(dir.absolutePath()),
                                QStringLiteral("no such folder")});
            continue;
        }
        for (const QFileInfo& file : dir.entryInfoList({QStringLiteral("*.so")}, QDir::Files, QDir::Name))
            examine(file.absoluteFilePath());
    }
}

// What the metadata alone decides; the plugin's code does not run.
void FWPluginHost::examine(const QString& file) {
    Candidate c;
    c.file = file;
    c.name = QStringLiteral("-");
    c.record = records_.size();
    records_.push_back({QString(), c.name, file, QString()});
    c.loader = std::make_shared<QPluginLoader>(file);
    const QJsonObject meta = c.loader->metaData();
    const QString iid = meta.value(QStringLiteral("IID")).toString();
    const QJsonObject data = meta.value(QStringLiteral("MetaData")).toObject();
    const QString name = data.value(QStringLiteral("name")).toString();
    const QString pluginHost = data.value(QStringLiteral("host")).toString(QStringLiteral("any"));
    const QString framework = data.value(QStringLiteral("framework")).toString();
    for (const QJsonValue& v : data.value(QStringLiteral("classes")).toArray()) c.classes << v.toString();
    c.forEditor = pluginHost == QLatin1String("editor");

    candidates_.push_back(c);
    Candidate& added = candidates_.back();
    const std::size_t index = candidates_.size() - 1;
    if (meta.isEmpty()) return refuse(added, QStringLiteral("not a plugin (no Qt plugin metadata)"));
    if (iid != QLatin1String(FWModulePlugin_iid))
        return refuse(added, QStringLiteral("not an FGControl module plugin (its interface is '%1', expected '%2')")
                                 .arg(iid, QLatin1String(FWModulePlugin_iid)));
    if (name.isEmpty()) return refuse(added, QStringLiteral("its metadata has no \"name\""));
    added.name = name;
    records_[added.record].name = name;
    if (added.forEditor && host_ != QLatin1String("editor")) {
        added.loader.reset();
        added.state = State::skipped;
        records_[added.record].status = QStringLiteral("skipped");
        records_[added.record].detail = QStringLiteral("views for the editor");
        return;
    }
    // From here on a refused plugin's classes are remembered, so that a
    // setup needing one is told which plugin that is.
    for (const QString& cls : added.classes) declaredBy_.emplace(cls, index);
    if (pluginHost != QLatin1String("any") && !added.forEditor)
        return refuse(added, QStringLiteral("unknown host '%1' (expected \"any\" or \"editor\")").arg(pluginHost));
    if (framework != QLatin1String(FGC_VERSION_STRING))
        return refuse(added, QStringLiteral("built for FGControl framework '%1', this is %2")
                                 .arg(framework, QLatin1String(FGC_VERSION_STRING)));
    for (std::size_t earlier = 0; earlier < index; ++earlier) {
        const Candidate& e = candidates_[earlier];
        if (e.name == name && (e.state == State::pending || e.state == State::loaded))
            return refuse(added, QStringLiteral("a plugin named '%1' is found already in %2").arg(name, e.file));
    }
    records_[added.record].status = QStringLiteral("not loaded");
    records_[added.record].detail = added.classes.isEmpty() ? QString() : added.classes.join(QLatin1Char(','));
}

// Plugins for every host first: a plugin of views builds on its module.
void FWPluginHost::loadPending() {
    for (Candidate& c : candidates_)
        if (c.state == State::pending && !c.forEditor) load(c);
    for (Candidate& c : candidates_)
        if (c.state == State::pending && c.forEditor) load(c);
}

void FWPluginHost::refuse(Candidate& c, const QString& reason) {
    c.loader.reset();
    c.state = State::refused;
    records_[c.record].status = QStringLiteral("refused");
    records_[c.record].detail = reason;
}

QString FWPluginHost::refusalLine(const Candidate& c) const {
    return QStringLiteral("plugin %1 refused: %2").arg(c.file, records_[c.record].detail);
}

void FWPluginHost::report(Candidate& c) {
    if (c.reported) return;
    c.reported = true;
    if (reporter_) reporter_(refusalLine(c));
}

void FWPluginHost::load(Candidate& c) {
    // The loader goes when this does, as a loaded plugin needs none.
    const std::shared_ptr<QPluginLoader> kept = std::move(c.loader);
    // Everything the plugin registers, at load time and in registerModule,
    // is one transaction over the factory and the other registries.
    FWSerializableFactory& factory = FWSerializableFactory::instance();
    factory.beginTransaction();
    for (const Registry& r : registries_) r.begin();
    QPluginLoader& loader = *kept;
    QString problem;
    FWModulePlugin* plugin = nullptr;
    if (!loader.load())
        problem = QStringLiteral("cannot be loaded: %1").arg(loader.errorString());
    else if (!(plugin = qobject_cast<FWModulePlugin*>(loader.instance())))
        problem = QStringLiteral("its instance does not implement FWModulePlugin");
    else {
        try {
            plugin->registerModule();
        } catch (const std::exception& e) {
            problem = QStringLiteral("threw while registering: %1").arg(QString::fromUtf8(e.what()));
        } catch (...) {
            problem = QStringLiteral("threw while registering (not a std::exception)");
        }
    }
    if (problem.isEmpty()) {
        QStringList conflicts = factory.transactionConflicts();
        for (const Registry& r : registries_) conflicts << r.conflicts();
        conflicts.removeDuplicates();
        if (!conflicts.isEmpty())
            problem = QStringLiteral("registers names that exist already: %1").arg(conflicts.join(QStringLiteral(", ")));
    }
    if (!problem.isEmpty()) {
        for (const Registry& r : registries_) r.rollback();
        factory.rollbackTransaction();
        if (loader.isLoaded()) loader.unload();
        return refuse(c, problem);
    }
    const QStringList registered = factory.transactionTypes();
    for (const Registry& r : registries_) r.commit();
    factory.commitTransaction();
    c.state = State::loaded;
    records_[c.record].status = QStringLiteral("loaded");
    records_[c.record].detail = registered.join(QLatin1Char(','));
}
