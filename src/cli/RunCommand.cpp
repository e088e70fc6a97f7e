// run: the experiments of a setup, with their numbers.
#include "cli/CliCommands.h"

#include "cli/CliOptions.h"
#include "cli/HnnRunCommand.h"
#include "cli/KatanaRunCommand.h"
#include "cli/MpiWorld.h"

#include "control/PendulumExperiment.h"
#include "control/hnn/HnnExperiment.h"
#include "control/katana/KatanaExperiment.h"
#include "framework/FWError.h"
#include "framework/FWSetupFile.h"
#include "storage/AtomicFile.h"

#include <QDir>
#include <QFileInfo>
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

void writeText(const QString& path, const QByteArray& text) {
    writeFileAtomically(path.toStdString(), std::string_view(text.constData(), static_cast<std::size_t>(text.size())));
}

QByteArray seriesCsv(const PendulumExperiment& e) {
    const PendulumEvaluation::Result& c = e.controllerResult();
    const PendulumEvaluation::Result& p = e.pidResult();
    const bool pid = p.seconds.size() == c.seconds.size();
    QByteArray out = "seconds,target_deg,angle_deg,deviation_deg,command";
    out += pid ? ",pid_angle_deg,pid_deviation_deg,pid_command\n" : "\n";
    for (std::size_t i = 0; i < c.seconds.size(); ++i) {
        out += QByteArray::number(c.seconds[i], 'f', 3) + ',' + QByteArray::number(c.targets[i], 'f', 3) + ',' +
               QByteArray::number(c.angles[i], 'f', 3) + ',' + QByteArray::number(c.deviations[i], 'f', 3) + ',' +
               QByteArray::number(c.commands[i], 'f', 4);
        if (pid)
            out += ',' + QByteArray::number(p.angles[i], 'f', 3) + ',' + QByteArray::number(p.deviations[i], 'f', 3) +
                   ',' + QByteArray::number(p.commands[i], 'f', 4);
        out += '\n';
    }
    return out;
}

QByteArray fieldCsv(PendulumExperiment& e) {
    QByteArray out = "angle_deg,target_deg,command,default\n";
    for (const PendulumExperiment::FieldSample& f : e.vectorField(24))
        out += QByteArray::number(f.angleDegrees, 'f', 3) + ',' + QByteArray::number(f.targetDegrees, 'f', 3) + ',' +
               QByteArray::number(f.command, 'f', 4) + ',' + (f.isDefault ? "1" : "0") + '\n';
    return out;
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
    bool quiet = false, noData = false, threadsGiven = false;
    HnnRunOptions hnn;
    KatanaRunOptions katana;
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
    r.quiet = options.has(QStringLiteral("--quiet"));
    r.noData = options.has(QStringLiteral("--no-data"));
    r.hnn.quiet = r.quiet;
    r.hnn.exportPolicy = options.value(QStringLiteral("--export-policy"));
    r.katana.exportTrials = options.value(QStringLiteral("--export-trials"));
    r.katana.series = r.series;
    r.katana.targets = r.targets;
    r.katana.quiet = r.quiet;
    if (options.has(QStringLiteral("--worlds")))
        r.hnn.worlds = static_cast<int>(parseIntegerValue(QStringLiteral("--worlds"), options.text(QStringLiteral("--worlds")),
                                                          1, HnnExperiment::maximumWorlds, "a positive integer"));
    r.threadsGiven = options.has(QStringLiteral("--threads"));
    if (r.threadsGiven)
        r.hnn.threads = static_cast<int>(parseIntegerValue(QStringLiteral("--threads"),
                                                           options.text(QStringLiteral("--threads")), 1, 1024,
                                                           "a number of threads in [1, 1024]"));
    if (options.has(QStringLiteral("--shard"))) parseShard(options.value(QStringLiteral("--shard")), r.hnn.shard, r.hnn.shards);
    return r;
}

// The setup and the experiments to run in it.
struct LoadedSetup {
    std::unique_ptr<FWRoot> root;
    std::vector<PendulumExperiment*> pendulum;
    std::vector<HnnExperiment*> hnn;
    std::vector<KatanaExperiment*> katana;
};

LoadedSetup loadSetup(const RunRequest& r, std::ostream& notes) {
    LoadedSetup s;
    s.root = openSetup(r.setup, r.noData, QString(), notes).root;
    for (FWSerializable* o : s.root->findByType(QStringLiteral("PendulumExperiment")))
        if (r.only.isEmpty() || o->name() == r.only) s.pendulum.push_back(static_cast<PendulumExperiment*>(o));
    for (FWSerializable* o : s.root->findByType(QStringLiteral("HnnExperiment")))
        if (r.only.isEmpty() || o->name() == r.only) s.hnn.push_back(static_cast<HnnExperiment*>(o));
    for (FWSerializable* o : s.root->findByType(QStringLiteral("KatanaExperiment")))
        if (r.only.isEmpty() || o->name() == r.only) s.katana.push_back(static_cast<KatanaExperiment*>(o));
    if (s.pendulum.empty() && s.hnn.empty() && s.katana.empty())
        throw FWError(r.setup.toStdString() +
                      (r.only.isEmpty() ? ": the setup holds no PendulumExperiment, HnnExperiment or KatanaExperiment"
                                        : ": no experiment named '" + r.only.toStdString() + "'"));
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

// Runs one pendulum experiment, writes its --series files and returns its report.
QJsonObject runPendulum(PendulumExperiment& e, const RunRequest& r, FWRoot& root, std::ostream& err) {
    if (r.targets > 0 && e.evaluation()) e.evaluation()->setTargetCount(r.targets);
    if (!r.quiet) err << "== " << e.name().toStdString() << "\n";
    try {
        e.run([&](const QString& line) {
            if (!r.quiet) err << "   " << line.toStdString() << "\n";
        });
    } catch (const FWError& error) {
        rethrowKeepingRecordedData(error, r, root);
    }
    if (!r.series.isEmpty()) {
        if (!QDir().mkpath(r.series)) throw FWError(r.series.toStdString() + ": cannot create the directory");
        const QDir dir(r.series);
        QString base = e.name();
        base.replace(QLatin1Char(' '), QLatin1Char('_'));
        writeText(dir.filePath(base + QStringLiteral("-series.csv")), seriesCsv(e));
        writeText(dir.filePath(base + QStringLiteral("-field.csv")), fieldCsv(e));
    }
    QJsonObject report;
    report[QStringLiteral("name")] = e.name();
    report[QStringLiteral("type")] = e.experimentType();
    report[QStringLiteral("metrics")] = e.metrics();
    return report;
}

QJsonObject runKatana(KatanaExperiment& e, const RunRequest& r, FWRoot& root, std::ostream& err) {
    try {
        return runKatanaExperiment(e, r.katana, err);
    } catch (const FWError& error) {
        rethrowKeepingRecordedData(error, r, root);
    }
}

QJsonObject runHnn(HnnExperiment& e, const RunRequest& r, const HnnRunOptions& hnn, std::ostream& err) {
    try {
        return runHnnExperiment(e, hnn, err);
    } catch (const FWError& error) {
        FWError::Location where;
        where.file = r.setup.toStdString();
        throw error.within(where);
    }
}

// The summary line of an experiment's report: NAME<TAB>METRIC<TAB>VALUE.
std::string summaryLine(const QJsonObject& report) {
    const bool hnn = report.contains(QStringLiteral("worlds"));
    const bool katana = report.value(QStringLiteral("type")).toString() == QLatin1String("katana");
    const char* metric = hnn ? "final_penalty" : katana ? "median_final_error_mm" : "average_angle_deviation_deg";
    std::ostringstream line;
    line << report.value(QStringLiteral("name")).toString().toStdString() << "\t" << metric << "\t"
         << report.value(QStringLiteral("metrics")).toObject().value(QLatin1String(metric)).toDouble() << "\n";
    return line.str();
}

// Writes --results and --save, then prints the summary: a failed write
// leaves nothing on stdout that looks like a result.
int finish(const RunRequest& r, FWRoot& root, const QJsonArray& reports, std::ostream& out) {
    if (!r.results.isEmpty()) {
        QJsonObject top;
        top[QStringLiteral("experiments")] = reports;
        writeText(r.results, QJsonDocument(top).toJson(QJsonDocument::Indented));
    }
    if (!r.saveAs.isEmpty()) FWSetupFile::save(root, r.saveAs, FWSetupFile::dataPathFor(r.saveAs));
    for (const QJsonValue& report : reports) out << summaryLine(report.toObject());
    return exitOk;
}

int runInOneProcess(const ParsedOptions& options, std::ostream& out, std::ostream& err) {
    const RunRequest r = parseRequest(options);
    LoadedSetup s = loadSetup(r, err);
    QJsonArray reports;
    for (PendulumExperiment* e : s.pendulum) reports.append(runPendulum(*e, r, *s.root, err));
    for (KatanaExperiment* e : s.katana) reports.append(runKatana(*e, r, *s.root, err));
    for (HnnExperiment* e : s.hnn) {
        if (!r.quiet) err << "== " << e->name().toStdString() << "\n";
        reports.append(runHnn(*e, r, r.hnn, err));
    }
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
        HnnRunOptions hnn = r.hnn;
        const long long shards = static_cast<long long>(r.hnn.shards) * size;
        if (shards > HnnExperiment::maximumWorlds)
            throw FWError("--shard " + std::to_string(r.hnn.shard) + "/" + std::to_string(r.hnn.shards) + " on " +
                          std::to_string(size) + " ranks makes more than " +
                          std::to_string(HnnExperiment::maximumWorlds) + " shards");
        hnn.shard = r.hnn.shard + r.hnn.shards * rank;
        hnn.shards = static_cast<int>(shards);
        // The ranks on one machine share its cores.
        if (!r.threadsGiven)
            hnn.threads = std::max(1, static_cast<int>(std::thread::hardware_concurrency()) / std::max(1, world.localSize()));
        hnn.logPrefix = QStringLiteral("rank %1: ").arg(rank);
        s = loadSetup(r, rank == 0 ? err : nowhere);
        QJsonArray reports;
        for (HnnExperiment* e : s.hnn) {
            if (!r.quiet && rank == 0) err << "== " << e->name().toStdString() << " (" << size << " ranks)\n";
            reports.append(runHnn(*e, r, hnn, err));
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
    QJsonArray merged;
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
                merged = mergeHnnReports(named);
            } catch (const std::exception& e) {
                failure = oneLineError(e);
            }
        }
        if (!failure.empty()) err << "fgcontrol-cli run: " << failure << "\n";
    }
    const int status = world.shareFromRoot(failure.empty() ? exitOk : exitBadInput);
    if (rank != 0 || status != exitOk) return status;

    // Rank 0 alone from here: a failure ends it with 2 (and so mpirun).
    QJsonArray reports;
    for (PendulumExperiment* e : s.pendulum) reports.append(runPendulum(*e, r, *s.root, err));
    for (KatanaExperiment* e : s.katana) reports.append(runKatana(*e, r, *s.root, err));
    for (const QJsonValue& v : merged) {
        QJsonObject report = v.toObject();
        if (r.hnn.shards > 1) report[QStringLiteral("shard")] = QStringLiteral("%1/%2").arg(r.hnn.shard).arg(r.hnn.shards);
        reports.append(report);
    }
    return finish(r, *s.root, reports, out);
}

}  // namespace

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
            err << "fgcontrol-cli run: started by mpirun as " << launch.size << " processes, but "
                << (mpiBuiltIn() ? "MPI is not initialised in this program"
                                 : "this fgcontrol-cli was built without MPI (install libopenmpi-dev and rebuild, or run "
                                   "shards with --shard I/N and `fgcontrol-cli merge`)")
                << "\n";
        return exitBadInput;
    }
    return runExperimentsAmong(args, out, err, world);
}

}  // namespace Cli
