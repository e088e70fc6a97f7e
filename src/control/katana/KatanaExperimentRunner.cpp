// `fgcontrol-cli run` on a KatanaExperiment (§3.7): record reaching
// movements if the trace is short, train, evaluate the controller and the
// KDL baseline, and write the --export-trials and --series files.
#include "control/ExperimentRunner.h"
#include "control/katana/KatanaExperiment.h"

#include <QDir>
#include <QFileInfo>

#include <ostream>

namespace {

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

// One row per target: target_x,target_y,target_z,a1,a2,a3,a4,x,y,z,stopped_early
// (angles in radians, KNI's convention; positions in mm, KNI's frame).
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

// FILE.csv -> FILE-kdl.csv (FILE -> FILE-kdl): the baseline's trials.
QString baselineTrialsPath(const QString& path) {
    const QFileInfo info(path);
    const QString suffix = info.suffix();
    if (suffix.isEmpty()) return path + QStringLiteral("-kdl");
    return path.left(path.size() - suffix.size() - 1) + QStringLiteral("-kdl.") + suffix;
}

class KatanaExperimentRunner : public ExperimentRunner {
public:
    QString experimentClass() const override { return QStringLiteral("KatanaExperiment"); }
    QString summaryMetric() const override { return QStringLiteral("median_final_error_mm"); }

    QJsonObject run(FWSerializable& object, const ExperimentRunOptions& options, std::ostream& log) const override {
        auto& e = static_cast<KatanaExperiment&>(object);
        if (options.targets > 0 && e.evaluation()) e.evaluation()->setTargetCount(options.targets);
        e.run([&](const QString& line) {
            if (!options.quiet) log << "   " << line.toStdString() << "\n";
        });
        if (!options.exportTrials.isEmpty()) {
            writeRunFile(options.exportTrials, trialsCsv(e.controllerResult()));
            if (e.runBaseline()) writeRunFile(baselineTrialsPath(options.exportTrials), trialsCsv(e.baselineResult()));
        }
        if (!options.series.isEmpty()) {
            const QDir dir(makeRunFolder(options.series));
            const QString stem = runFileStem(e.name());
            writeRunFile(dir.filePath(stem + QStringLiteral("-trace.csv")), traceCsv(e.controllerResult()));
            if (e.runBaseline())
                writeRunFile(dir.filePath(stem + QStringLiteral("-trace-kdl.csv")), traceCsv(e.baselineResult()));
        }
        QJsonObject report;
        report[QStringLiteral("name")] = e.name();
        report[QStringLiteral("type")] = QStringLiteral("katana");
        report[QStringLiteral("description")] = e.description();
        report[QStringLiteral("metrics")] = e.metrics();
        return report;
    }
};

}  // namespace

REGISTER_EXPERIMENT_RUNNER(KatanaExperimentRunner)
