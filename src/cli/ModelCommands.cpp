// convert and infer: the commands that work on one factor graph, read from a
// .fg, a .uai or a setup (.xml + .data).
#include "cli/CliCommands.h"

#include "cli/CliOptions.h"

#include "factorgraph/FactorGraph.h"
#include "factorgraph/VariableNode.h"
#include "factorgraph/engine/InferenceRegistry.h"
#include "factorgraph/engine/CompiledGraph.h"
#include "factorgraph/io/FgFormat.h"
#include "factorgraph/io/UaiFormat.h"
#include "framework/FWError.h"
#include "framework/FWRoot.h"
#include "framework/FWSetupFile.h"

#include <QFileInfo>

#include <cerrno>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <memory>
#include <new>
#include <stdexcept>
#include <ostream>
#include <string>
#include <vector>

namespace Cli {

namespace {

const char convertUsage[] =
    "usage: fgcontrol-cli convert IN OUT [--graph NAME]\n"
    "  IN:  MODEL.fg, MODEL.uai or SETUP.xml (with SETUP.data if it exists)\n"
    "  OUT: MODEL.fg, MODEL.uai (MARKOV), or SETUP.xml (writes SETUP.xml and\n"
    "       SETUP.data holding one FactorGraph named after IN's base name)\n"
    "  --graph NAME   the FactorGraph of a setup IN (default: the only one)\n"
    "  --no-data      read a setup IN without its .data file\n"
    "Labels and tables are kept exactly (a setup's variable names are the labels).\n"
    "A .fg cannot hold variables that no factor uses, CPD flags, or labels that\n"
    "are not distinct non-negative integers (then variables are numbered by index).\n"
    "A .uai stores no labels at all: variable i of the model is UAI variable i.\n";

const char inferUsage[] =
    "usage: fgcontrol-cli infer MODEL [options]\n"
    "  MODEL                 MODEL.fg, MODEL.uai or SETUP.xml (+ SETUP.data)\n"
    "options (also as --option=VALUE):\n"
    "  --method M[SETTINGS]        bp: sum-product BP (default); maxprod: max-product\n"
    "                              BP; exact: exact marginals and logZ by a junction\n"
    "                              tree (min-fill; refused above --max-entries);\n"
    "                              exact-map: the exact MAP by max-product on that tree.\n"
    "                              With settings, e.g. 'bp[schedule=residual,tol=1e-12]'\n"
    "                              (keys: bp, maxprod: schedule, tol, maxiter, damping,\n"
    "                              threads, loopy; exact, exact-map: maxentries). The flags\n"
    "                              below are shorthands for keys and win over them.\n"
    "  --evidence L=S,L=S,...      clamp variable label L to state S (0-based)\n"
    "  --evid FILE.evid            UAI evidence file (variables by label = UAI index)\n"
    "  --schedule seq|parallel|residual   BP update schedule (schedule=; default seq:\n"
    "                              libDAI SEQFIX; residual: residual BP)\n"
    "  --damping X                 in [0, 1) (default 0)\n"
    "  --tol X                     stop when no variable belief changes by more than X\n"
    "                              (default 1e-9)\n"
    "  --max-iter N                at most N sweeps, N >= 1 (default 10000)\n"
    "  --threads N                 worker threads for the parallel schedule, 1..64 (default 1)\n"
    "  --loopy                     iterate also on trees (as libDAI) instead of the exact\n"
    "                              two-pass schedule BP uses on forests\n"
    "  --max-entries N             exact, exact-map: largest junction tree allowed, in table\n"
    "                              entries (default: half the machine's memory in doubles)\n"
    "  --graph NAME                the FactorGraph of a setup (default: the only one)\n"
    "  --no-data                   a setup's XML alone, without its .data file\n"
    "  --timing                    also print on stderr the seconds each phase took, one\n"
    "                              line each: time<TAB>read<TAB>S (the model and its\n"
    "                              evidence), time<TAB>compile<TAB>S (the flat form and\n"
    "                              the algorithm), time<TAB>run<TAB>S (the inference)\n"
    "Evidence: a setup's VariableNode evidence is used; --evid and then --evidence\n"
    "replace it variable by variable.\n"
    "Output (tab-separated, numbers with 17 significant digits):\n"
    "  logZ<TAB>V          natural log of Z with the evidence (BP: Bethe approximation on\n"
    "                      loopy graphs, exact on trees); maxprod, exact-map: the log score\n"
    "                      log prod_a f_a(x*) prod_i e_i(x*) of the MAP assignment x*\n"
    "  LABEL<TAB>P0 P1 ..  one line per variable: .fg in ascending label order, .uai in\n"
    "                      index order, setups in the graph's order; maxprod, exact-map:\n"
    "                      normalised max-marginals\n"
    "  map<TAB>S0 S1 ...   maxprod, exact-map only: the MAP states in the same order\n"
    "  converged<TAB>yes|no<TAB>N   N = sweeps; exact, exact-map: always 'yes' and 1; BP on a forest\n"
    "                      (without --loopy): the exact two-pass schedule, 'yes' and 1\n"
    "Exit status: 0 success, 2 bad input or usage (one message on stderr, no output).\n";

std::string s(const QString& q) { return q.toStdString(); }

enum class Format { Fg, Uai, Setup };

Format formatOf(const QString& path, const char* role) {
    const QString suffix = QFileInfo(path).suffix().toLower();
    if (suffix == QLatin1String("fg")) return Format::Fg;
    if (suffix == QLatin1String("uai")) return Format::Uai;
    if (suffix == QLatin1String("xml")) return Format::Setup;
    throw FWError(s(path) + ": unknown " + role + " format '." + s(QFileInfo(path).suffix()) +
                  "' (expected .fg, .uai or .xml)");
}

void collectGraphs(FWSerializable& object, std::vector<FactorGraph*>& out) {
    for (FWSerializable* child : object.children()) {
        if (auto* g = dynamic_cast<FactorGraph*>(child)) out.push_back(g);
        collectGraphs(*child, out);
    }
}

// A model read from any of the three formats, with the evidence a setup
// carries (empty for files).
struct LoadedModel {
    DiscreteModel model;
    Evidence evidence;
    QString graphName;
};

LoadedModel loadModel(const QString& path, const QString& graphName, bool noData, std::ostream& err) {
    LoadedModel loaded;
    const Format format = formatOf(path, "model");
    if (format != Format::Setup && !graphName.isEmpty())
        throw FWError("--graph applies only to a setup (.xml), not to " + s(path));
    if (format != Format::Setup && noData) throw FWError("--no-data applies only to a setup (.xml), not to " + s(path));
    if (format == Format::Fg) {
        loaded.model = readFgFile(s(path));
    } else if (format == Format::Uai) {
        loaded.model = readUaiFile(s(path));
    } else {
        if (!QFileInfo::exists(path)) throw FWError::inFile(s(path), -1, "cannot open the file for reading");
        std::unique_ptr<FWRoot> root = openSetup(path, noData, QString(), err).root;
        std::vector<FactorGraph*> graphs;
        collectGraphs(*root, graphs);
        FactorGraph* chosen = nullptr;
        if (graphName.isEmpty()) {
            if (graphs.empty()) throw FWError(s(path) + ": the setup holds no FactorGraph");
            if (graphs.size() > 1) {
                std::string names;
                for (FactorGraph* g : graphs) names += (names.empty() ? "'" : ", '") + s(g->name()) + "'";
                throw FWError(s(path) + ": the setup holds " + std::to_string(graphs.size()) +
                              " FactorGraphs (" + names + "); choose one with --graph NAME");
            }
            chosen = graphs.front();
        } else {
            for (FactorGraph* g : graphs) {
                if (g->name() != graphName) continue;
                if (chosen) throw FWError(s(path) + ": more than one FactorGraph is named '" + s(graphName) + "'");
                chosen = g;
            }
            if (!chosen) throw FWError(s(path) + ": no FactorGraph named '" + s(graphName) + "'");
        }
        loaded.model = chosen->toDiscreteModel();
        loaded.evidence = chosen->collectEvidence();
        loaded.graphName = chosen->name();
        try {
            loaded.model.validate();
        } catch (const FWError& e) {
            FWError::Location where;
            where.file = s(path);
            throw e.within(where);
        }
    }
    return loaded;
}

std::string number(double v) {
    if (std::isnan(v)) return "nan";
    if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return buf;
}

// --timing: wall seconds since the previous lap (steady clock: never negative).
class PhaseClock {
public:
    double lap() {
        const auto now = std::chrono::steady_clock::now();
        const double elapsed = std::chrono::duration<double>(now - last_).count();
        last_ = now;
        return elapsed;
    }

private:
    std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

// Seconds with microsecond resolution, '.' as the decimal point whatever
// the locale (to_chars ignores it).
std::string seconds(double value) {
    char buf[32];
    const auto result = std::to_chars(buf, buf + sizeof buf, value, std::chars_format::fixed, 6);
    return std::string(buf, result.ptr);
}

// Evidence `over` replaces `base` for every variable `over` observes.
void overlay(Evidence& base, const Evidence& over, std::size_t n) {
    base.resize(n);
    for (std::size_t v = 0; v < over.size() && v < n; ++v)
        if (!over[v].empty()) base[v] = over[v];
}

}  // namespace

int convert(const QStringList& args, std::ostream& out, std::ostream& err) {
    const ParsedOptions options = parseOptions(QStringLiteral("convert"), args,
                                               {{QStringLiteral("--graph"), OptionSpec::Kind::Value},
                                                {QStringLiteral("--no-data"), OptionSpec::Kind::Flag}});
    if (options.helpRequested()) {
        out << convertUsage;
        return exitOk;
    }
    if (options.positional().size() != 2) {
        err << "fgcontrol-cli convert: "
            << (options.positional().size() < 2 ? "needs IN and OUT" : "too many arguments")
            << " (fgcontrol-cli convert --help shows the usage)\n";
        return exitBadInput;
    }
    const QString in = options.positional()[0], outPath = options.positional()[1];
    const QString graphName = options.value(QStringLiteral("--graph"));
    if (options.has(QStringLiteral("--graph")) && graphName.isEmpty())
        throwBadValue(QStringLiteral("--graph"), "", "a FactorGraph name");
    const Format outFormat = formatOf(outPath, "output");
    formatOf(in, "input");
    const LoadedModel loaded = loadModel(in, graphName, options.has(QStringLiteral("--no-data")), err);
    std::string report;
    if (outFormat == Format::Uai) {
        writeUaiFile(s(outPath), loaded.model);
        report = "wrote " + s(outPath) + "\n";
        bool labelsAreIndices = true, cpd = false;
        for (std::size_t i = 0; i < loaded.model.variables.size(); ++i)
            labelsAreIndices = labelsAreIndices && loaded.model.variables[i].label == std::to_string(i);
        for (const DiscreteFactor& f : loaded.model.factors) cpd = cpd || f.cpd;
        if (!labelsAreIndices)
            err << "convert: note: .uai stores no labels; " << s(outPath)
                << " numbers the variables 0, 1, ... in the model's order\n";
        if (cpd) err << "convert: note: the factors' CPD flags are not stored in " << s(outPath) << "\n";
    } else if (outFormat == Format::Fg) {
        std::vector<bool> used(loaded.model.variables.size(), false);
        bool cpd = false;
        for (const DiscreteFactor& f : loaded.model.factors) {
            cpd = cpd || f.cpd;
            for (int v : f.variables) used[static_cast<std::size_t>(v)] = true;
        }
        std::size_t unused = 0;
        for (bool u : used) unused += u ? 0 : 1;
        writeFgFile(s(outPath), loaded.model);
        report = "wrote " + s(outPath) + "\n";
        if (!fgLabelsUsable(loaded.model))
            err << "convert: note: the labels are not distinct non-negative integers; " << s(outPath)
                << " numbers the variables by their index instead\n";
        if (unused > 0)
            err << "convert: note: " << unused << " variable(s) that no factor uses are not in " << s(outPath)
                << "\n";
        if (cpd) err << "convert: note: the factors' CPD flags are not stored in " << s(outPath) << "\n";
    } else {
        FWRoot root;
        auto* graph = new FactorGraph(QFileInfo(in).completeBaseName(), &root);
        graph->appendModel(loaded.model);
        const QString data = FWSetupFile::dataPathFor(outPath);
        FWSetupFile::save(root, outPath, data);
        report = "wrote " + s(outPath) + " and " + s(data) + "\n";
    }
    out << report;
    return exitOk;
}

int infer(const QStringList& args, std::ostream& out, std::ostream& err) {
    const ParsedOptions o = parseOptions(
        QStringLiteral("infer"), args,
        {{QStringLiteral("--method"), OptionSpec::Kind::Value},
         {QStringLiteral("--evidence"), OptionSpec::Kind::Value},
         {QStringLiteral("--evid"), OptionSpec::Kind::Value},
         {QStringLiteral("--schedule"), OptionSpec::Kind::Value},
         {QStringLiteral("--damping"), OptionSpec::Kind::Value},
         {QStringLiteral("--tol"), OptionSpec::Kind::Value},
         {QStringLiteral("--max-iter"), OptionSpec::Kind::Value},
         {QStringLiteral("--threads"), OptionSpec::Kind::Value},
         {QStringLiteral("--max-entries"), OptionSpec::Kind::Value},
         {QStringLiteral("--loopy"), OptionSpec::Kind::Flag},
         {QStringLiteral("--no-data"), OptionSpec::Kind::Flag},
         {QStringLiteral("--timing"), OptionSpec::Kind::Flag},
         {QStringLiteral("--graph"), OptionSpec::Kind::Value}});
    if (o.helpRequested()) {
        out << inferUsage;
        return exitOk;
    }
    if (o.positional().isEmpty()) {
        err << "fgcontrol-cli infer: no model given (fgcontrol-cli infer --help shows the usage)\n";
        return exitBadInput;
    }
    if (o.positional().size() > 1) {
        err << "fgcontrol-cli infer: more than one model given ('" << s(o.positional()[0]) << "', '"
            << s(o.positional()[1]) << "')\n";
        return exitBadInput;
    }
    const QString model = o.positional().front();

    // One settings value: --method's text, then the shorthand flags as keys
    // (a flag for a key the method does not have is refused by the registry).
    auto refuse = [](const char* option, const std::string& value, const std::string& why) {
        FWErrorLocation where;
        where.parameter = option;
        throw FWError("bad value '" + value + "' (" + why + ")", where);
    };
    InferenceSettings settings(std::string("bp"));
    try {
        if (o.has(QStringLiteral("--method"))) settings = InferenceSettings::parse(o.text(QStringLiteral("--method")));
        settings = InferenceRegistry::canonical(settings);
    } catch (const FWError& e) {
        refuse("--method", o.text(QStringLiteral("--method")), e.problem());
    }
    auto shorthand = [&](const char* flag, const char* key, const std::string& value) {
        InferenceSettings changed = settings;
        changed.set(key, value);
        try {
            settings = InferenceRegistry::canonical(changed);
        } catch (const FWError& e) {
            for (const InferenceRegistry::Setting& known : InferenceRegistry::find(settings.method())->settings)
                if (known.key == key) throwBadValue(QString::fromLatin1(flag), value, known.allowed());
            refuse(flag, value, e.problem());
        }
    };
    for (const auto& [flag, key] : std::vector<std::pair<const char*, const char*>>{{"--schedule", "schedule"},
                                                                                    {"--damping", "damping"},
                                                                                    {"--tol", "tol"},
                                                                                    {"--max-iter", "maxiter"},
                                                                                    {"--threads", "threads"},
                                                                                    {"--max-entries", "maxentries"}})
        if (o.has(QString::fromLatin1(flag))) shorthand(flag, key, o.text(QString::fromLatin1(flag)));
    if (o.has(QStringLiteral("--loopy"))) shorthand("--loopy", "loopy", "1");
    const InferenceRegistry::Method& method = *InferenceRegistry::find(settings.method());
    const bool evidenceGiven = o.has(QStringLiteral("--evidence"));
    const std::string evidenceSpec = o.text(QStringLiteral("--evidence"));
    const QString evidFile = o.value(QStringLiteral("--evid"));
    if (o.has(QStringLiteral("--evid")) && evidFile.isEmpty()) throwBadValue(QStringLiteral("--evid"), "", "a file name");
    const QString graphName = o.value(QStringLiteral("--graph"));
    if (o.has(QStringLiteral("--graph")) && graphName.isEmpty())
        throwBadValue(QStringLiteral("--graph"), "", "a FactorGraph name");

    PhaseClock clock;
    LoadedModel loaded = loadModel(model, graphName, o.has(QStringLiteral("--no-data")), err);
    // From here on every error is about this model: name its file.
    try {
        const DiscreteModel& m = loaded.model;
        const std::size_t n = m.variables.size();
        Evidence evidence = loaded.evidence;
        if (!evidFile.isEmpty()) overlay(evidence, evidenceFromStates(readUaiEvidFile(s(evidFile), m), m), n);
        if (evidenceGiven) overlay(evidence, parseEvidenceSpec(evidenceSpec, m), n);
        bool anyEvidence = false;
        for (const auto& e : evidence) anyEvidence = anyEvidence || !e.empty();
        if (!anyEvidence) evidence.clear();
        const double readSeconds = clock.lap();

        const CompiledGraph graph(m);
        const std::unique_ptr<InferenceAlgorithm> algorithm = InferenceRegistry::create(settings, graph);
        const double compileSeconds = clock.lap();
        InferenceResult result = algorithm->run(evidence);
        const double runSeconds = clock.lap();
        const std::vector<std::vector<double>>& marginals = result.marginals;
        const std::vector<int>& map = result.map;
        const double logZ = result.logZ;

        std::string text = "logZ\t" + number(logZ) + "\n";
        for (std::size_t v = 0; v < n; ++v) {
            text += m.variables[v].label;
            text += '\t';
            const std::vector<double>& p = marginals.at(v);
            for (std::size_t k = 0; k < p.size(); ++k) {
                if (k) text += ' ';
                text += number(p[k]);
            }
            text += '\n';
        }
        if (method.decodesMap) {
            text += "map\t";
            for (std::size_t v = 0; v < map.size(); ++v) {
                if (v) text += ' ';
                text += std::to_string(map[v]);
            }
            text += '\n';
        }
        text += std::string("converged\t") + (result.converged ? "yes" : "no") + "\t" +
                std::to_string(result.iterations) + "\n";
        out << text;
        if (o.has(QStringLiteral("--timing")))
            err << "time\tread\t" << seconds(readSeconds) << "\ntime\tcompile\t" << seconds(compileSeconds)
                << "\ntime\trun\t" << seconds(runSeconds) << '\n';
        return exitOk;
    } catch (const FWError& e) {
        FWError::Location where;
        where.file = s(model);
        throw e.within(where);
    } catch (const std::bad_alloc&) {
        throw FWError::inFile(s(model), -1, "not enough memory for inference on this model");
    }
}

}  // namespace Cli
