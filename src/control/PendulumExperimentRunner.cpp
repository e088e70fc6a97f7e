// `fgcontrol-cli run` on a PendulumExperiment (§3.4–§3.6): explore if the
// trace is short, train, evaluate the controller and the PID baseline, and
// write the --series files.
#include "control/ExperimentRunner.h"
#include "control/PendulumExperiment.h"

#include <QDir>

#include <ostream>

namespace {

// Per data step: seconds, target, angle, deviation, command, and the PID's.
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

// Fig. 3.6: the command inferred at speed 0 over a grid of angles and targets.
QByteArray fieldCsv(PendulumExperiment& e) {
    QByteArray out = "angle_deg,target_deg,command,default\n";
    for (const PendulumExperiment::FieldSample& f : e.vectorField(24))
        out += QByteArray::number(f.angleDegrees, 'f', 3) + ',' + QByteArray::number(f.targetDegrees, 'f', 3) + ',' +
               QByteArray::number(f.command, 'f', 4) + ',' + (f.isDefault ? "1" : "0") + '\n';
    return out;
}

class PendulumExperimentRunner : public ExperimentRunner {
public:
    QString experimentClass() const override { return QStringLiteral("PendulumExperiment"); }
    QString summaryMetric() const override { return QStringLiteral("average_angle_deviation_deg"); }

    QJsonObject run(FWSerializable& object, const ExperimentRunOptions& options, std::ostream& log) const override {
        auto& e = static_cast<PendulumExperiment&>(object);
        if (options.targets > 0 && e.evaluation()) e.evaluation()->setTargetCount(options.targets);
        e.run([&](const QString& line) {
            if (!options.quiet) log << "   " << line.toStdString() << "\n";
        });
        if (!options.series.isEmpty()) {
            const QDir dir(makeRunFolder(options.series));
            const QString stem = runFileStem(e.name());
            writeRunFile(dir.filePath(stem + QStringLiteral("-series.csv")), seriesCsv(e));
            writeRunFile(dir.filePath(stem + QStringLiteral("-field.csv")), fieldCsv(e));
        }
        QJsonObject report;
        report[QStringLiteral("name")] = e.name();
        report[QStringLiteral("type")] = e.experimentType();
        report[QStringLiteral("metrics")] = e.metrics();
        return report;
    }
};

}  // namespace

REGISTER_EXPERIMENT_RUNNER(PendulumExperimentRunner)
