#include "control/katana/KatanaGraphBuilder.h"

#include "datasources/DataVariable.h"
#include "datasources/katana/KatanaBaseModel.h"
#include "factorgraph/FactorGraph.h"
#include "factorgraph/FactorNode.h"
#include "factorgraph/VariableNode.h"
#include "framework/FWError.h"
#include "trainers/EMTrainer.h"
#include "trainers/GraphTrainer.h"

#include <map>

KatanaGraphParts buildKatanaGraph(FWSerializable& parent, KatanaBaseModel& arm, const KatanaGraphShape& shape,
                                  const QString& prefix) {
    if (shape.observedStates < 2 || shape.hidden1States < 2 || shape.hidden2States < 2)
        throw FWError("the Katana graph needs at least 2 states per variable (observed " +
                          std::to_string(shape.observedStates) + ", H1 " + std::to_string(shape.hidden1States) +
                          ", H2 " + std::to_string(shape.hidden2States) + ")",
                      parent.errorLocation());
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
    const bool radial = shape.topology == KatanaTopology::Radial;
    const std::vector<std::pair<QString, std::vector<VariableNode*>>> factors = {
        {QStringLiteral("F1"), {node["X"], node["Y"], h1}},
        {QStringLiteral("F2"), {h1, radial ? node["A1"] : node["Z"], h2}},
        {QStringLiteral("F3"), {h2, radial ? node["Z"] : node["A1"], node["A2"]}},
        {QStringLiteral("F4"), {h2, node["A3"], node["A4"]}},
    };
    const std::vector<QPointF> factorAt = {{-230, 0}, {-40, 60}, {200, -110}, {200, 110}};

    auto* trainer = new GraphTrainer(prefix + QStringLiteral("trainer"), &parent);
    trainer->setGraph(graph);
    trainer->setDataModel(&arm);
    quint64 seed = shape.seed;
    for (std::size_t k = 0; k < factors.size(); ++k) {
        FactorNode* f = graph->addFactor(factors[k].first, factors[k].second, factorAt[k]);
        f->fillRandom(seed++);
        auto* em = new EMTrainer(QStringLiteral("EM ") + f->name(), trainer);
        em->setFactor(f);
    }
    return {graph, trainer};
}
