// `fgcontrol-cli run` and `merge` on an HnnExperiment (§4.6): one HNN per
// world on every core, in shards, and the shards' results put together.
#include "control/ExperimentRunner.h"
#include "control/hnn/HnnExperiment.h"
#include "datasources/worlds/NavigationWorld.h"
#include "framework/FWError.h"

#include <QDir>
#include <QJsonDocument>

#include <map>
#include <mutex>
#include <ostream>

namespace {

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

class HnnExperimentRunner : public ExperimentRunner {
public:
    QString experimentClass() const override { return QStringLiteral("HnnExperiment"); }
    QString summaryMetric() const override { return QStringLiteral("final_penalty"); }
    bool recordsData() const override { return false; }
    bool runsInShards() const override { return true; }

    // The report also lists every world's result ("worlds"), which merge reads.
    QJsonObject run(FWSerializable& object, const ExperimentRunOptions& options, std::ostream& err) const override {
            auto& experiment = static_cast<HnnExperiment&>(object);
            if (options.worlds > HnnExperiment::maximumWorlds || options.shards > HnnExperiment::maximumWorlds)
                throw FWError("experiment '" + experiment.name().toStdString() + "': at most " +
                              std::to_string(HnnExperiment::maximumWorlds) + " worlds or shards");
            HnnExperiment::RunOptions run;
        run.firstWorlds = options.worlds;
        run.shard = options.shard;
        run.shards = options.shards;
        run.threads = options.threads;
        if (!options.exportPolicy.isEmpty()) {
            const QDir dir(makeRunFolder(options.exportPolicy));
            const double noise = experiment.runSettings().evaluationNoise;
            const QString base = runFileStem(experiment.name());
            run.finished = [dir, noise, base](int index, const NavigationGraph& world, const HnnRunResult& result) {
                const QString file = dir.filePath(base + QStringLiteral("-world-%1.json").arg(index, 4, 10, QLatin1Char('0')));
                writeRunFile(file, policyJson(world, noise, result.policy));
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

    // Per experiment name, in the order the names first appear: the worlds
    // of every part in index order and the metrics recomputed over them
    // exactly as one run would (seconds: the sum over the parts), without
    // "shard". Throws FWError when a world is in two parts.
    QJsonArray merge(const std::vector<std::pair<QString, QJsonArray>>& parts) const override {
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
};

}  // namespace

REGISTER_EXPERIMENT_RUNNER(HnnExperimentRunner)
