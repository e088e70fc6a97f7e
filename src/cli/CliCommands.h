#pragma once

#include <QStringList>

#include <iosfwd>

// The subcommands of fgcontrol-cli. Each gets its own arguments (without the
// program and subcommand names), writes results to `out` and diagnostics to
// `err`, and returns the exit code: 0 success, 2 bad input or usage.
namespace Cli {

constexpr int exitOk = 0;
constexpr int exitBadInput = 2;

int listTypes(const QStringList& args, std::ostream& out, std::ostream& err);
int info(const QStringList& args, std::ostream& out, std::ostream& err);
int resave(const QStringList& args, std::ostream& out, std::ostream& err);
int convert(const QStringList& args, std::ostream& out, std::ostream& err);
int infer(const QStringList& args, std::ostream& out, std::ostream& err);
int runExperiments(const QStringList& args, std::ostream& out, std::ostream& err);

// Dispatches argv-style arguments ("fgcontrol-cli", "info", ...).
int run(const QStringList& arguments, std::ostream& out, std::ostream& err);

}  // namespace Cli
