// merge: the results of the shards of a run (`run --shard I/N`, or the
// ranks of mpirun) put together by the runners of their experiments.
#include "cli/CliCommands.h"
#include "cli/CliOptions.h"

#include "control/ExperimentRunner.h"
#include "framework/FWError.h"
#include "framework/FWPluginHost.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <ostream>

namespace Cli {

namespace {
const char mergeUsage[] =
    "usage: fgcontrol-cli merge OUT.json SHARD.json [SHARD.json ...]\n"
    "  Puts together the results of `run --shard I/N` (or of MPI ranks): per experiment name,\n"
    "  the worlds of all shards, and the metrics recomputed over them exactly as one run would\n"
    "  (seconds: the sum over the shards). A world present twice is an error.\n";

QJsonObject readJson(const QString& path) {
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) throw FWError(path.toStdString() + ": cannot open: " + f.errorString().toStdString());
    QJsonParseError error;
    const QJsonDocument doc = QJsonDocument::fromJson(f.readAll(), &error);
    if (doc.isNull())
        throw FWError(path.toStdString() + ": byte " + std::to_string(error.offset) + ": " +
                      error.errorString().toStdString());
    if (!doc.isObject() || !doc.object().value(QStringLiteral("experiments")).isArray())
        throw FWError(path.toStdString() + ": not a results file (no \"experiments\" list)");
    return doc.object();
}
}  // namespace

int mergeResults(const QStringList& args, std::ostream& out, std::ostream& err) {
    const ParsedOptions options = parseOptions(QStringLiteral("merge"), args, {});
    if (options.helpRequested()) {
        out << mergeUsage;
        return exitOk;
    }
    if (options.positional().size() < 2) {
        err << "fgcontrol-cli merge: needs OUT.json and at least one shard (fgcontrol-cli merge --help)\n";
        return exitBadInput;
    }
    std::vector<std::pair<QString, QJsonArray>> parts;
    for (int f = 1; f < options.positional().size(); ++f) {
        const QString path = options.positional()[f];
        parts.emplace_back(path, readJson(path).value(QStringLiteral("experiments")).toArray());
    }
    // The runners come with their plugins, and a report names its
    // experiment's kind, not a class: every plugin is needed.
    FWPluginHost::instance().loadRemaining();
    QJsonArray reports;
    std::string summary;
    for (const ExperimentRunner* runner : ExperimentRunners::instance().all()) {
        if (!runner->runsInShards()) continue;
        for (const QJsonValue& report : runner->merge(parts)) {
            reports.append(report);
            summary += summaryLine(report.toObject(), *runner);
        }
    }
    if (reports.isEmpty()) {
        err << "fgcontrol-cli merge: the shards hold no experiment that runs in shards (HNN)\n";
        return exitBadInput;
    }
    QJsonObject top;
    top[QStringLiteral("experiments")] = reports;
    writeRunFile(options.positional()[0], QJsonDocument(top).toJson(QJsonDocument::Indented));
    out << summary;
    return exitOk;
}

}  // namespace Cli
