// convert and infer: the commands that work on one factor graph, read from a
// .fg, a .uai or a setup (.xml + .data).
#include "cli/CliCommands.h"

#include "cli/CliOptions.h"

#include "factorgraph/FactorGraph.h"
#include "factorgraph/VariableNode.h"
#include "factorgraph/engine/BeliefPropagation.h"
#include "factorgraph/engine/CompiledGraph.h"
#include "factorgraph/engine/JunctionTree.h"
#include "factorgraph/io/FgFormat.h"
#include "factorgraph/io/UaiFormat.h"
#include "framework/FWError.h"
#include "framework/FWRoot.h"
#include "framework/FWSetupFile.h"

#include <QFileInfo>

#include <cerrno>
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
    "  OUT: MODEL.fg, or SETUP.xml (writes SETUP.xml and SETUP.data holding one\n"
    "       FactorGraph named after IN's base name); writing .uai is not supported\n"
    "  --graph NAME   the FactorGraph of a setup IN (default: the only one)\n"
    "  --no-data      read a setup IN without its .data file\n"
    "Labels and tables are kept exactly (a setup's variable names are the labels).\n"
    "A .fg cannot hold variables that no factor uses, CPD flags, or labels that\n"
    "are not distinct non-negative integers (then variables are numbered by index).\n";

const char inferUsage[] =
    "usage: fgcontrol-cli infer MODEL [options]\n"
    "  MODEL                 MODEL.fg, MODEL.uai or SETUP.xml (+ SETUP.data)\n"
    "options (also as --option=VALUE):\n"
    "  --method M                  bp: sum-product BP (default); maxprod: max-product\n"
    "                              BP; exact: exact marginals and logZ by a junction\n"
    "                              tree (min-fill; refused above --max-entries);\n"
    "                              exact-map: the exact MAP by max-product on that tree\n"
    "  --evidence L=S,L=S,...      clamp variable label L to state S (0-based)\n"
    "  --evid FILE.evid            UAI evidence file (variables by label = UAI index)\n"
    "  --schedule seq|parallel     BP update schedule (default seq: libDAI SEQFIX)\n"
    "  --damping X                 in [0, 1) (default 0)\n"
    "  --tol X                     stop when no belief changes by more than X (default 1e-9)\n"
    "  --max-iter N                at most N sweeps, N >= 1 (default 10000)\n"
    "  --threads N                 worker threads for the parallel schedule, 1..64 (default 1)\n"
    "  --loopy                     iterate also on trees (as libDAI) instead of the exact\n"
    "                              two-pass schedule BP uses on forests\n"
    "  --max-entries N             exact, exact-map: largest junction tree allowed, in table\n"
    "                              entries (default: half the machine's memory in doubles)\n"
    "  --graph NAME                the FactorGraph of a setup (default: the only one)\n"
    "  --no-data                   a setup's XML alone, without its .data file\n"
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
    if (outFormat == Format::Uai) throw FWError(s(outPath) + ": writing .uai is not supported");
    formatOf(in, "input");
    const LoadedModel loaded = loadModel(in, graphName, options.has(QStringLiteral("--no-data")), err);
    std::string report;
    if (outFormat == Format::Fg) {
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
    enum class Method { Bp, Exact, ExactMap, MaxProd };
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

    Method method = Method::Bp;
    BPOptions options;
    options.schedule = BPOptions::Schedule::Sequential;
    options.damping = 0.0;
    options.tolerance = 1e-9;
    options.maxIterations = 10000;
    options.threads = 1;
    options.returnFactorBeliefs = false;
    double maxEntries = 0;  // the junction tree's default (half the machine's memory)
    if (o.has(QStringLiteral("--method"))) {
        const std::string v = o.text(QStringLiteral("--method"));
        if (v == "bp")
            method = Method::Bp;
        else if (v == "exact")
            method = Method::Exact;
        else if (v == "exact-map")
            method = Method::ExactMap;
        else if (v == "maxprod")
            method = Method::MaxProd;
        else
            throwBadValue(QStringLiteral("--method"), v, "bp, maxprod, exact or exact-map");
    }
    const bool evidenceGiven = o.has(QStringLiteral("--evidence"));
    const std::string evidenceSpec = o.text(QStringLiteral("--evidence"));
    const QString evidFile = o.value(QStringLiteral("--evid"));
    if (o.has(QStringLiteral("--evid")) && evidFile.isEmpty()) throwBadValue(QStringLiteral("--evid"), "", "a file name");
    if (o.has(QStringLiteral("--schedule"))) {
        const std::string v = o.text(QStringLiteral("--schedule"));
        if (v == "seq" || v == "sequential")
            options.schedule = BPOptions::Schedule::Sequential;
        else if (v == "parallel" || v == "parall")
            options.schedule = BPOptions::Schedule::Parallel;
        else
            throwBadValue(QStringLiteral("--schedule"), v, "seq or parallel");
    }
    if (o.has(QStringLiteral("--damping"))) {
        const std::string v = o.text(QStringLiteral("--damping"));
        options.damping = parseDoubleValue(QStringLiteral("--damping"), v, "a number in [0, 1)");
        if (!(options.damping >= 0.0 && options.damping < 1.0))
            throwBadValue(QStringLiteral("--damping"), v, "a number in [0, 1)");
    }
    if (o.has(QStringLiteral("--tol"))) {
        const std::string v = o.text(QStringLiteral("--tol"));
        options.tolerance = parseDoubleValue(QStringLiteral("--tol"), v, "a number >= 0");
        if (!(options.tolerance >= 0.0)) throwBadValue(QStringLiteral("--tol"), v, "a number >= 0");
    }
    if (o.has(QStringLiteral("--max-iter")))
        options.maxIterations = static_cast<int>(parseIntegerValue(QStringLiteral("--max-iter"),
                                                                   o.text(QStringLiteral("--max-iter")), 1,
                                                                   std::numeric_limits<int>::max(),
                                                                   "an integer in 1..2147483647"));
    if (o.has(QStringLiteral("--threads")))
        options.threads = static_cast<int>(parseIntegerValue(
            QStringLiteral("--threads"), o.text(QStringLiteral("--threads")), 1, 64, "an integer in 1..64"));
    if (o.has(QStringLiteral("--max-entries")))
        maxEntries = static_cast<double>(parseIntegerValue(QStringLiteral("--max-entries"),
                                                           o.text(QStringLiteral("--max-entries")), 1,
                                                           std::numeric_limits<long long>::max(),
                                                           "a positive integer"));
    if (o.has(QStringLiteral("--loopy"))) options.exactOnTrees = false;
    const QString graphName = o.value(QStringLiteral("--graph"));
    if (o.has(QStringLiteral("--graph")) && graphName.isEmpty())
        throwBadValue(QStringLiteral("--graph"), "", "a FactorGraph name");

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

        std::vector<std::vector<double>> marginals;
        std::vector<int> map;
        double logZ = 0.0;
        bool converged = true;
        int iterations = 1;
        if (method == Method::Exact || method == Method::ExactMap) {
            const bool maxProduct = method == Method::ExactMap;
            // infer prints variable marginals only: no factor beliefs (on
            // DBN_11 they were a third of the run).
            ExactResult exact = JunctionTree(m, maxEntries).run(
                evidence, maxProduct ? JunctionTree::Mode::MaxProduct : JunctionTree::Mode::SumProduct, false);
            marginals = std::move(maxProduct ? exact.maxMarginals : exact.marginals);
            map = std::move(exact.map);
            logZ = exact.logZ;
        } else {
            options.maxProduct = method == Method::MaxProd;
            const CompiledGraph graph(m);
            BeliefPropagation bp(graph, options);
            BPResult result = bp.run(evidence);
            marginals = std::move(result.marginals);
            map = std::move(result.map);
            logZ = result.logZ;
            converged = result.converged;
            iterations = result.iterations;
        }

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
        if (method == Method::MaxProd || method == Method::ExactMap) {
            text += "map\t";
            for (std::size_t v = 0; v < map.size(); ++v) {
                if (v) text += ' ';
                text += std::to_string(map[v]);
            }
            text += '\n';
        }
        text += std::string("converged\t") + (converged ? "yes" : "no") + "\t" + std::to_string(iterations) + "\n";
        out << text;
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
