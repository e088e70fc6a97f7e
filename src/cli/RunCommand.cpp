// run: the experiments of a setup, with their numbers.
#include "cli/CliCommands.h"

#include "control/PendulumExperiment.h"
#include "framework/FWError.h"
#include "framework/FWSetupFile.h"

#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QSaveFile>

#include <ostream>

namespace Cli {

namespace {
const char runUsage[] =
    "usage: fgcontrol-cli run SETUP.xml [--results OUT.json] [--experiment NAME] [--targets N]\n"
    "                         [--save TRAINED.xml] [--quiet]\n"
    "  Runs every PendulumExperiment of the setup (or the one named): explores the pendulum for\n"
    "  training data if its trace is short, trains, evaluates the controller and the PID baseline,\n"
    "  and writes {\"experiments\": [{\"name\", \"type\", \"metrics\"}]} to OUT.json.\n"
    "  --targets N   evaluate on the first N targets only (default: the setup's, 500)\n"
    "  --save FILE   save the trained setup (FILE and its .data)\n";
}

int runExperiments(const QStringList& args, std::ostream& out, std::ostream& err) {
    QString setup, results, only, saveAs;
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
            throw error.within(where);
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
