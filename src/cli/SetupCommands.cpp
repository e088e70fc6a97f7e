// list-types, info and resave: the commands that work on setups as a whole.
#include "cli/CliCommands.h"

#include "framework/FWError.h"
#include "framework/FWParameterTree.h"
#include "framework/FWSerializableFactory.h"
#include "framework/FWSetupFile.h"

#include <QFileInfo>

#include <ostream>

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

// The .data beside an .xml, if it exists.
QString existingDataFor(const QString& xml) {
    const QString data = FWSetupFile::dataPathFor(xml);
    return QFileInfo::exists(data) ? data : QString();
}

}  // namespace

int listTypes(const QStringList& args, std::ostream& out, std::ostream& err) {
    if (!args.isEmpty()) {
        err << "usage: fgcontrol-cli list-types\n";
        return exitBadInput;
    }
    const FWSerializableFactory& factory = FWSerializableFactory::instance();
    for (const QString& type : factory.allTypes())
        out << s(type) << "\t" << s(factory.parentOf(type)) << "\t"
            << (factory.isAbstract(type) ? "abstract" : "instantiable") << "\n";
    return exitOk;
}

int info(const QStringList& args, std::ostream& out, std::ostream& err) {
    QString xml, data;
    bool params = false, dataGiven = false;
    for (int i = 0; i < args.size(); ++i) {
        if (args[i] == QLatin1String("--params")) {
            params = true;
        } else if (args[i] == QLatin1String("--data") && i + 1 < args.size()) {
            data = args[++i];
            dataGiven = true;
        } else if (xml.isEmpty() && !args[i].startsWith(QLatin1String("--"))) {
            xml = args[i];
        } else {
            err << "usage: fgcontrol-cli info SETUP.xml [--data SETUP.data] [--params]\n";
            return exitBadInput;
        }
    }
    if (xml.isEmpty()) {
        err << "usage: fgcontrol-cli info SETUP.xml [--data SETUP.data] [--params]\n";
        return exitBadInput;
    }
    if (!dataGiven) data = existingDataFor(xml);
    std::unique_ptr<FWRoot> root = FWSetupFile::load(xml, data);
    out << "setup\t" << s(xml) << "\t" << s(root->setupUid()) << "\n";
    for (FWSerializable* child : root->children()) printTree(*child, 0, params, out);
    return exitOk;
}

int resave(const QStringList& args, std::ostream& out, std::ostream& err) {
    if (args.size() != 2) {
        err << "usage: fgcontrol-cli resave IN.xml OUT.xml\n";
        return exitBadInput;
    }
    std::unique_ptr<FWRoot> root = FWSetupFile::load(args[0], existingDataFor(args[0]));
    const QString outData = FWSetupFile::dataPathFor(args[1]);
    FWSetupFile::save(*root, args[1], outData);
    out << "wrote " << s(args[1]) << " and " << s(outData) << "\n";
    return exitOk;
}

}  // namespace Cli
