#include "cli/CliCommands.h"

#include "framework/FWError.h"

#include <functional>
#include <map>
#include <ostream>

namespace Cli {

namespace {
const char usage[] =
    "usage: fgcontrol-cli COMMAND [ARGS]\n"
    "commands:\n"
    "  list-types                        every registered class: TYPE, PARENT, instantiable|abstract\n"
    "  plugins                           every plugin file: loaded, refused or skipped, and from where\n"
    "  info SETUP.xml [--data F|--no-data] [--params]\n"
    "                                    the object tree; --params adds each object's parameters\n"
    "  resave IN.xml OUT.xml             load IN.xml (+ IN.data) and save as OUT.xml + OUT.data\n"
    "  convert IN OUT                    between .fg, .uai (read only) and setups (.xml + .data)\n"
    "  infer MODEL [options]             marginals, logZ and MAP of a .fg, .uai or setup .xml\n"
    "                                    (fgcontrol-cli infer --help lists the options)\n"
    "  run SETUP.xml [--results OUT.json] train and evaluate the setup's experiments (run --help)\n"
    "  merge OUT.json SHARD.json...      put together the results of `run --shard I/N` runs\n"
    "  train SETUP.xml [--rounds N] [--trainer NAME] [--save OUT.xml]\n"
    "                                    train a GraphTrainer of the setup (train --help)\n"
    "  explore SETUP.xml --points N [--model NAME] [--save OUT.xml]\n"
    "                                    record N data points of a pendulum or Katana arm (explore --help)\n"
    "  import-csv SETUP.xml [--model NAME] TRACE.csv [--clamp] [--save OUT.xml]\n"
    "                                    replace a data model's trace by a CSV file (import-csv --help)\n"
    "  export-csv SETUP.xml [--model NAME] OUT.csv\n"
    "                                    a data model's trace as CSV (export-csv --help)\n"
    "Commands that read a setup need its .data when the XML names one; --no-data\n"
    "reads the XML alone. train, explore and import-csv write nothing without --save.\n"
    "Plugins are loaded from the folders of FGC_PLUGIN_PATH (colon-separated) and\n"
    "the default plugin folder when a setup needs one of their classes (list-types\n"
    "and plugins load all); a refused plugin is one line on stderr then.\n"
    "Exit status: 0 success, 2 bad input, usage or I/O error, 130 train or explore\n"
    "stopped by Ctrl-C (what was done is kept, and saved with --save).\n";
}

int run(const QStringList& arguments, std::ostream& out, std::ostream& err) {
    if (arguments.size() < 2) {
        err << "fgcontrol-cli: no command given (fgcontrol-cli --help lists the commands)\n";
        return exitBadInput;
    }
    if (arguments[1] == QLatin1String("--help") || arguments[1] == QLatin1String("-h")) {
        out << usage;
        return exitOk;
    }
    static const std::map<QString, std::function<int(const QStringList&, std::ostream&, std::ostream&)>> commands = {
        {QStringLiteral("list-types"), listTypes}, {QStringLiteral("info"), info},
        {QStringLiteral("plugins"), plugins},
        {QStringLiteral("resave"), resave},        {QStringLiteral("convert"), convert},
        {QStringLiteral("infer"), infer},          {QStringLiteral("run"), runExperiments},
        {QStringLiteral("merge"), mergeResults},  {QStringLiteral("train"), train},
        {QStringLiteral("explore"), explore},      {QStringLiteral("import-csv"), importCsv},
        {QStringLiteral("export-csv"), exportCsv},
    };
    auto it = commands.find(arguments[1]);
    if (it == commands.end()) {
        err << FWError("fgcontrol-cli: unknown command '" + arguments[1].toStdString() +
                           "' (fgcontrol-cli --help lists the commands)")
                   .what()
            << "\n";
        return exitBadInput;
    }
    try {
        return it->second(arguments.mid(2), out, err);
    } catch (const FWError& e) {
        err << "fgcontrol-cli " << arguments[1].toStdString() << ": " << e.what() << "\n";
        return exitBadInput;
    } catch (const std::bad_alloc&) {
        err << "fgcontrol-cli " << arguments[1].toStdString() << ": out of memory\n";
        return exitBadInput;
    } catch (const std::exception& e) {
        err << "fgcontrol-cli " << arguments[1].toStdString() << ": " << FWError::oneLine(e.what()) << "\n";
        return exitBadInput;
    }
}

}  // namespace Cli
