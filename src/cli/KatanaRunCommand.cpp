// run: the Katana experiments (§3.7) and their files.
#include "cli/KatanaRunCommand.h"

#include "control/katana/KatanaExperiment.h"
#include "framework/FWError.h"
#include "storage/AtomicFile.h"

#include <QDir>
#include <QFileInfo>

#include <ostream>

namespace Cli {

namespace {
void writeText(const QString& path, const QByteArray& text) {
    writeFileAtomically(path.toStdString(), std::string_view(text.constData(), static_cast<std::size_t>(text.size())));
}

QByteArray number(double x, int decimals) { return QByteArray::number(x, 'f', decimals); }

// Figs. 3.22/3.23: per control call of every trial of one policy, the
// seconds since the evaluation began, the target's number and the tip's
// distance to it.
QByteArray traceCsv(const KatanaEvaluation::Result& r) {
    QByteArray out = "seconds,target,distance_mm\n";
    double offset = 0;
    for (std::size_t k = 0; k < r.trials.size(); ++k) {
        for (const KatanaEvaluation::Sample& s : r.trials[k].trace)
            out += number(offset + s.seconds, 3) + ',' + QByteArray::number(static_cast<qulonglong>(k + 1)) + ',' +
                   number(s.distance, 2) + '\n';
        if (!r.trials[k].trace.empty()) offset += r.trials[k].trace.back().seconds;  // the whole interval
    }
    return out;
}
}  // namespace

QByteArray trialsCsv(const KatanaEvaluation::Result& result) {
    QByteArray out = "target_x,target_y,target_z,a1,a2,a3,a4,x,y,z,stopped_early\n";
    for (const KatanaEvaluation::Trial& t : result.trials) {
        out += number(t.target.x, 3) + ',' + number(t.target.y, 3) + ',' + number(t.target.z, 3);
        for (double a : t.finalAngles) out += ',' + number(a, 6);
        out += ',' + number(t.finalTip.x, 3) + ',' + number(t.finalTip.y, 3) + ',' + number(t.finalTip.z, 3) + ',' +
               (t.stoppedEarly ? "1" : "0") + '\n';
    }
    return out;
}

QString baselineTrialsPath(const QString& path) {
    const QFileInfo info(path);
    const QString suffix = info.suffix();
    if (suffix.isEmpty()) return path + QStringLiteral("-kdl");
    return path.left(path.size() - suffix.size() - 1) + QStringLiteral("-kdl.") + suffix;
}

QJsonObject runKatanaExperiment(KatanaExperiment& e, const KatanaRunOptions& options, std::ostream& err) {
    if (options.targets > 0 && e.evaluation()) e.evaluation()->setTargetCount(options.targets);
    if (!options.quiet) err << "== " << e.name().toStdString() << "\n";
    e.run([&](const QString& line) {
        if (!options.quiet) err << "   " << line.toStdString() << "\n";
    });
    if (!options.exportTrials.isEmpty()) {
        writeText(options.exportTrials, trialsCsv(e.controllerResult()));
        if (e.runBaseline()) writeText(baselineTrialsPath(options.exportTrials), trialsCsv(e.baselineResult()));
    }
    if (!options.series.isEmpty()) {
        if (!QDir().mkpath(options.series))
            throw FWError(options.series.toStdString() + ": cannot create the directory");
        QString base = e.name();
        base.replace(QLatin1Char(' '), QLatin1Char('_'));
        const QDir dir(options.series);
        writeText(dir.filePath(base + QStringLiteral("-trace.csv")), traceCsv(e.controllerResult()));
        if (e.runBaseline())
            writeText(dir.filePath(base + QStringLiteral("-trace-kdl.csv")), traceCsv(e.baselineResult()));
    }
    QJsonObject report;
    report[QStringLiteral("name")] = e.name();
    report[QStringLiteral("type")] = QStringLiteral("katana");
    report[QStringLiteral("description")] = e.description();
    report[QStringLiteral("metrics")] = e.metrics();
    return report;
}

}  // namespace Cli
