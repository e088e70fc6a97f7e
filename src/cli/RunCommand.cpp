// run: the experiments of a setup, with their numbers.
#include "cli/CliCommands.h"

#include "cli/CliOptions.h"
#include "cli/HnnRunCommand.h"

#include "control/PendulumExperiment.h"
#include "control/hnn/HnnExperiment.h"
#include "framework/FWError.h"
#include "framework/FWSetupFile.h"
#include "storage/AtomicFile.h"

#include <QDir>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>

#include <limits>
#include <ostream>
#include <sstream>

namespace Cli {

namespace {
const char runUsage[] =
    "usage: fgcontrol-cli run SETUP.xml [--results OUT.json] [--experiment NAME] [--targets N]\n"
    "                         [--save TRAINED.xml] [--series DIR] [--quiet]\n"
    "                         [--worlds N] [--shard I/N] [--threads N] [--export-policy DIR]\n"
    "  Runs every experiment of the setup (or the one named) and writes\n"
    "  {\"experiments\": [{\"name\", \"type\", \"metrics\", ...}]} to OUT.json.\n"
    "  A PendulumExperiment explores the pendulum for training data if its trace is short,\n"
    "  trains, and evaluates the controller and the PID baseline. An HnnExperiment trains one\n"
    "  HNN per world with the exploration controller and measures path penalties (eq. 4.15);\n"
    "  its entry also lists every world's result (\"worlds\"), which `merge` reads.\n"
    "  --targets N   evaluate on the first N targets only (default: the setup's, 500)\n"
    "  --save FILE   save the trained setup (FILE and its .data)\n"
    "  --series DIR  write DIR/NAME-series.csv (per data step: seconds, target, angle, deviation,\n"
    "                command, and the PID's angle, deviation, command) and\n"
    "                DIR/NAME-field.csv (Fig. 3.6: the command inferred at speed 0 for a 24 x 24\n"
    "                grid of current and target angles) per experiment\n"
    "  --worlds N    HNN: run the first N worlds only, for a quick look\n"
    "  --shard I/N   HNN: run the worlds i with i % N == I (merge the shards' results with\n"
    "                `fgcontrol-cli merge`); the results do not depend on N\n"
    "  --threads N   HNN: worker threads (default: every core)\n"
    "  --export-policy DIR  HNN: per world, DIR/NAME-world-IIII.json with the world's \"next\"\n"
    "                table, the evaluation \"noise\" and the evaluation controller's \"policy\"\n"
    "                [position][destination][action] after training\n";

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
}

int runExperiments(const QStringList& args, std::ostream& out, std::ostream& err) {
    const ParsedOptions options = parseOptions(QStringLiteral("run"), args,
                                               {{QStringLiteral("--results"), OptionSpec::Kind::Value},
                                                {QStringLiteral("--experiment"), OptionSpec::Kind::Value},
                                                {QStringLiteral("--save"), OptionSpec::Kind::Value},
                                                {QStringLiteral("--series"), OptionSpec::Kind::Value},
                                                {QStringLiteral("--targets"), OptionSpec::Kind::Value},
                                                {QStringLiteral("--quiet"), OptionSpec::Kind::Flag},
                                                {QStringLiteral("--worlds"), OptionSpec::Kind::Value},
                                                {QStringLiteral("--shard"), OptionSpec::Kind::Value},
                                                {QStringLiteral("--threads"), OptionSpec::Kind::Value},
                                                {QStringLiteral("--export-policy"), OptionSpec::Kind::Value},
                                                {QStringLiteral("--no-data"), OptionSpec::Kind::Flag}});
    if (options.helpRequested()) {
        out << runUsage;
        return exitOk;
    }
    if (options.positional().size() != 1) {
        err << "fgcontrol-cli run: needs exactly one SETUP.xml (fgcontrol-cli run --help shows the usage)\n";
        return exitBadInput;
    }
    const QString setup = options.positional().front();
    const QString results = options.value(QStringLiteral("--results"));
    const QString only = options.value(QStringLiteral("--experiment"));
    const QString saveAs = options.value(QStringLiteral("--save"));
    const QString series = options.value(QStringLiteral("--series"));
    for (const char* name : {"--results", "--save", "--series", "--experiment", "--export-policy"})
        if (options.has(QLatin1String(name)) && options.value(QLatin1String(name)).isEmpty())
            throwBadValue(QLatin1String(name), "", name == std::string("--experiment") ? "a name" : "a file name");
    const int targets = options.has(QStringLiteral("--targets"))
                            ? static_cast<int>(parseIntegerValue(QStringLiteral("--targets"),
                                                                 options.text(QStringLiteral("--targets")), 1,
                                                                 std::numeric_limits<int>::max(), "a positive integer"))
                            : -1;
    const bool quiet = options.has(QStringLiteral("--quiet"));
    HnnRunOptions hnn;
    hnn.quiet = quiet;
    hnn.exportPolicy = options.value(QStringLiteral("--export-policy"));
    if (options.has(QStringLiteral("--worlds")))
        hnn.worlds = static_cast<int>(parseIntegerValue(QStringLiteral("--worlds"), options.text(QStringLiteral("--worlds")),
                                                        1, HnnExperiment::maximumWorlds, "a positive integer"));
    if (options.has(QStringLiteral("--threads")))
        hnn.threads = static_cast<int>(parseIntegerValue(QStringLiteral("--threads"),
                                                         options.text(QStringLiteral("--threads")), 1, 1024,
                                                         "a number of threads in [1, 1024]"));
    if (options.has(QStringLiteral("--shard"))) parseShard(options.value(QStringLiteral("--shard")), hnn.shard, hnn.shards);
    std::unique_ptr<FWRoot> root = openSetup(setup, options.has(QStringLiteral("--no-data")), QString(), err).root;

    std::vector<PendulumExperiment*> experiments;
    for (FWSerializable* s : root->findByType(QStringLiteral("PendulumExperiment")))
        if (only.isEmpty() || s->name() == only) experiments.push_back(static_cast<PendulumExperiment*>(s));
    std::vector<HnnExperiment*> hnnExperiments;
    for (FWSerializable* s : root->findByType(QStringLiteral("HnnExperiment")))
        if (only.isEmpty() || s->name() == only) hnnExperiments.push_back(static_cast<HnnExperiment*>(s));
    if (experiments.empty() && hnnExperiments.empty()) {
        err << "fgcontrol-cli run: " << setup.toStdString()
            << (only.isEmpty() ? ": the setup holds no PendulumExperiment or HnnExperiment\n"
                               : ": no experiment named '" + only.toStdString() + "'\n");
        return exitBadInput;
    }

    QJsonArray reports;
    std::string summary;
    for (PendulumExperiment* e : experiments) {
        if (targets > 0 && e->evaluation()) e->evaluation()->setTargetCount(targets);
        if (!quiet) err << "== " << e->name().toStdString() << "\n";
        try {
            e->run([&](const QString& line) {
                if (!quiet) err << "   " << line.toStdString() << "\n";
            });
        } catch (const FWError& error) {
            FWError::Location where;
            where.file = setup.toStdString();
            if (saveAs.isEmpty()) throw error.within(where);
            // A failed run (a dead device) keeps what it recorded: --save
            // still writes it, and the one-line error says so.
            std::string saved = "; the setup with the data recorded so far is saved as " + saveAs.toStdString();
            try {
                FWSetupFile::save(*root, saveAs, FWSetupFile::dataPathFor(saveAs));
            } catch (const FWError& saving) {
                saved = "; saving the setup failed too: " + std::string(saving.what());
            }
            throw FWError(error.problem() + saved, error.where()).within(where);
        }
        if (!series.isEmpty()) {
            if (!QDir().mkpath(series)) {
                err << "fgcontrol-cli run: " << series.toStdString() << ": cannot create the directory\n";
                return exitBadInput;
            }
            const QDir dir(series);
            QString base = e->name();
            base.replace(QLatin1Char(' '), QLatin1Char('_'));
            writeText(dir.filePath(base + QStringLiteral("-series.csv")), seriesCsv(*e));
            writeText(dir.filePath(base + QStringLiteral("-field.csv")), fieldCsv(*e));
        }
        QJsonObject report;
        report[QStringLiteral("name")] = e->name();
        report[QStringLiteral("type")] = e->experimentType();
        report[QStringLiteral("metrics")] = e->metrics();
        reports.append(report);
        // Printed only once every file is written: a failed write leaves
        // nothing on stdout that looks like a result.
        std::ostringstream line;
        line << e->name().toStdString() << "\taverage_angle_deviation_deg\t"
             << e->metrics().value(QStringLiteral("average_angle_deviation_deg")).toDouble() << "\n";
        summary += line.str();
    }
    for (HnnExperiment* e : hnnExperiments) {
        if (!quiet) err << "== " << e->name().toStdString() << "\n";
        QJsonObject report;
        try {
            report = runHnnExperiment(*e, hnn, err);
        } catch (const FWError& error) {
            FWError::Location where;
            where.file = setup.toStdString();
            throw error.within(where);
        }
        reports.append(report);
        std::ostringstream line;
        line << e->name().toStdString() << "\tfinal_penalty\t"
             << e->metrics().value(QStringLiteral("final_penalty")).toDouble() << "\n";
        summary += line.str();
    }
    if (!results.isEmpty()) {
        QJsonObject top;
        top[QStringLiteral("experiments")] = reports;
        writeText(results, QJsonDocument(top).toJson(QJsonDocument::Indented));
    }
    if (!saveAs.isEmpty()) FWSetupFile::save(*root, saveAs, FWSetupFile::dataPathFor(saveAs));
    out << summary;
    return exitOk;
}

}  // namespace Cli
