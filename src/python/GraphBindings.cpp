// Factor graphs: building and editing them, evidence, inference through the
// graph's own seam (FactorGraph::runInference, the editor's path), results
// as numpy arrays, and the .fg / .uai files.
#include "python/Bindings.h"

#include "python/Conversions.h"
#include "python/Handles.h"

#include "factorgraph/FactorGraph.h"
#include "factorgraph/FactorNode.h"
#include "factorgraph/VariableNode.h"
#include "factorgraph/engine/InferenceRegistry.h"
#include "factorgraph/io/FgFormat.h"
#include "factorgraph/io/UaiFormat.h"

#include <pybind11/stl.h>

#include <QFileInfo>

#include <map>
#include <optional>

namespace py = pybind11;
using Conversions::qstr;
using Conversions::str;

namespace {

// What one run of FactorGraph::runInference left, copied out of the graph
// so that it stays valid when the graph changes or runs again; the arrays
// Python gets are views into it.
struct InferenceOutcome {
    InferenceResult result;
    std::string settings;  // canonical
    std::string graphName;
    std::vector<QString> variableNames;  // per variable, in the result's order
    std::vector<QString> factorNames;    // per factor, likewise
    std::vector<std::vector<int>> factorDims;
    struct Edge {
        int factor = -1, variable = -1;
        std::vector<double> toVariable, toFactor;
    };
    std::vector<Edge> edges;  // empty for methods without messages
};
using OutcomePtr = std::shared_ptr<const InferenceOutcome>;

void capture(FactorGraph& graph, InferenceOutcome& out) {
    out.result = graph.lastResult();
    out.settings = graph.inference().toString();
    out.graphName = str(graph.name());
    const std::vector<VariableNode*> variables = graph.variables();
    const std::vector<FactorNode*> factors = graph.factors();
    out.variableNames.resize(variables.size());
    out.factorNames.resize(factors.size());
    out.factorDims.resize(factors.size());
    std::map<const VariableNode*, int> variableIndex;
    for (VariableNode* v : variables) {
        const int i = graph.indexOf(v);
        if (i < 0 || static_cast<std::size_t>(i) >= out.variableNames.size()) continue;
        out.variableNames[static_cast<std::size_t>(i)] = v->name();
        variableIndex[v] = i;
    }
    for (FactorNode* f : factors) {
        const int a = graph.indexOf(f);
        if (a < 0 || static_cast<std::size_t>(a) >= out.factorNames.size()) continue;
        out.factorNames[static_cast<std::size_t>(a)] = f->name();
        out.factorDims[static_cast<std::size_t>(a)] = f->dims();
        for (VariableNode* v : f->variables()) {
            InferenceOutcome::Edge e;
            e.factor = a;
            e.variable = variableIndex.count(v) ? variableIndex[v] : -1;
            e.toVariable = graph.factorToVariableMessage(f, v);
            e.toFactor = graph.variableToFactorMessage(v, f);
            if (e.variable >= 0 && !e.toVariable.empty()) out.edges.push_back(std::move(e));
        }
    }
}

// A node of the result by name (or by a handle of it); `kind` names the
// list in messages.
std::size_t indexByName(const std::vector<QString>& names, const py::handle& key, const char* kind,
                        const InferenceOutcome& o) {
    QString name;
    if (py::isinstance<ObjectHandle>(key))
        name = key.cast<const ObjectHandle&>().object().name();
    else if (PyUnicode_Check(key.ptr()))
        name = qstr(key.cast<std::string>());
    else
        throw FWError(std::string("expected a ") + kind + " or its name, got " + str(qstr(py::repr(key))));
    std::size_t found = names.size();
    for (std::size_t i = 0; i < names.size(); ++i) {
        if (names[i] != name) continue;
        if (found != names.size())
            throw FWError("graph '" + o.graphName + "' has more than one " + kind + " named '" + str(name) + "'");
        found = i;
    }
    if (found == names.size())
        throw FWError("graph '" + o.graphName + "' had no " + kind + " named '" + str(name) + "' in this result");
    return found;
}

const std::vector<double>& messageOf(const InferenceOutcome& o, const py::handle& factor, const py::handle& variable,
                                     bool toVariable) {
    const std::size_t a = indexByName(o.factorNames, factor, "factor", o);
    const std::size_t v = indexByName(o.variableNames, variable, "variable", o);
    if (o.edges.empty())
        throw FWError("the method '" + o.settings + "' keeps no messages (see InferenceResult.has_messages)");
    for (const InferenceOutcome::Edge& e : o.edges)
        if (static_cast<std::size_t>(e.factor) == a && static_cast<std::size_t>(e.variable) == v)
            return toVariable ? e.toVariable : e.toFactor;
    throw FWError("factor '" + str(o.factorNames[a]) + "' is not connected to variable '" + str(o.variableNames[v]) +
                  "'");
}

py::array marginalOf(const OutcomePtr& o, const py::handle& variable) {
    const std::size_t v = indexByName(o->variableNames, variable, "variable", *o);
    const std::vector<double>& p = o->result.marginals.at(v);
    return Conversions::viewArray(o, p, {static_cast<int>(p.size())});
}

// ---- graphs -----------------------------------------------------------

VariableNode& variableOf(FactorGraph& graph, const py::handle& key) {
    if (py::isinstance<VariableHandle>(key)) {
        auto& v = key.cast<const VariableHandle&>().as<VariableNode>();
        if (v.graph() != &graph)
            throw FWError("variable '" + str(v.name()) + "' belongs to another graph", graph.errorLocation());
        return v;
    }
    if (!PyUnicode_Check(key.ptr()))
        throw FWError("expected a Variable or its name, got " + str(qstr(py::repr(key))), graph.errorLocation());
    VariableNode* v = graph.variableByName(qstr(key.cast<std::string>()));
    if (!v) throw FWError("no variable named '" + key.cast<std::string>() + "'", graph.errorLocation());
    return *v;
}

FactorNode* factorByName(const FactorGraph& graph, const std::string& name) {
    for (FactorNode* f : graph.factors())
        if (f->name() == qstr(name)) return f;
    return nullptr;
}

template <class Nodes>
py::list listOf(const SetupPtr& setup, const Nodes& nodes) {
    py::list list;
    for (FWSerializable* n : nodes) list.append(wrap(setup, n));
    return list;
}

// A factor over `variables` (Variables or names); with a table, all or
// nothing: a table that does not fit leaves no factor behind.
py::object addFactor(const GraphHandle& self, const std::string& name, const py::list& variables,
                     const py::object& table) {
    FactorGraph& graph = self.as<FactorGraph>();
    std::vector<VariableNode*> nodes;
    std::vector<int> dims;
    for (const py::handle& key : variables) {
        VariableNode& v = variableOf(graph, key);
        for (VariableNode* seen : nodes)
            if (seen == &v)
                throw FWError("variable '" + str(v.name()) + "' is given twice for factor '" + name + "'",
                              graph.errorLocation());
        nodes.push_back(&v);
        dims.push_back(v.states());
    }
    std::vector<double> values;
    if (!table.is_none()) {
        FWErrorLocation where = graph.errorLocation("table");
        where.parameter = "table of factor '" + name + "'";
        values = Conversions::valuesOfShape(table, dims, where);
    }
    FactorNode* f = graph.addFactor(qstr(name), nodes);
    if (!table.is_none()) {
        try {
            f->setTable(std::move(values));
        } catch (...) {
            delete f;
            throw;
        }
    }
    return wrap(self.setup(), f);
}

OutcomePtr infer(const GraphHandle& self, const std::optional<std::string>& settings) {
    FactorGraph& graph = self.as<FactorGraph>();
    if (settings) graph.setInference(*settings);
    auto outcome = std::make_shared<InferenceOutcome>();
    BusyScope busy(*self.setup(), "inference on graph '" + str(graph.name()) + "'");
    {
        py::gil_scoped_release nogil;
        graph.runInference();
        capture(graph, *outcome);
    }
    return outcome;
}

py::object readModel(const std::string& path) {
    const QString suffix = QFileInfo(qstr(path)).suffix().toLower();
    if (suffix != QLatin1String("fg") && suffix != QLatin1String("uai"))
        throw FWError(path + ": unknown model format '." + str(QFileInfo(qstr(path)).suffix()) +
                      "' (expected .fg or .uai; setups: fgcontrol.load)");
    auto setup = std::make_shared<SetupHandle>();
    FactorGraph* graph = nullptr;
    {
        // The new setup is not visible to Python yet.
        py::gil_scoped_release nogil;
        const DiscreteModel model = suffix == QLatin1String("fg") ? readFgFile(path) : readUaiFile(path);
        setup->root = std::make_unique<FWRoot>();
        graph = new FactorGraph(QFileInfo(qstr(path)).completeBaseName(), setup->root.get());
        graph->appendModel(model);
    }
    return wrap(setup, graph);
}

void writeModel(const GraphHandle& self, const std::string& path) {
    FactorGraph& graph = self.as<FactorGraph>();
    if (QFileInfo(qstr(path)).suffix().toLower() != QLatin1String("fg"))
        throw FWError(path + ": write_model writes .fg files only (setups: Setup.save)");
    const DiscreteModel model = graph.toDiscreteModel();
    BusyScope busy(*self.setup(), "write_model()");
    py::gil_scoped_release nogil;
    writeFgFile(path, model);
}

}  // namespace

namespace Bindings {

void bindGraphs(py::module_& m) {
    py::class_<InferenceOutcome, std::shared_ptr<InferenceOutcome>>(
        m, "InferenceResult",
        "The result of one inference run; its arrays are read-only views that keep the result alive")
        .def_property_readonly(
            "log_z", [](const InferenceOutcome& o) { return o.result.logZ; },
            "log Z with the evidence (MAP methods: the log score of the decoded assignment)")
        .def_property_readonly("converged", [](const InferenceOutcome& o) { return o.result.converged; })
        .def_property_readonly("iterations", [](const InferenceOutcome& o) { return o.result.iterations; })
        .def_property_readonly("exact", [](const InferenceOutcome& o) { return o.result.exact; })
        .def_property_readonly("max_diff", [](const InferenceOutcome& o) { return o.result.maxDiff; })
        .def_property_readonly(
            "settings", [](const InferenceOutcome& o) { return o.settings; }, "The canonical settings it ran with")
        .def_property_readonly(
            "map",
            [](const InferenceOutcome& o) -> py::object {
                if (o.result.map.empty()) return py::none();
                py::dict d;
                for (std::size_t v = 0; v < o.result.map.size(); ++v)
                    d[py::str(str(o.variableNames.at(v)))] = o.result.map[v];
                return std::move(d);
            },
            "MAP methods: variable name -> state; None otherwise")
        .def("marginal", &marginalOf, py::arg("variable"), "The (max-)marginal of a variable (name or Variable)")
        .def(
            "marginals",
            [](const OutcomePtr& o) {
                py::dict d;
                for (std::size_t v = 0; v < o->variableNames.size(); ++v)
                    d[py::str(str(o->variableNames[v]))] = marginalOf(o, py::str(str(o->variableNames[v])));
                return d;
            },
            "Every marginal: variable name -> array")
        .def(
            "belief",
            [](const OutcomePtr& o, const py::handle& factor) {
                const std::size_t a = indexByName(o->factorNames, factor, "factor", *o);
                if (a >= o->result.factorBeliefs.size())
                    throw FWError("the method '" + o->settings + "' computes no factor beliefs");
                return Conversions::viewArray(o, o->result.factorBeliefs[a], o->factorDims.at(a));
            },
            py::arg("factor"), "p(X_a) of a factor, one axis per connected variable")
        .def_property_readonly(
            "has_messages", [](const InferenceOutcome& o) { return !o.edges.empty(); },
            "Whether the method keeps its final messages (BP, max-product BP)")
        .def(
            "factor_to_variable",
            [](const OutcomePtr& o, const py::handle& f, const py::handle& v) {
                const std::vector<double>& msg = messageOf(*o, f, v, true);
                return Conversions::viewArray(o, msg, {static_cast<int>(msg.size())});
            },
            py::arg("factor"), py::arg("variable"), "The final message from a factor to one of its variables")
        .def(
            "variable_to_factor",
            [](const OutcomePtr& o, const py::handle& v, const py::handle& f) {
                const std::vector<double>& msg = messageOf(*o, f, v, false);
                return Conversions::viewArray(o, msg, {static_cast<int>(msg.size())});
            },
            py::arg("variable"), py::arg("factor"), "The final message from a variable to a factor")
        .def("__repr__", [](const InferenceOutcome& o) {
            return "<fgcontrol.InferenceResult " + o.settings + " log_z=" + std::to_string(o.result.logZ) + ">";
        });

    py::class_<GraphHandle, ObjectHandle>(m, "FactorGraph", "A factor graph of a setup")
        .def("variables", [](const GraphHandle& g) { return listOf(g.setup(), g.as<FactorGraph>().variables()); })
        .def("factors", [](const GraphHandle& g) { return listOf(g.setup(), g.as<FactorGraph>().factors()); })
        .def(
            "variable",
            [](const GraphHandle& g, const std::string& name) {
                return wrap(g.setup(), &variableOf(g.as<FactorGraph>(), py::str(name)));
            },
            py::arg("name"))
        .def(
            "factor",
            [](const GraphHandle& g, const std::string& name) {
                FactorGraph& graph = g.as<FactorGraph>();
                FactorNode* f = factorByName(graph, name);
                if (!f) throw FWError("no factor named '" + name + "'", graph.errorLocation());
                return wrap(g.setup(), f);
            },
            py::arg("name"))
        .def(
            "add_variable",
            [](const GraphHandle& g, const std::string& name, int states) {
                FactorGraph& graph = g.as<FactorGraph>();
                if (states < 1)
                    throw FWError("a variable needs at least 1 state, not " + std::to_string(states),
                                  graph.errorLocation());
                VariableNode* v = graph.addVariable(qstr(name), states);
                return wrap(g.setup(), v);
            },
            py::arg("name"), py::arg("states") = 2)
        .def("add_factor", &addFactor, py::arg("name"), py::arg("variables"), py::arg("table") = py::none(),
             "A factor over VARIABLES (Variables or names); TABLE (optional) has one axis per variable")
        .def_property(
            "inference", [](const GraphHandle& g) { return g.as<FactorGraph>().inference().toString(); },
            [](const GraphHandle& g, const std::string& text) { g.as<FactorGraph>().setInference(text); },
            "The graph's inference settings, e.g. bp[schedule=seq,tol=1e-09]")
        .def("infer", &infer, py::arg("settings") = py::none(),
             "Runs inference with the graph's evidence. With SETTINGS (e.g. 'exact', 'bp[tol=1e-12]') the graph's "
             "inference parameter is set first, as in the editor.")
        .def("write_model", &writeModel, py::arg("path"), "Writes the graph as a .fg file (atomically)");

    py::class_<VariableHandle, ObjectHandle>(m, "Variable", "A variable node")
        .def_property(
            "states", [](const VariableHandle& v) { return v.as<VariableNode>().states(); },
            [](const VariableHandle& v, int n) { v.as<VariableNode>().setStates(n); },
            "The number of states; setting it resamples every connected factor along this axis")
        .def_property(
            "observed", [](const VariableHandle& v) { return v.as<VariableNode>().observed(); },
            [](const VariableHandle& v, bool on) { v.as<VariableNode>().setObserved(on); })
        .def(
            "clamp", [](const VariableHandle& v, int state) { v.as<VariableNode>().clamp(state); }, py::arg("state"),
            "Hard evidence: the variable is in STATE")
        .def(
            "set_evidence",
            [](const VariableHandle& v, const py::object& likelihood) {
                VariableNode& node = v.as<VariableNode>();
                node.setSoftEvidence(
                    Conversions::valuesOfShape(likelihood, {node.states()}, node.errorLocation("evidence")));
            },
            py::arg("likelihood"), "Soft evidence: one likelihood per state")
        .def("clear_evidence", [](const VariableHandle& v) { v.as<VariableNode>().clearEvidence(); })
        .def_property_readonly(
            "evidence",
            [](const VariableHandle& v) -> py::object {
                const std::vector<double> e = v.as<VariableNode>().evidence();
                if (e.empty()) return py::none();
                return Conversions::copyArray(e, {static_cast<int>(e.size())});
            },
            "The likelihood inference uses (a copy), or None")
        .def_property_readonly("clamped",
                               [](const VariableHandle& v) -> py::object {
                                   const int s = v.as<VariableNode>().clampedState();
                                   return s < 0 ? py::object(py::none()) : py::object(py::int_(s));
                               })
        .def("factors",
             [](const VariableHandle& v) { return listOf(v.setup(), v.as<VariableNode>().connectedFactors()); });

    py::class_<FactorHandle, ObjectHandle>(m, "Factor", "A factor node: a table with one axis per variable")
        .def("variables", [](const FactorHandle& f) { return listOf(f.setup(), f.as<FactorNode>().variables()); })
        .def_property_readonly("shape",
                               [](const FactorHandle& f) {
                                   const std::vector<int> d = f.as<FactorNode>().dims();
                                   py::tuple t(d.size());
                                   for (std::size_t i = 0; i < d.size(); ++i) t[i] = d[i];
                                   return t;
                               })
        .def_property(
            "table",
            [](const FactorHandle& f) {
                const FactorNode& node = f.as<FactorNode>();
                return Conversions::copyArray(node.table(), node.dims());
            },
            [](const FactorHandle& f, const py::object& table) {
                FactorNode& node = f.as<FactorNode>();
                node.setTable(Conversions::valuesOfShape(table, node.dims(), node.errorLocation("table")));
            },
            "The table (a copy; t[i, j] is the entry for states i, j of the variables in order); assign an "
            "array of the same shape to change it")
        .def(
            "connect",
            [](const FactorHandle& f, const py::object& variable, int position) {
                FactorNode& node = f.as<FactorNode>();
                FactorGraph* graph = node.graph();
                if (!graph) throw FWError("the factor is not in a graph", node.errorLocation());
                node.connect(&variableOf(*graph, variable), position);
            },
            py::arg("variable"), py::arg("position") = -1, "Adds VARIABLE as a new axis (the table is copied along it)")
        .def(
            "disconnect",
            [](const FactorHandle& f, const py::object& variable) {
                FactorNode& node = f.as<FactorNode>();
                FactorGraph* graph = node.graph();
                if (!graph) throw FWError("the factor is not in a graph", node.errorLocation());
                node.disconnect(&variableOf(*graph, variable));
            },
            py::arg("variable"), "Removes VARIABLE's axis, summing it out")
        .def_property(
            "cpd", [](const FactorHandle& f) { return f.as<FactorNode>().cpdMode(); },
            [](const FactorHandle& f, bool on) { f.as<FactorNode>().setCpdMode(on); })
        .def("normalize", [](const FactorHandle& f) { f.as<FactorNode>().normalize(); })
        .def(
            "normalize_along",
            [](const FactorHandle& f, int axis) {
                FactorNode& node = f.as<FactorNode>();
                if (axis < 0 || axis >= node.dimensionality())
                    throw FWError("axis " + std::to_string(axis) + " is outside [0, " +
                                      std::to_string(node.dimensionality()) + ")",
                                  node.errorLocation());
                node.normalizeAlong(axis);
            },
            py::arg("axis"))
        .def("fill_uniform", [](const FactorHandle& f) { f.as<FactorNode>().fillUniform(); })
        .def(
            "fill_random", [](const FactorHandle& f, std::uint64_t seed) { f.as<FactorNode>().fillRandom(seed); },
            py::arg("seed"));

    m.def(
        "inference_methods",
        [] {
            py::dict methods;
            for (const InferenceRegistry::Method& method : InferenceRegistry::methods()) {
                py::dict settings;
                for (const InferenceRegistry::Setting& setting : method.settings) {
                    py::dict d;
                    d["default"] = setting.defaultValue;
                    d["allowed"] = setting.allowed();
                    d["summary"] = setting.summary;
                    settings[py::str(setting.key)] = d;
                }
                py::dict d;
                d["summary"] = method.summary;
                d["settings"] = settings;
                d["decodes_map"] = method.decodesMap;
                methods[py::str(method.name)] = d;
            }
            return methods;
        },
        "Every inference method of the registry: name -> {'summary', 'settings': {key: {'default', 'allowed', "
        "'summary'}}, 'decodes_map'}");
    m.def("read_model", &readModel, py::arg("path"),
          "Reads a .fg or .uai file into a new setup holding one FactorGraph named after the file, and returns it");
}

}  // namespace Bindings
