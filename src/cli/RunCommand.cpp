// run: the experiments of a setup, with their numbers.
#include "cli/CliCommands.h"

#include "control/PendulumExperiment.h"
#include "framework/FWError.h"
#include "framework/FWSetupFile.h"

#include <QDir>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QSaveFile>

#include <ostream>

namespace Cli {

namespace {
const char runUsage[] =
    "usage: fgcontrol-cli run SETUP.xml [--results OUT.json] [--experiment NAME] [--targets N]\n"
    "                         [--save TRAINED.xml] [--series DIR] [--quiet]\n"
    "  Runs every PendulumExperiment of the setup (or the one named): explores the pendulum for\n"
    "  training data if its trace is short, trains, evaluates the controller and the PID baseline,\n"
    "  and writes {\"experiments\": [{\"name\", \"type\", \"metrics\"}]} to OUT.json.\n"
    "  --targets N   evaluate on the first N targets only (default: the setup's, 500)\n"
    "  --save FILE   save the trained setup (FILE and its .data)\n"
    "  --series DIR  write DIR/NAME-series.csv (per data step: seconds, target, angle, deviation,\n"
    "                command, and the PID's angle, deviation, command) and\n"
    "                DIR/NAME-field.csv (Fig. 3.6: the command inferred at speed 0 for a 24 x 24\n"
    "                grid of current and target angles) per experiment\n";

bool writeText(const QString& path, const QByteArray& text, std::ostream& err) {
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly) || file.write(text) != text.size() || !file.commit()) {
        err << "fgcontrol-cli run: " << path.toStdString() << ": cannot write: " << file.errorString().toStdString()
            << "\n";
        return false;
    }
    return true;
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
    QString setup, results, only, saveAs, series;
    int targets = -1;
    bool quiet = false;
    for (int i = 0; i < args.size(); ++i) {
        const QString& a = args[i];
        auto value = [&](QString& into) {
            if (i + 1 >= args.size()) return false;
            into = args[++i];
            return true;
        };
        if (a == QLatin1String("--help")) {
            out << runUsage;
            return exitOk;
        } else if (a == QLatin1String("--results")) {
            if (!value(results)) break;
        } else if (a == QLatin1String("--experiment")) {
            if (!value(only)) break;
        } else if (a == QLatin1String("--save")) {
            if (!value(saveAs)) break;
        } else if (a == QLatin1String("--series")) {
            if (!value(series)) break;
        } else if (a == QLatin1String("--targets")) {
            QString t;
            bool ok = false;
            if (value(t)) targets = t.toInt(&ok);
            if (!ok || targets < 1) {
                err << "fgcontrol-cli run: --targets needs a positive integer\n";
                return exitBadInput;
            }
        } else if (a == QLatin1String("--quiet")) {
            quiet = true;
        } else if (setup.isEmpty() && !a.startsWith(QLatin1String("--"))) {
            setup = a;
        } else {
            err << "fgcontrol-cli run: unexpected argument '" << a.toStdString() << "'\n" << runUsage;
            return exitBadInput;
        }
    }
    if (setup.isEmpty()) {
        err << runUsage;
        return exitBadInput;
    }
    const QString data = FWSetupFile::dataPathFor(setup);
    std::unique_ptr<FWRoot> root = FWSetupFile::load(setup, QFileInfo::exists(data) ? data : QString());

    std::vector<PendulumExperiment*> experiments;
    for (FWSerializable* s : root->findByType(QStringLiteral("PendulumExperiment")))
        if (only.isEmpty() || s->name() == only) experiments.push_back(static_cast<PendulumExperiment*>(s));
    if (experiments.empty()) {
        err << "fgcontrol-cli run: " << setup.toStdString()
            << (only.isEmpty() ? ": the setup holds no PendulumExperiment\n"
                               : ": no experiment named '" + only.toStdString() + "'\n");
        return exitBadInput;
    }

    QJsonArray reports;
    for (PendulumExperiment* e : experiments) {
        if (targets > 0 && e->evaluation) e->evaluation->targetCount = targets;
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
            if (!writeText(dir.filePath(base + QStringLiteral("-series.csv")), seriesCsv(*e), err) ||
                !writeText(dir.filePath(base + QStringLiteral("-field.csv")), fieldCsv(*e), err))
                return exitBadInput;
        }
        QJsonObject report;
        report[QStringLiteral("name")] = e->name();
        report[QStringLiteral("type")] = e->experimentType;
        report[QStringLiteral("metrics")] = e->metrics();
        reports.append(report);
        out << e->name().toStdString() << "\taverage_angle_deviation_deg\t"
            << e->metrics().value(QStringLiteral("average_angle_deviation_deg")).toDouble() << "\n";
    }
    if (!results.isEmpty()) {
        QJsonObject top;
        top[QStringLiteral("experiments")] = reports;
        QSaveFile file(results);
        const QByteArray json = QJsonDocument(top).toJson(QJsonDocument::Indented);
        if (!file.open(QIODevice::WriteOnly) || file.write(json) != json.size() || !file.commit()) {
            err << "fgcontrol-cli run: " << results.toStdString() << ": cannot write: " << file.errorString().toStdString()
                << "\n";
            return exitBadInput;
        }
    }
    if (!saveAs.isEmpty()) FWSetupFile::save(*root, saveAs, FWSetupFile::dataPathFor(saveAs));
    return exitOk;
}

}  // namespace Cli
