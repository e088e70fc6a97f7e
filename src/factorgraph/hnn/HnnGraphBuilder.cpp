#include "factorgraph/hnn/HnnGraphBuilder.h"

#include "factorgraph/FactorGraph.h"
#include "factorgraph/hnn/HnnNetwork.h"
#include "factorgraph/hnn/HnnNodes.h"
#include "framework/FWError.h"

#include <QPointF>

#include <string>

const char* const hnnGraphInference = "bp[schedule=seq,loopy=1,tol=1e-12,maxiter=200]";

namespace {

std::size_t at(int h) { return static_cast<std::size_t>(h); }

// The canvas layout (scene units; node items are about 100 x 50). Level h
// has a row of variables at y = -rowPitch * h and, between it and the next
// level, a row of its maps, instructor and instruction node.
constexpr double rowPitch = 300;
constexpr double columnPitch = 170;
// Columns: P and V | F and G | S and g | + | D and W.
constexpr double xPosition = 0, xInstructor = columnPitch, xSubgoal = 2 * columnPitch, xSum = 3 * columnPitch,
                 xDestination = 4 * columnPitch;

double levelY(int h) { return -rowPitch * h; }
double betweenY(int h) { return levelY(h) - rowPitch / 2; }  // between level h and h + 1

QString levelled(const char* letter, int level) { return QStringLiteral("%1(%2)").arg(QLatin1String(letter)).arg(level); }

template <class T>
T* variable(FactorGraph& graph, const QString& name, int level, int states, QPointF at) {
    auto* v = new T(name, &graph);
    v->setLevel(level);
    v->setStates(states);
    v->setPosition(at);
    return v;
}

template <class T>
T* factor(FactorGraph& graph, const QString& name, const std::vector<VariableNode*>& axes, QPointF at) {
    auto* f = new T(name, &graph);
    f->setPosition(at);
    for (VariableNode* v : axes) f->connect(v);
    return f;
}

bool isHnnNode(const FWSerializable* node) {
    return dynamic_cast<const HnnVariableNode*>(node) || dynamic_cast<const HnnFactorNode*>(node) ||
           dynamic_cast<const HnnActionNode*>(node) || dynamic_cast<const HnnActionInstructorNode*>(node);
}

}  // namespace

void buildHnnGraph(FactorGraph& graph, int positions, int actions, const std::vector<int>& levels, double alpha) {
    auto refuse = [&graph](const std::string& problem) {
        throw FWError("cannot build a hierarchical navigation network in graph '" + graph.name().toStdString() +
                          "': " + problem,
                      graph.errorLocation());
    };
    HnnShape shape;
    shape.positions = positions;
    shape.actions = actions;
    shape.levels = levels;
    const std::string problem = shape.problem();
    if (!problem.empty()) refuse(problem);
    if (!(alpha >= 0.0 && alpha <= 1.0)) refuse("the destination weight must lie in [0, 1], not " + std::to_string(alpha));
    for (const FWSerializable* child : graph.children())
        if (isHnnNode(child))
            refuse("it holds HNN nodes already ('" + child->name().toStdString() + "'); one graph holds one network");
    const int L = shape.levelCount();
    // The largest tables, checked before any node exists.
    const double limit = static_cast<double>(FactorNode::maxTableEntries());
    auto checkSize = [&](double entries, const std::string& what) {
        if (entries > limit)
            refuse(what + " would have " + std::to_string(static_cast<long long>(entries)) +
                   " entries, more than the " + std::to_string(FactorNode::maxTableEntries()) +
                   " a factor may have (the graph form suits levels of up to a few hundred states)");
    };
    const auto n = [&levels](int h) { return static_cast<double>(levels[at(h)]); };
    checkSize(n(0) * positions, "V(-1)");
    for (int h = 0; h < L; ++h) {
        checkSize(h + 1 < L ? n(h) * n(h) * n(h) : n(h) * n(h), "+(" + std::to_string(h) + ")");
        if (h + 1 < L) checkSize(n(h) * n(h) * n(h + 1), "F(" + std::to_string(h) + ")");
    }
    checkSize(n(0) * n(0) * actions, "G");

    // Variables: the inputs and A underneath level 0, then level by level.
    std::vector<HnnPositionNode*> P;
    std::vector<HnnDestinationNode*> D;
    std::vector<HnnSubgoalNode*> S;
    std::vector<HnnInstructionNode*> g;
    P.push_back(variable<HnnPositionNode>(graph, QStringLiteral("position"), -1, positions,
                                          QPointF(xPosition, levelY(-1))));
    D.push_back(variable<HnnDestinationNode>(graph, QStringLiteral("destination"), -1, positions,
                                             QPointF(xDestination, levelY(-1))));
    auto* A = new HnnActionNode(QStringLiteral("A"), &graph);
    A->setStates(actions);
    A->setPosition(QPointF(xInstructor, levelY(-1)));
    for (int h = 0; h < L; ++h) {
        const int states = levels[at(h)];
        P.push_back(variable<HnnPositionNode>(graph, levelled("P", h), h, states, QPointF(xPosition, levelY(h))));
        D.push_back(
            variable<HnnDestinationNode>(graph, levelled("D", h), h, states, QPointF(xDestination, levelY(h))));
        S.push_back(variable<HnnSubgoalNode>(graph, levelled("S", h), h, states, QPointF(xSubgoal, levelY(h))));
        if (h + 1 < L)
            g.push_back(
                variable<HnnInstructionNode>(graph, levelled("g", h), h, states, QPointF(xSubgoal, betweenY(h))));
    }
    auto p = [&P](int h) -> VariableNode* { return P[at(h + 1)]; };
    auto d = [&D](int h) -> VariableNode* { return D[at(h + 1)]; };

    // Factors in the direction the messages flow (the sequential schedule
    // takes them in this order): up through the maps, down through the +
    // nodes and instructors, out at G.
    for (int h = -1; h + 1 < L; ++h) {
        auto* v = factor<HnnPositionMapNode>(graph, levelled("V", h), {p(h + 1), p(h)}, QPointF(xPosition, betweenY(h)));
        auto* w = factor<HnnDestinationMapNode>(graph, levelled("W", h), {d(h + 1), d(h)},
                                                QPointF(xDestination, betweenY(h)));
        v->setLevel(h);
        w->setLevel(h);
        // HnnNetwork's start: every column uniform.
        const std::vector<double> uniform(v->tableSize(), 1.0 / p(h + 1)->states());
        v->setTable(uniform);
        w->setTable(uniform);
    }
    for (int h = L - 1; h >= 0; --h) {
        std::vector<VariableNode*> axes = {S[at(h)], d(h)};
        if (h + 1 < L) axes.push_back(g[at(h)]);
        if (h + 1 < L) {
            // F(h) first: it sends g(h), which +(h) reads.
            auto* f = factor<HnnInstructorNode>(graph, levelled("F", h), {g[at(h)], p(h), S[at(h + 1)]},
                                                QPointF(xInstructor, betweenY(h)));
            f->setLevel(h);
            f->setTable(std::vector<double>(f->tableSize(), 0.0));
        }
        auto* plus = factor<HnnSumNode>(graph, levelled("+", h), axes, QPointF(xSum, levelY(h)));
        plus->setLevel(h);
        plus->setDestinationWeight(alpha);
        plus->fillUniform();
    }
    auto* G = factor<HnnActionInstructorNode>(graph, QStringLiteral("G"), {A, p(0), S[0]},
                                              QPointF(xInstructor, betweenY(-1)));
    G->setTable(std::vector<double>(G->tableSize(), 0.0));

    graph.setInference(std::string(hnnGraphInference));
}
