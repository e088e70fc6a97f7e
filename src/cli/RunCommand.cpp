// run: the experiments of a setup, with their numbers.
#include "cli/CliCommands.h"

#include "cli/CliOptions.h"
#include "cli/MpiWorld.h"

#include "control/ExperimentRunner.h"
#include "framework/FWError.h"
#include "framework/FWPluginHost.h"
#include "framework/FWSetupFile.h"

#include <QJsonArray>
#include <QJsonDocument>

#include <algorithm>
#include <limits>
#include <memory>
#include <ostream>
#include <sstream>
#include <thread>

namespace Cli {

namespace {
const char runUsage[] =
    "usage: fgcontrol-cli run SETUP.xml [--results OUT.json] [--experiment NAME] [--targets N]\n"
    "                         [--save TRAINED.xml] [--series DIR] [--quiet]\n"
    "                         [--worlds N] [--shard I/N] [--threads N] [--export-policy DIR]\n"
    "                         [--export-trials FILE.csv]\n"
    "  Runs every experiment of the setup (or the one named) and writes\n"
    "  {\"experiments\": [{\"name\", \"type\", \"metrics\", ...}]} to OUT.json.\n"
    "  A PendulumExperiment explores the pendulum for training data if its trace is short,\n"
    "  trains, and evaluates the controller and the PID baseline. An HnnExperiment trains one\n"
    "  HNN per world with the exploration controller and measures path penalties (eq. 4.15);\n"
    "  its entry also lists every world's result (\"worlds\"), which `merge` reads. A\n"
    "  KatanaExperiment records reaching movements if the arm's trace is short, trains the\n"
    "  kinematics graph with EM, and evaluates the controller and the KDL baseline.\n"
    "  --targets N   evaluate on the first N targets only (default: the setup's: 500 pendulum\n"
    "                angles, 200 arm positions)\n"
    "  --save FILE   save the trained setup (FILE and its .data)\n"
    "  --series DIR  write DIR/NAME-series.csv (per data step: seconds, target, angle, deviation,\n"
    "                command, and the PID's angle, deviation, command) and\n"
    "                DIR/NAME-field.csv (Fig. 3.6: the command inferred at speed 0 for a 24 x 24\n"
    "                grid of current and target angles) per experiment; for an arm,\n"
    "                DIR/NAME-trace.csv and NAME-trace-kdl.csv (per control call: seconds,\n"
    "                target, distance_mm; the controller's and the KDL baseline's)\n"
    "  --export-trials FILE.csv  Katana: one row per target (target_x,target_y,target_z,\n"
    "                a1,a2,a3,a4,x,y,z,stopped_early; radians, mm), the baseline's in FILE-kdl.csv\n"
    "  --worlds N    HNN: run the first N worlds only, for a quick look\n"
    "  --shard I/N   HNN: run the worlds i with i % N == I (merge the shards' results with\n"
    "                `fgcontrol-cli merge`); the results do not depend on N\n"
    "  --threads N   HNN: worker threads (default: every core)\n"
    "  --export-policy DIR  HNN: per world, DIR/NAME-world-IIII.json with the world's \"next\"\n"
    "                table, the evaluation \"noise\" and the evaluation controller's \"policy\"\n"
    "                [position][destination][action] after training\n"
    "  Many machines: `mpirun -np N fgcontrol-cli run SETUP.xml --results OUT.json` (a build with\n"
    "  MPI): rank r runs the HNN worlds of shard r/N (with --shard I/M: shard I + r*M of M*N),\n"
    "  rank 0 merges every rank's worlds as `merge` does, runs the pendulum experiments and\n"
    "  writes OUT.json; the other ranks print only their progress. --threads: per rank (default:\n"
    "  the machine's cores shared among its ranks); each rank writes the --export-policy files of\n"
    "  its own worlds into DIR on its machine.\n";

// "I/N" with 0 <= I < N; throws the CLI's bad-value error otherwise.
void parseShard(const QString& text, int& shard, int& shards) {
    const QStringList parts = text.split(QLatin1Char('/'));
    if (parts.size() != 2) throwBadValue(QStringLiteral("--shard"), text.toStdString(), "I/N with 0 <= I < N");
    shards = static_cast<int>(parseIntegerValue(QStringLiteral("--shard"), parts[1].toStdString(), 1,
                                                maximumExperimentShards, "I/N with 0 <= I < N"));
    shard = static_cast<int>(parseIntegerValue(QStringLiteral("--shard"), parts[0].toStdString(), 0, shards - 1,
                                               "I/N with 0 <= I < N"));
}

const std::vector<OptionSpec> runOptions = {{QStringLiteral("--results"), OptionSpec::Kind::Value},
                                            {QStringLiteral("--experiment"), OptionSpec::Kind::Value},
                                            {QStringLiteral("--save"), OptionSpec::Kind::Value},
                                            {QStringLiteral("--series"), OptionSpec::Kind::Value},
                                            {QStringLiteral("--targets"), OptionSpec::Kind::Value},
                                            {QStringLiteral("--quiet"), OptionSpec::Kind::Flag},
                                            {QStringLiteral("--worlds"), OptionSpec::Kind::Value},
                                            {QStringLiteral("--shard"), OptionSpec::Kind::Value},
                                            {QStringLiteral("--threads"), OptionSpec::Kind::Value},
                                            {QStringLiteral("--export-policy"), OptionSpec::Kind::Value},
                                            {QStringLiteral("--export-trials"), OptionSpec::Kind::Value},
                                            {QStringLiteral("--no-data"), OptionSpec::Kind::Flag}};

// What `run` was asked to do.
struct RunRequest {
    QString setup, results, only, saveAs, series;
    int targets = -1;
    bool noData = false, threadsGiven = false;
    ExperimentRunOptions run;
};

RunRequest parseRequest(const ParsedOptions& options) {
    if (options.positional().size() != 1)
        throw FWError("needs exactly one SETUP.xml (fgcontrol-cli run --help shows the usage)");
    RunRequest r;
    r.setup = options.positional().front();
    r.results = options.value(QStringLiteral("--results"));
    r.only = options.value(QStringLiteral("--experiment"));
    r.saveAs = options.value(QStringLiteral("--save"));
    r.series = options.value(QStringLiteral("--series"));
    for (const char* name : {"--results", "--save", "--series", "--experiment", "--export-policy", "--export-trials"})
        if (options.has(QLatin1String(name)) && options.value(QLatin1String(name)).isEmpty())
            throwBadValue(QLatin1String(name), "", name == std::string("--experiment") ? "a name" : "a file name");
    if (options.has(QStringLiteral("--targets")))
        r.targets = static_cast<int>(parseIntegerValue(QStringLiteral("--targets"), options.text(QStringLiteral("--targets")),
                                                       1, std::numeric_limits<int>::max(), "a positive integer"));
    r.noData = options.has(QStringLiteral("--no-data"));
    r.run.quiet = options.has(QStringLiteral("--quiet"));
    r.run.targets = r.targets;
    r.run.series = r.series;
    r.run.exportPolicy = options.value(QStringLiteral("--export-policy"));
    r.run.exportTrials = options.value(QStringLiteral("--export-trials"));
    if (options.has(QStringLiteral("--worlds")))
        r.run.worlds = static_cast<int>(parseIntegerValue(QStringLiteral("--worlds"), options.text(QStringLiteral("--worlds")),
                                                          1, maximumExperimentShards, "a positive integer"));
    r.threadsGiven = options.has(QStringLiteral("--threads"));
    if (r.threadsGiven)
        r.run.threads = static_cast<int>(parseIntegerValue(QStringLiteral("--threads"),
                                                           options.text(QStringLiteral("--threads")), 1, 1024,
                                                           "a number of threads in [1, 1024]"));
    if (options.has(QStringLiteral("--shard")))
        parseShard(options.value(QStringLiteral("--shard")), r.run.shard, r.run.shards);
    return r;
}

// One experiment of the setup and how to run it.
struct Experiment {
    FWSerializable* object;
    const ExperimentRunner* runner;
};

// The setup and the experiments to run in it: those run whole first, then
// those run in shards, each group in the setup's order.
struct LoadedSetup {
    std::unique_ptr<FWRoot> root;
    std::vector<Experiment> whole, sharded;
};

LoadedSetup loadSetup(const RunRequest& r, std::ostream& notes) {
    LoadedSetup s;
    s.root = openSetup(r.setup, r.noData, QString(), notes).root;
    QStringList known;
    for (const ExperimentRunner* runner : ExperimentRunners::instance().all()) {
        known << runner->experimentClass();
        for (FWSerializable* o : s.root->findByType(runner->experimentClass()))
            if (r.only.isEmpty() || o->name() == r.only)
                (runner->runsInShards() ? s.sharded : s.whole).push_back({o, runner});
    }
    if (s.whole.empty() && s.sharded.empty()) {
        if (!r.only.isEmpty()) throw FWError(r.setup.toStdString() + ": no experiment named '" + r.only.toStdString() + "'");
        // Name every experiment class there is, also those of plugins the
        // setup did not need.
        FWPluginHost::instance().loadRemaining();
        known.clear();
        for (const ExperimentRunner* runner : ExperimentRunners::instance().all()) known << runner->experimentClass();
        throw FWError(r.setup.toStdString() + ": the setup holds no " +
                      (known.isEmpty() ? std::string("experiment (no loaded module provides one; see fgcontrol-cli plugins)")
                                       : known.join(QStringLiteral(", ")).toStdString()));
    }
    return s;
}

// A run that failed (a dead device) keeps what it recorded: with --save the
// setup is still written, and the one-line error says so. Always throws,
// with the setup's file as the place.
[[noreturn]] void rethrowKeepingRecordedData(const FWError& error, const RunRequest& r, FWRoot& root) {
    FWError::Location where;
    where.file = r.setup.toStdString();
    if (r.saveAs.isEmpty()) throw error.within(where);
    std::string saved = "; the setup with the data recorded so far is saved as " + r.saveAs.toStdString();
    try {
        FWSetupFile::save(root, r.saveAs, FWSetupFile::dataPathFor(r.saveAs));
    } catch (const FWError& saving) {
        saved = "; saving the setup failed too: " + std::string(saving.what());
    }
    throw FWError(error.problem() + saved, error.where()).within(where);
}

QJsonObject runOne(const Experiment& e, const RunRequest& r, const ExperimentRunOptions& options, FWRoot& root,
                   std::ostream& err) {
    if (!options.quiet && options.logPrefix.isEmpty()) err << "== " << e.object->name().toStdString() << "\n";
    try {
        return e.runner->run(*e.object, options, err);
    } catch (const FWError& error) {
        if (e.runner->recordsData()) rethrowKeepingRecordedData(error, r, root);
        FWError::Location where;
        where.file = r.setup.toStdString();
        throw error.within(where);
    }
}

// A report and the runner that made it (for its summary line).
using Reports = std::vector<std::pair<QJsonObject, const ExperimentRunner*>>;

// Writes --results and --save, then prints the summary: a failed write
// leaves nothing on stdout that looks like a result.
int finish(const RunRequest& r, FWRoot& root, const Reports& reports, std::ostream& out) {
    if (!r.results.isEmpty()) {
        QJsonArray list;
        for (const auto& [report, runner] : reports) list.append(report);
        QJsonObject top;
        top[QStringLiteral("experiments")] = list;
        writeRunFile(r.results, QJsonDocument(top).toJson(QJsonDocument::Indented));
    }
    if (!r.saveAs.isEmpty()) FWSetupFile::save(root, r.saveAs, FWSetupFile::dataPathFor(r.saveAs));
    for (const auto& [report, runner] : reports) out << summaryLine(report, *runner);
    return exitOk;
}

int runInOneProcess(const ParsedOptions& options, std::ostream& out, std::ostream& err) {
    const RunRequest r = parseRequest(options);
    LoadedSetup s = loadSetup(r, err);
    Reports reports;
    for (const Experiment& e : s.whole) reports.emplace_back(runOne(e, r, r.run, *s.root, err), e.runner);
    for (const Experiment& e : s.sharded) reports.emplace_back(runOne(e, r, r.run, *s.root, err), e.runner);
    return finish(r, *s.root, reports, out);
}

std::string oneLineError(const std::exception& e) {
    if (dynamic_cast<const std::bad_alloc*>(&e)) return "out of memory";
    if (dynamic_cast<const FWError*>(&e)) return e.what();
    return FWError::oneLine(e.what());
}

// Under mpirun: rank r of N runs shard r of N of every HNN experiment (of
// shard I/N: shard I + r N of N N'), every rank's part goes to rank 0, which
// merges them as `merge` does, then runs the pendulum experiments and writes
// the results; the other ranks write and print nothing but their progress.
// A failure on any rank before the gathering reaches rank 0 with the parts,
// which prints the first one; then every rank exits with 2.
int runOnRanks(const QStringList& args, std::ostream& out, std::ostream& err, MpiWorld& world) {
    const int rank = world.rank(), size = world.size();
    const std::string ofRanks = " of " + std::to_string(size);
    std::ostream nowhere(nullptr);
    RunRequest r;
    LoadedSetup s;
    QJsonObject part;
    try {
        const ParsedOptions options = parseOptions(QStringLiteral("run"), args, runOptions);
        if (options.helpRequested()) {  // the same words on every rank
            if (rank == 0) out << runUsage;
            return exitOk;
        }
        r = parseRequest(options);
        ExperimentRunOptions shard = r.run;
        const long long shards = static_cast<long long>(r.run.shards) * size;
        if (shards > maximumExperimentShards)
            throw FWError("--shard " + std::to_string(r.run.shard) + "/" + std::to_string(r.run.shards) + " on " +
                          std::to_string(size) + " ranks makes more than " + std::to_string(maximumExperimentShards) +
                          " shards");
        shard.shard = r.run.shard + r.run.shards * rank;
        shard.shards = static_cast<int>(shards);
        // The ranks on one machine share its cores.
        if (!r.threadsGiven)
            shard.threads = std::max(1, static_cast<int>(std::thread::hardware_concurrency()) / std::max(1, world.localSize()));
        shard.logPrefix = QStringLiteral("rank %1: ").arg(rank);
        s = loadSetup(r, rank == 0 ? err : nowhere);
        QJsonArray reports;
        for (const Experiment& e : s.sharded) {
            if (!r.run.quiet && rank == 0) err << "== " << e.object->name().toStdString() << " (" << size << " ranks)\n";
            reports.append(runOne(e, r, shard, *s.root, err));
        }
        part[QStringLiteral("experiments")] = reports;
    } catch (const std::exception& e) {
        part = QJsonObject();
        part[QStringLiteral("error")] = QString::fromStdString(oneLineError(e));
    } catch (...) {
        part = QJsonObject();
        part[QStringLiteral("error")] = QStringLiteral("an unknown error");
    }
    const std::vector<std::string> parts =
        world.gatherAtRoot(QJsonDocument(part).toJson(QJsonDocument::Compact).toStdString());

    std::string failure;
    Reports merged;
    if (rank == 0) {
        std::vector<std::pair<QString, QJsonArray>> named;
        for (int i = 0; i < size && failure.empty(); ++i) {
            const QJsonObject p = QJsonDocument::fromJson(QByteArray::fromStdString(parts[static_cast<std::size_t>(i)])).object();
            if (p.contains(QStringLiteral("error")))
                failure = "rank " + std::to_string(i) + ofRanks + ": " + p.value(QStringLiteral("error")).toString().toStdString();
            else if (!p.value(QStringLiteral("experiments")).isArray())
                failure = "rank " + std::to_string(i) + ofRanks + ": sent no report";
            else
                named.emplace_back(QStringLiteral("rank %1").arg(i), p.value(QStringLiteral("experiments")).toArray());
        }
        if (failure.empty()) {
            try {
                for (const ExperimentRunner* runner : ExperimentRunners::instance().all())
                    if (runner->runsInShards())
                        for (const QJsonValue& report : runner->merge(named)) merged.emplace_back(report.toObject(), runner);
            } catch (const std::exception& e) {
                failure = oneLineError(e);
            }
        }
        if (!failure.empty()) err << "fgcontrol-cli run: " << failure << "\n";
    }
    const int status = world.shareFromRoot(failure.empty() ? exitOk : exitBadInput);
    if (rank != 0 || status != exitOk) return status;

    // Rank 0 alone from here: a failure ends it with 2 (and so mpirun).
    Reports reports;
    for (const Experiment& e : s.whole) reports.emplace_back(runOne(e, r, r.run, *s.root, err), e.runner);
    for (auto& [report, runner] : merged) {
        if (r.run.shards > 1) report[QStringLiteral("shard")] = QStringLiteral("%1/%2").arg(r.run.shard).arg(r.run.shards);
        reports.emplace_back(report, runner);
    }
    return finish(r, *s.root, reports, out);
}

}  // namespace

std::string summaryLine(const QJsonObject& report, const ExperimentRunner& runner) {
    const QString metric = runner.summaryMetric();
    std::ostringstream line;
    line << report.value(QStringLiteral("name")).toString().toStdString() << "\t" << metric.toStdString() << "\t"
         << report.value(QStringLiteral("metrics")).toObject().value(metric).toDouble() << "\n";
    return line.str();
}

int runExperimentsAmong(const QStringList& args, std::ostream& out, std::ostream& err, MpiWorld& world) {
    if (world.size() > 1) return runOnRanks(args, out, err, world);
    const ParsedOptions options = parseOptions(QStringLiteral("run"), args, runOptions);
    if (options.helpRequested()) {
        out << runUsage;
        return exitOk;
    }
    return runInOneProcess(options, out, err);
}

int runExperiments(const QStringList& args, std::ostream& out, std::ostream& err) {
    const MpiLaunch launch = mpiLaunchFromEnvironment();
    MpiWorld& world = processWorld();
    if (world.size() == 1 && launch.size > 1) {
        // Several copies that cannot talk to each other would each run every world.
        if (launch.rank == 0)
            err << "fgcontrol-cli run: started by mpirun as " << launch.size << " processes, but " << whyNoMpiWorld()
                << "\n";
        return exitBadInput;
    }
    return runExperimentsAmong(args, out, err, world);
}

}  // namespace Cli
