// list-types, plugins, info and resave: what the program knows, and the
// commands that work on setups as a whole.
#include "cli/CliCommands.h"

#include "cli/CliOptions.h"

#include "framework/FWError.h"
#include "framework/FWParameterTree.h"
#include "framework/FWPluginHost.h"
#include "framework/FWSerializableFactory.h"
#include "framework/FWSetupFile.h"

#include <QFileInfo>

#include <ostream>
#include <sstream>

namespace Cli {

namespace {

std::string s(const QString& q) { return q.toStdString(); }

void printTree(FWSerializable& object, int depth, bool params, std::ostream& out) {
    const std::string indent(static_cast<std::size_t>(depth) * 2, ' ');
    out << indent << s(object.getType()) << "\t" << s(object.name()) << "\t" << object.id() << "\n";
    if (params) {
        FWTreeSavingArchive archive;
        object.serializeParameters(archive);
        for (const FWParameterTreeItem& section : archive.tree().children) {
            out << indent << "    [" << s(section.name) << "]\n";
            for (const FWParameterTreeItem& p : section.children)
                out << indent << "      " << s(p.name) << " = " << s(p.value.toString()) << "\n";
        }
    }
    for (FWSerializable* child : object.children()) printTree(*child, depth + 1, params, out);
}

}  // namespace

FWSetupFile::OpenedSetup openSetup(const QString& xml, bool noData, const QString& dataPath, std::ostream& err) {
    FWSetupFile::OpenedSetup opened =
        FWSetupFile::open(xml, noData ? FWSetupFile::DataUse::Ignore : FWSetupFile::DataUse::Required, dataPath);
    if (!opened.skippedBlocks.isEmpty())
        err << "fgcontrol-cli: note: " << s(opened.dataRead) << ": skipped " << opened.skippedBlocks.size()
            << " block(s) for objects the setup does not have: " << s(opened.skippedBlocks.join(QStringLiteral(", ")))
            << "\n";
    return opened;
}

FWSerializable* chooseObject(const std::vector<FWSerializable*>& candidates, const std::string& kind,
                             const QString& name, const char* option, const QString& setup) {
    std::vector<FWSerializable*> named;
    std::string names;
    for (FWSerializable* c : candidates) {
        names += (names.empty() ? "'" : ", '") + s(c->name()) + "'";
        if (name.isEmpty() || c->name() == name) named.push_back(c);
    }
    if (candidates.empty()) throw FWError(s(setup) + ": the setup holds no " + kind);
    if (named.empty()) throw FWError(s(setup) + ": no " + kind + " named '" + s(name) + "' (the setup has: " + names + ")");
    if (named.size() > 1) {
        if (!name.isEmpty()) throw FWError(s(setup) + ": more than one " + kind + " is named '" + s(name) + "'");
        throw FWError(s(setup) + ": the setup holds " + std::to_string(named.size()) + " " + kind + "s (" + names +
                      "); choose one with " + option + " NAME");
    }
    return named.front();
}

int listTypes(const QStringList& args, std::ostream& out, std::ostream& err) {
    const ParsedOptions options = parseOptions(QStringLiteral("list-types"), args, {});
    if (options.helpRequested()) {
        out << "usage: fgcontrol-cli list-types\n";
        return exitOk;
    }
    if (!options.positional().isEmpty()) {
        err << "fgcontrol-cli list-types: takes no arguments\n";
        return exitBadInput;
    }
    FWPluginHost::instance().loadRemaining();
    const FWSerializableFactory& factory = FWSerializableFactory::instance();
    for (const QString& type : factory.allTypes())
        out << s(type) << "\t" << s(factory.parentOf(type)) << "\t"
            << (factory.isAbstract(type) ? "abstract" : "instantiable") << "\n";
    return exitOk;
}

int plugins(const QStringList& args, std::ostream& out, std::ostream& err) {
    const char usage[] =
        "usage: fgcontrol-cli plugins\n"
        "  one line per plugin file (and per missing FGC_PLUGIN_PATH folder), tab-separated:\n"
        "  STATUS NAME FILE DETAIL; STATUS is loaded (DETAIL: the classes it registered,\n"
        "  comma-separated, or -), refused or skipped (DETAIL: why), or missing (a folder);\n"
        "  every plugin is loaded first, so each refusal is also one line on stderr\n"
        "  NAME is - when the file has no plugin metadata\n"
        "  searched: the folders of FGC_PLUGIN_PATH (colon-separated), then the default folder\n";
    const ParsedOptions options = parseOptions(QStringLiteral("plugins"), args, {});
    if (options.helpRequested()) {
        out << usage;
        return exitOk;
    }
    if (!options.positional().isEmpty()) {
        err << "fgcontrol-cli plugins: takes no arguments\n";
        return exitBadInput;
    }
    FWPluginHost::instance().loadRemaining();
    for (const FWPluginHost::Record& r : FWPluginHost::instance().records())
        out << s(r.status) << "\t" << s(r.name) << "\t" << s(r.file) << "\t"
            << (r.detail.isEmpty() ? std::string("-") : s(r.detail)) << "\n";
    return exitOk;
}

int info(const QStringList& args, std::ostream& out, std::ostream& err) {
    const char usage[] =
        "usage: fgcontrol-cli info SETUP.xml [--data SETUP.data | --no-data] [--params]\n"
        "  the object tree (TYPE, NAME, ID per line); --params adds each object's parameters;\n"
        "  --data reads another .data file, --no-data reads the XML alone\n";
    const ParsedOptions options =
        parseOptions(QStringLiteral("info"), args,
                     {{QStringLiteral("--data"), OptionSpec::Kind::Value},
                      {QStringLiteral("--params"), OptionSpec::Kind::Flag},
                      {QStringLiteral("--no-data"), OptionSpec::Kind::Flag}});
    if (options.helpRequested()) {
        out << usage;
        return exitOk;
    }
    if (options.positional().size() != 1) {
        err << "fgcontrol-cli info: needs exactly one SETUP.xml (fgcontrol-cli info --help shows the usage)\n";
        return exitBadInput;
    }
    if (options.has(QStringLiteral("--data")) && options.has(QStringLiteral("--no-data"))) {
        err << "fgcontrol-cli info: --data and --no-data contradict each other\n";
        return exitBadInput;
    }
    const QString xml = options.positional().front();
    const FWSetupFile::OpenedSetup opened =
        openSetup(xml, options.has(QStringLiteral("--no-data")), options.value(QStringLiteral("--data")), err);
    std::string text = "setup\t" + s(xml) + "\t" + s(opened.root->setupUid()) + "\n";
    std::ostringstream tree;
    for (FWSerializable* child : opened.root->children())
        printTree(*child, 0, options.has(QStringLiteral("--params")), tree);
    out << text << tree.str();
    return exitOk;
}

int resave(const QStringList& args, std::ostream& out, std::ostream& err) {
    const ParsedOptions options =
        parseOptions(QStringLiteral("resave"), args, {{QStringLiteral("--no-data"), OptionSpec::Kind::Flag}});
    if (options.helpRequested()) {
        out << "usage: fgcontrol-cli resave IN.xml OUT.xml [--no-data]\n";
        return exitOk;
    }
    if (options.positional().size() != 2) {
        err << "fgcontrol-cli resave: needs IN.xml and OUT.xml (fgcontrol-cli resave --help shows the usage)\n";
        return exitBadInput;
    }
    const QString in = options.positional()[0], outXml = options.positional()[1];
    const FWSetupFile::OpenedSetup opened = openSetup(in, options.has(QStringLiteral("--no-data")), QString(), err);
    const QString outData = FWSetupFile::dataPathFor(outXml);
    FWSetupFile::save(*opened.root, outXml, outData);
    out << "wrote " << s(outXml) << " and " << s(outData) << "\n";
    return exitOk;
}

}  // namespace Cli
