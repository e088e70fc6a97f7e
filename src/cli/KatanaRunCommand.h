#pragma once

#include "control/katana/KatanaEvaluation.h"

#include <QByteArray>
#include <QJsonObject>
#include <QString>

#include <iosfwd>

class KatanaExperiment;

// The Katana part of `fgcontrol-cli run`.
namespace Cli {

struct KatanaRunOptions {
    int targets = -1;        // --targets N: evaluate on the first N only
    QString exportTrials;    // --export-trials FILE.csv (the baseline's beside it: FILE-kdl.csv)
    QString series;          // --series DIR: DIR/NAME-trace.csv and DIR/NAME-trace-kdl.csv
    bool quiet = false;
};

// Runs one experiment, writes its files and returns its report
// {"name", "type": "katana", "metrics"}.
QJsonObject runKatanaExperiment(KatanaExperiment& experiment, const KatanaRunOptions& options, std::ostream& err);

// One row per target: target_x,target_y,target_z,a1,a2,a3,a4,x,y,z,stopped_early
// (angles in radians, KNI's convention; positions in mm, KNI's frame).
QByteArray trialsCsv(const KatanaEvaluation::Result& result);

// FILE.csv -> FILE-kdl.csv (FILE -> FILE-kdl).
QString baselineTrialsPath(const QString& path);

}  // namespace Cli
