#pragma once

#include "framework/FWSetupFile.h"

#include <QStringList>

#include <iosfwd>

// The subcommands of fgcontrol-cli. Each gets its own arguments (without the
// program and subcommand names), writes results to `out` and diagnostics to
// `err`, and returns the exit code: 0 success, 2 bad input or usage.
namespace Cli {

class MpiWorld;

constexpr int exitOk = 0;
constexpr int exitBadInput = 2;

int listTypes(const QStringList& args, std::ostream& out, std::ostream& err);
int info(const QStringList& args, std::ostream& out, std::ostream& err);
int resave(const QStringList& args, std::ostream& out, std::ostream& err);
int convert(const QStringList& args, std::ostream& out, std::ostream& err);
int infer(const QStringList& args, std::ostream& out, std::ostream& err);
int runExperiments(const QStringList& args, std::ostream& out, std::ostream& err);
// `run` among the ranks of `world` (the one above uses the process's: one
// process, or the ranks of mpirun).
int runExperimentsAmong(const QStringList& args, std::ostream& out, std::ostream& err, MpiWorld& world);
int mergeResults(const QStringList& args, std::ostream& out, std::ostream& err);

// Opens a setup for a command (FWSetupFile::open; --no-data: the XML
// alone, an empty dataPath: the one beside the XML) and notes on `err` any
// .data blocks that matched no object.
FWSetupFile::OpenedSetup openSetup(const QString& xml, bool noData, const QString& dataPath, std::ostream& err);

// Dispatches argv-style arguments ("fgcontrol-cli", "info", ...).
int run(const QStringList& arguments, std::ostream& out, std::ostream& err);

}  // namespace Cli
