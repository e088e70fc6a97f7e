#pragma once

#include "framework/FWSetupFile.h"

#include <QStringList>

#include <iosfwd>
#include <string>
#include <vector>

// The subcommands of fgcontrol-cli. Each gets its own arguments (without the
// program and subcommand names), writes results to `out` and diagnostics to
// `err`, and returns the exit code: 0 success, 2 bad input or usage.
class ExperimentRunner;
class QJsonObject;

namespace Cli {

class MpiWorld;

constexpr int exitOk = 0;
constexpr int exitBadInput = 2;
// train and explore stopped by Ctrl-C (SIGINT): what was done is kept (and
// saved with --save). 128 + SIGINT, as a shell reports a process it interrupted.
constexpr int exitInterrupted = 130;

int listTypes(const QStringList& args, std::ostream& out, std::ostream& err);
// The plugins loaded at start-up (main.cpp) and those refused, from where.
int plugins(const QStringList& args, std::ostream& out, std::ostream& err);
int info(const QStringList& args, std::ostream& out, std::ostream& err);
int resave(const QStringList& args, std::ostream& out, std::ostream& err);
int convert(const QStringList& args, std::ostream& out, std::ostream& err);
int infer(const QStringList& args, std::ostream& out, std::ostream& err);
int runExperiments(const QStringList& args, std::ostream& out, std::ostream& err);
// `run` among the ranks of `world` (the one above uses the process's: one
// process, or the ranks of mpirun).
int runExperimentsAmong(const QStringList& args, std::ostream& out, std::ostream& err, MpiWorld& world);
int mergeResults(const QStringList& args, std::ostream& out, std::ostream& err);
int train(const QStringList& args, std::ostream& out, std::ostream& err);
int explore(const QStringList& args, std::ostream& out, std::ostream& err);
int importCsv(const QStringList& args, std::ostream& out, std::ostream& err);
int exportCsv(const QStringList& args, std::ostream& out, std::ostream& err);

// Opens a setup for a command (FWSetupFile::open; --no-data: the XML
// alone, an empty dataPath: the one beside the XML) and notes on `err` any
// .data blocks that matched no object.
FWSetupFile::OpenedSetup openSetup(const QString& xml, bool noData, const QString& dataPath, std::ostream& err);

// The one object of `candidates` (the setup's objects of some kind,
// described by `kind`: "GraphTrainer") named `name`, or, when `name` is
// empty, the only one. Throws FWError naming `setup`: none there, none of
// that name, or several (listing their names, to choose with `option`).
FWSerializable* chooseObject(const std::vector<FWSerializable*>& candidates, const std::string& kind,
                             const QString& name, const char* option, const QString& setup);

// The line `run` and `merge` print per experiment report:
// NAME<TAB>METRIC<TAB>VALUE, with the runner's summary metric.
std::string summaryLine(const QJsonObject& report, const ExperimentRunner& runner);

// Dispatches argv-style arguments ("fgcontrol-cli", "info", ...).
int run(const QStringList& arguments, std::ostream& out, std::ostream& err);

}  // namespace Cli
