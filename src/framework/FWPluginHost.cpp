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
    records_.clear();
    QStringList files;
    for (const QString& folder : searchPath()) {
        QDir dir(folder);
        if (!dir.exists()) {
            records_.push_back({QStringLiteral("missing"), QStringLiteral("-"), QDir::cleanPath(dir.absolutePath()),
                                QStringLiteral("no such folder")});
            continue;
        }
        for (const QFileInfo& file : dir.entryInfoList({QStringLiteral("*.so")}, QDir::Files, QDir::Name))
            files << file.absoluteFilePath();
    }
    // Plugins for every host first: a plugin of views builds on its module.
    for (const QString& file : files) loadFile(file, host, false);
    if (host == QLatin1String("editor"))
        for (const QString& file : files) loadFile(file, host, true);

    QStringList refusals;
    for (const Record& r : records_)
        if (r.status == QLatin1String("refused")) refusals << QStringLiteral("plugin %1 refused: %2").arg(r.file, r.detail);
    return refusals;
}

void FWPluginHost::refuse(const QString& file, const QString& name, const QString& reason) {
    records_.push_back({QStringLiteral("refused"), name, file, reason});
}

void FWPluginHost::remember(const QString& name, const QStringList& classes) {
    for (const QString& c : classes) declaredBy_.emplace(c, name);
}

QString FWPluginHost::unloadedProviderOf(const QString& type) const {
    auto it = declaredBy_.find(type);
    return it == declaredBy_.end() ? QString() : it->second;
}

void FWPluginHost::loadFile(const QString& file, const QString& host, bool editorPass) {
    QPluginLoader loader(file);
    // The metadata is read from the file without running any of its code.
    const QJsonObject meta = loader.metaData();
    if (meta.isEmpty()) {
        if (!editorPass) refuse(file, QStringLiteral("-"), QStringLiteral("not a plugin (no Qt plugin metadata)"));
        return;
    }
    const QString iid = meta.value(QStringLiteral("IID")).toString();
    if (iid != QLatin1String(FWModulePlugin_iid)) {
        if (!editorPass)
            refuse(file, QStringLiteral("-"),
                   QStringLiteral("not an FGControl module plugin (its interface is '%1', expected '%2')")
                       .arg(iid, QLatin1String(FWModulePlugin_iid)));
        return;
    }
    const QJsonObject data = meta.value(QStringLiteral("MetaData")).toObject();
    const QString name = data.value(QStringLiteral("name")).toString();
    const QString pluginHost = data.value(QStringLiteral("host")).toString(QStringLiteral("any"));
    QStringList classes;
    for (const QJsonValue& c : data.value(QStringLiteral("classes")).toArray()) classes << c.toString();
    const bool forEditor = pluginHost == QLatin1String("editor");
    if (forEditor != editorPass) {
        // The first pass reports the editor's plugins that this host skips.
        if (!editorPass && forEditor && host != QLatin1String("editor"))
            records_.push_back({QStringLiteral("skipped"), name, file, QStringLiteral("views for the editor")});
        return;
    }
    if (name.isEmpty()) return refuse(file, QStringLiteral("-"), QStringLiteral("its metadata has no \"name\""));
    if (pluginHost != QLatin1String("any") && !forEditor) {
        remember(name, classes);
        return refuse(file, name, QStringLiteral("unknown host '%1' (expected \"any\" or \"editor\")").arg(pluginHost));
    }
    const QString framework = data.value(QStringLiteral("framework")).toString();
    if (framework != QLatin1String(FGC_VERSION_STRING)) {
        remember(name, classes);
        return refuse(file, name,
                      QStringLiteral("built for FGControl framework '%1', this is %2")
                          .arg(framework, QLatin1String(FGC_VERSION_STRING)));
    }
    auto loaded = loadedFrom_.find(name);
    if (loaded != loadedFrom_.end())
        return refuse(file, name, QStringLiteral("a plugin named '%1' is loaded already from %2").arg(name, loaded->second));

    // Everything the plugin registers, at load time and in registerModule,
    // is one transaction over the factory and the other registries.
    FWSerializableFactory& factory = FWSerializableFactory::instance();
    factory.beginTransaction();
    for (const Registry& r : registries_) r.begin();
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
        remember(name, classes);
        return refuse(file, name, problem);
    }
    const QStringList registered = factory.transactionTypes();
    for (const Registry& r : registries_) r.commit();
    factory.commitTransaction();
    loadedFrom_[name] = file;
    records_.push_back({QStringLiteral("loaded"), name, file, registered.join(QLatin1Char(','))});
}
