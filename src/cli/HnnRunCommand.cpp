// run (HNN experiments) and merge: the worlds of §4.6 on every core, in
// shards, and the shards' results put together.
#include "cli/HnnRunCommand.h"

#include "cli/CliCommands.h"
#include "cli/CliOptions.h"

#include "control/hnn/HnnExperiment.h"
#include "datasources/worlds/NavigationWorld.h"
#include "framework/FWError.h"
#include "storage/AtomicFile.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>

#include <map>
#include <mutex>
#include <ostream>

namespace Cli {

namespace {
const char mergeUsage[] =
    "usage: fgcontrol-cli merge OUT.json SHARD.json [SHARD.json ...]\n"
    "  Puts together the results of `run --shard I/N` (or of MPI ranks): per experiment name,\n"
    "  the worlds of all shards, and the metrics recomputed over them exactly as one run would\n"
    "  (seconds: the sum over the shards). A world present twice is an error.\n";

// {"next": [[K next positions] per position], "noise": e,
//  "policy": [[[K probabilities] per destination] per position]}
QByteArray policyJson(const NavigationGraph& world, double noise, const std::vector<double>& policy) {
    const int n = world.positions, k = world.actions;
    QJsonArray next, perPosition;
    for (int i = 0; i < n; ++i) {
        QJsonArray row;
        for (int a = 0; a < k; ++a) row.append(world.nextOf(i, a));
        next.append(row);
        QJsonArray perDestination;
        for (int j = 0; j < n; ++j) {
            QJsonArray probabilities;
            for (int a = 0; a < k; ++a)
                probabilities.append(policy[(static_cast<std::size_t>(j) * n + i) * k + a]);
            perDestination.append(probabilities);
        }
        perPosition.append(perDestination);
    }
    QJsonObject o;
    o[QStringLiteral("next")] = next;
    o[QStringLiteral("noise")] = noise;
    o[QStringLiteral("policy")] = perPosition;
    return QJsonDocument(o).toJson(QJsonDocument::Compact);
}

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

void parseShard(const QString& text, int& shard, int& shards) {
    const QStringList parts = text.split(QLatin1Char('/'));
    if (parts.size() != 2) throwBadValue(QStringLiteral("--shard"), text.toStdString(), "I/N with 0 <= I < N");
    shards = static_cast<int>(parseIntegerValue(QStringLiteral("--shard"), parts[1].toStdString(), 1, 1000000,
                                                "I/N with 0 <= I < N"));
    shard = static_cast<int>(parseIntegerValue(QStringLiteral("--shard"), parts[0].toStdString(), 0, shards - 1,
                                               "I/N with 0 <= I < N"));
}

QJsonObject runHnnExperiment(HnnExperiment& experiment, const HnnRunOptions& options, std::ostream& err) {
    HnnExperiment::RunOptions run;
    run.firstWorlds = options.worlds;
    run.shard = options.shard;
    run.shards = options.shards;
    run.threads = options.threads;
    if (!options.exportPolicy.isEmpty()) {
        if (!QDir().mkpath(options.exportPolicy))
            throw FWError(options.exportPolicy.toStdString() + ": cannot create the directory");
        const QDir dir(options.exportPolicy);
        const double noise = experiment.runSettings().evaluationNoise;
        QString base = experiment.name();
        base.replace(QLatin1Char(' '), QLatin1Char('_'));
        run.finished = [dir, noise, base](int index, const NavigationGraph& world, const HnnRunResult& result) {
            const QString file = dir.filePath(base + QStringLiteral("-world-%1.json").arg(index, 4, 10, QLatin1Char('0')));
            const QByteArray text = policyJson(world, noise, result.policy);
            writeFileAtomically(file.toStdString(),
                                std::string_view(text.constData(), static_cast<std::size_t>(text.size())));
        };
    }
    std::mutex logLock;
    experiment.run(run, [&](const QString& line) {
        if (options.quiet) return;
        const std::lock_guard<std::mutex> guard(logLock);
        err << "   " << options.logPrefix.toStdString() << line.toStdString() << "\n";
    });
    QJsonObject report;
    report[QStringLiteral("name")] = experiment.name();
    report[QStringLiteral("type")] = experiment.experimentType();
    report[QStringLiteral("metrics")] = experiment.metrics();
    QJsonArray worlds;
    for (const HnnWorldSummary& w : experiment.worldSummaries()) worlds.append(w.toJson());
    report[QStringLiteral("worlds")] = worlds;
    if (options.shards > 1) report[QStringLiteral("shard")] = QStringLiteral("%1/%2").arg(options.shard).arg(options.shards);
    return report;
}

QJsonArray mergeHnnReports(const std::vector<std::pair<QString, QJsonArray>>& parts) {
    struct Merged {
        QJsonObject report;
        std::map<int, HnnWorldSummary> worlds;
        std::map<int, QString> source;
        double seconds = 0;
        long trainingSteps = 0;
    };
    std::map<QString, Merged> merged;
    std::vector<QString> order;
    for (const auto& [part, experiments] : parts) {
        for (const QJsonValue& value : experiments) {
            const QJsonObject e = value.toObject();
            const QString name = e.value(QStringLiteral("name")).toString();
            if (!e.value(QStringLiteral("worlds")).isArray()) continue;  // not an HNN experiment
            auto [it, fresh] = merged.try_emplace(name);
            Merged& m = it->second;
            if (fresh) {
                order.push_back(name);
                m.report = e;
            }
            const QJsonObject metrics = e.value(QStringLiteral("metrics")).toObject();
            m.seconds += metrics.value(QStringLiteral("seconds")).toDouble();
            m.trainingSteps = static_cast<long>(metrics.value(QStringLiteral("training_steps")).toDouble());
            for (const QJsonValue& w : e.value(QStringLiteral("worlds")).toArray()) {
                HnnWorldSummary s =
                    HnnWorldSummary::fromJson(w.toObject(), part.toStdString() + ": experiment '" + name.toStdString() + "'");
                if (m.worlds.count(s.world))
                    throw FWError(part.toStdString() + ": experiment '" + name.toStdString() + "': world " +
                                  std::to_string(s.world) + " is also in " + m.source[s.world].toStdString());
                m.source[s.world] = part;
                m.worlds.emplace(s.world, std::move(s));
            }
        }
    }
    QJsonArray reports;
    for (const QString& name : order) {
        Merged& m = merged[name];
        std::vector<HnnWorldSummary> worlds;
        QJsonArray worldArray;
        for (auto& [index, s] : m.worlds) {
            worldArray.append(s.toJson());
            worlds.push_back(s);
        }
        QJsonObject report = m.report;
        report.remove(QStringLiteral("shard"));
        report[QStringLiteral("metrics")] = hnnBatchMetrics(worlds, m.trainingSteps, m.seconds);
        report[QStringLiteral("worlds")] = worldArray;
        reports.append(report);
    }
    return reports;
}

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
    const QJsonArray reports = mergeHnnReports(parts);
    if (reports.isEmpty()) {
        err << "fgcontrol-cli merge: the shards hold no HNN experiment\n";
        return exitBadInput;
    }
    std::string summary;
    for (const QJsonValue& report : reports) {
        const QJsonObject r = report.toObject();
        summary += r.value(QStringLiteral("name")).toString().toStdString() + "\tfinal_penalty\t" +
                   std::to_string(r.value(QStringLiteral("metrics")).toObject().value(QStringLiteral("final_penalty")).toDouble()) +
                   "\n";
    }
    QJsonObject top;
    top[QStringLiteral("experiments")] = reports;
    const QByteArray text = QJsonDocument(top).toJson(QJsonDocument::Indented);
    writeFileAtomically(options.positional()[0].toStdString(),
                        std::string_view(text.constData(), static_cast<std::size_t>(text.size())));
    out << summary;
    return exitOk;
}

}  // namespace Cli
