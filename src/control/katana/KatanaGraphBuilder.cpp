#include "control/katana/KatanaGraphBuilder.h"

#include "datasources/DataVariable.h"
#include "datasources/katana/KatanaBaseModel.h"
#include "factorgraph/FactorGraph.h"
#include "factorgraph/FactorNode.h"
#include "factorgraph/VariableNode.h"
#include "framework/FWError.h"
#include "trainers/EMTrainer.h"
#include "trainers/GraphTrainer.h"

#include <QStringList>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

const char* const radialWiring = "X,Y,H1; H1,A1,H2; H2,Z,A2; H2,A3,A4";
const char* const separatedWiring = "X,Y,H1; H1,Z,H2; H2,A1,A2; H2,A3,A4";

namespace {
// The factors' variable names; throws FWError naming the wiring's problem.
std::vector<QStringList> parseWiring(const QString& wiring, const FWSerializable& where) {
    const QStringList known = KatanaBaseModel::standardVariableNames() + QStringList{"H1", "H2"};
    auto refuse = [&](const std::string& problem) {
        throw FWError("the wiring '" + wiring.toStdString() + "' " + problem, where.errorLocation());
    };
    std::vector<QStringList> factors;
    std::set<QString> used;
    for (const QString& factorText : wiring.split(QLatin1Char(';'))) {
        QStringList names;
        for (const QString& name : factorText.split(QLatin1Char(','))) names << name.trimmed();
        if (names.size() > 3) refuse("joins " + std::to_string(names.size()) + " variables in one factor (at most 3)");
        for (const QString& name : names) {
            if (!known.contains(name)) refuse("names '" + name.toStdString() + "', not one of X Y Z A1-A4 H1 H2");
            if (names.count(name) > 1) refuse("repeats '" + name.toStdString() + "' in one factor");
            used.insert(name);
        }
        factors.push_back(names);
    }
    for (const QString& name : KatanaBaseModel::standardVariableNames())
        if (!used.count(name)) refuse("leaves '" + name.toStdString() + "' out");
    // Connected: grow the set of variables reachable from the first factor.
    std::set<QString> reached(factors.front().begin(), factors.front().end());
    for (bool grew = true; grew;) {
        grew = false;
        for (const QStringList& f : factors) {
            const bool touches = std::any_of(f.begin(), f.end(), [&](const QString& n) { return reached.count(n); });
            if (touches)
                for (const QString& n : f) grew = reached.insert(n).second || grew;
        }
    }
    if (reached.size() != used.size()) refuse("is not connected");
    return factors;
}
}  // namespace

KatanaGraphParts buildKatanaGraph(FWSerializable& parent, KatanaBaseModel& arm, const KatanaGraphShape& shape,
                                  const QString& prefix) {
    if (shape.observedStates < 2 || shape.hidden1States < 2 || shape.hidden2States < 2)
        throw FWError("the Katana graph needs at least 2 states per variable (observed " +
                          std::to_string(shape.observedStates) + ", H1 " + std::to_string(shape.hidden1States) +
                          ", H2 " + std::to_string(shape.hidden2States) + ")",
                      parent.errorLocation());
    const std::vector<QStringList> wiring = parseWiring(shape.wiring, parent);
    arm.createStandardVariables(shape.observedStates);

    auto* graph = new FactorGraph(prefix + QStringLiteral("graph"), &parent);
    // Laid out as Fig. 3.20 reads: Cartesian inputs left, angles right.
    const std::map<QString, QPointF> at = {
        {QStringLiteral("X"), {-300, -80}}, {QStringLiteral("Y"), {-300, 80}},  {QStringLiteral("Z"), {-100, 160}},
        {QStringLiteral("A1"), {300, -160}}, {QStringLiteral("A2"), {300, -60}}, {QStringLiteral("A3"), {300, 60}},
        {QStringLiteral("A4"), {300, 160}},
    };
    std::map<QString, VariableNode*> node;
    for (const QString& name : KatanaBaseModel::standardVariableNames()) {
        DataVariable* v = arm.variable(name);
        VariableNode* n = graph->addVariable(name, v->states(), at.at(name));
        n->setObserved(true);
        n->setEvidenceSource(v);
        node[name] = n;
    }
    VariableNode* h1 = graph->addVariable(QStringLiteral("H1"), shape.hidden1States, QPointF(-150, 0));
    VariableNode* h2 = graph->addVariable(QStringLiteral("H2"), shape.hidden2States, QPointF(80, 0));
    node[QStringLiteral("H1")] = h1;
    node[QStringLiteral("H2")] = h2;

    auto* trainer = new GraphTrainer(prefix + QStringLiteral("trainer"), &parent);
    trainer->setGraph(graph);
    trainer->setDataModel(&arm);
    quint64 seed = shape.seed;
    for (std::size_t k = 0; k < wiring.size(); ++k) {
        std::vector<VariableNode*> scope;
        QPointF centre;
        for (const QString& name : wiring[k]) {
            scope.push_back(node.at(name));
            centre += node.at(name)->position();
        }
        // Each factor between its variables, moved down from their centre
        // until it is clear of every node placed so far (a hidden variable
        // often sits right at that centre).
        centre /= static_cast<double>(scope.size());
        const auto near = [&](const Node* placed, const QPointF& p) {
            return std::abs(placed->position().x() - p.x()) < 90 && std::abs(placed->position().y() - p.y()) < 60;
        };
        const auto crowded = [&](const QPointF& p) {
            for (const VariableNode* v : graph->variables())
                if (near(v, p)) return true;
            for (const FactorNode* placed : graph->factors())
                if (near(placed, p)) return true;
            return false;
        };
        while (crowded(centre)) centre += QPointF(0, 30);
        FactorNode* f = graph->addFactor(QStringLiteral("F%1").arg(k + 1), scope, centre);
        f->fillRandom(seed++);
        auto* em = new EMTrainer(QStringLiteral("EM ") + f->name(), trainer);
        em->setFactor(f);
    }
    return {graph, trainer};
}
