// import-csv and export-csv: a data model's recorded trace as CSV
// (datasources/TraceCsv.h, docs/file-formats.md "Trace CSV").
#include "cli/CliCommands.h"

#include "cli/CliOptions.h"

#include "datasources/DataModel.h"
#include "datasources/TraceCsv.h"
#include "framework/FWError.h"
#include "framework/FWRoot.h"
#include "framework/FWSetupFile.h"

#include <ostream>

namespace Cli {

namespace {

const char importUsage[] =
    "usage: fgcontrol-cli import-csv SETUP.xml [--model NAME] TRACE.csv [--clamp] [--save OUT.xml] [--no-data]\n"
    "  Replaces the recorded trace of the setup's data model (--model NAME: the one of that\n"
    "  name, needed when the setup has several) by TRACE.csv: a header of quantity names, one\n"
    "  row of numbers per data step (docs/file-formats.md, \"Trace CSV\"). A bad file is refused\n"
    "  with one line naming its line and column, and nothing is imported.\n"
    "  --clamp         move values outside a data variable's range to its edge (a warning says\n"
    "                  how many) instead of refusing the file\n"
    "  --save OUT.xml  write the setup with the imported trace as OUT.xml and OUT.data; without\n"
    "                  it the file is only checked\n";

const char exportUsage[] =
    "usage: fgcontrol-cli export-csv SETUP.xml [--model NAME] OUT.csv [--no-data]\n"
    "  Writes the recorded trace of the setup's data model (--model NAME: the one of that name,\n"
    "  needed when the setup has several) as CSV: a header of quantity names, one row per data\n"
    "  step, numbers with 17 significant digits (docs/file-formats.md, \"Trace CSV\").\n";

std::string s(const QString& q) { return q.toStdString(); }

DataModel* chooseModel(FWRoot& root, const ParsedOptions& options, const QString& setup) {
    if (options.has(QStringLiteral("--model")) && options.value(QStringLiteral("--model")).isEmpty())
        throwBadValue(QStringLiteral("--model"), "", "a data model name");
    return static_cast<DataModel*>(chooseObject(root.findByType(QStringLiteral("DataModel")), "DataModel",
                                                options.value(QStringLiteral("--model")), "--model", setup));
}

}  // namespace

int importCsv(const QStringList& args, std::ostream& out, std::ostream& err) {
    const ParsedOptions options = parseOptions(QStringLiteral("import-csv"), args,
                                               {{QStringLiteral("--model"), OptionSpec::Kind::Value},
                                                {QStringLiteral("--clamp"), OptionSpec::Kind::Flag},
                                                {QStringLiteral("--save"), OptionSpec::Kind::Value},
                                                {QStringLiteral("--no-data"), OptionSpec::Kind::Flag}});
    if (options.helpRequested()) {
        out << importUsage;
        return exitOk;
    }
    if (options.positional().size() != 2) {
        err << "fgcontrol-cli import-csv: needs SETUP.xml and TRACE.csv (fgcontrol-cli import-csv --help shows the "
               "usage)\n";
        return exitBadInput;
    }
    const QString setup = options.positional()[0], csv = options.positional()[1];
    const QString saveAs = options.value(QStringLiteral("--save"));
    if (options.has(QStringLiteral("--save")) && saveAs.isEmpty())
        throwBadValue(QStringLiteral("--save"), "", "a file name");
    std::unique_ptr<FWRoot> root = openSetup(setup, options.has(QStringLiteral("--no-data")), QString(), err).root;
    DataModel* model = chooseModel(*root, options, setup);
    const TraceCsv::Imported imported = TraceCsv::read(csv, *model, options.has(QStringLiteral("--clamp")));
    if (imported.clamped > 0)
        err << "fgcontrol-cli import-csv: warning: " << s(csv) << ": " << imported.clampWarning() << "\n";
    TraceCsv::install(*model, imported.trace);
    std::string wrote;
    if (!saveAs.isEmpty()) {
        const QString data = FWSetupFile::dataPathFor(saveAs);
        FWSetupFile::save(*root, saveAs, data);
        wrote = "wrote " + s(saveAs) + " and " + s(data) + "\n";
    }
    out << "model\t" << s(model->name()) << "\n"
        << "steps\t" << model->recordedSteps() << "\n"
        << "clamped\t" << imported.clamped << "\n"
        << wrote;
    return exitOk;
}

int exportCsv(const QStringList& args, std::ostream& out, std::ostream& err) {
    const ParsedOptions options = parseOptions(
        QStringLiteral("export-csv"), args,
        {{QStringLiteral("--model"), OptionSpec::Kind::Value}, {QStringLiteral("--no-data"), OptionSpec::Kind::Flag}});
    if (options.helpRequested()) {
        out << exportUsage;
        return exitOk;
    }
    if (options.positional().size() != 2) {
        err << "fgcontrol-cli export-csv: needs SETUP.xml and OUT.csv (fgcontrol-cli export-csv --help shows the "
               "usage)\n";
        return exitBadInput;
    }
    const QString setup = options.positional()[0], csv = options.positional()[1];
    std::unique_ptr<FWRoot> root = openSetup(setup, options.has(QStringLiteral("--no-data")), QString(), err).root;
    DataModel* model = chooseModel(*root, options, setup);
    TraceCsv::write(*model, csv);
    out << "wrote " << s(csv) << " (" << model->recordedSteps() << " steps of '" << s(model->name()) << "')\n";
    return exitOk;
}

}  // namespace Cli
