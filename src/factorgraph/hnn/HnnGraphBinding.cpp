#include "factorgraph/hnn/HnnGraphBinding.h"

#include "factorgraph/FactorGraph.h"
#include "factorgraph/hnn/HnnNodes.h"
#include "framework/FWError.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

namespace {

std::size_t at(int h) { return static_cast<std::size_t>(h); }

std::string text(const QString& s) { return s.toStdString(); }

// "F(1)", or "P(-1) ('position')" when the node's name is not its label.
std::string describe(const Node& node) {
    const QString label = HnnGraphBinding::label(node);
    if (label == node.name()) return text(label);
    return text(label) + " ('" + text(node.name()) + "')";
}

QString levelled(const char* letter, int level) { return QStringLiteral("%1(%2)").arg(QLatin1String(letter)).arg(level); }

// The nodes of one levelled type, by level.
template <class T>
std::map<int, std::vector<T*>> byLevel(const FactorGraph& graph) {
    std::map<int, std::vector<T*>> result;
    for (T* node : graph.childrenOfType<T>()) result[node->level()].push_back(node);
    return result;
}

}  // namespace

QString HnnGraphBinding::label(const Node& node) {
    if (auto* n = dynamic_cast<const HnnPositionNode*>(&node)) return levelled("P", n->level());
    if (auto* n = dynamic_cast<const HnnDestinationNode*>(&node)) return levelled("D", n->level());
    if (auto* n = dynamic_cast<const HnnSubgoalNode*>(&node)) return levelled("S", n->level());
    if (auto* n = dynamic_cast<const HnnInstructionNode*>(&node)) return levelled("g", n->level());
    if (auto* n = dynamic_cast<const HnnPositionMapNode*>(&node)) return levelled("V", n->level());
    if (auto* n = dynamic_cast<const HnnDestinationMapNode*>(&node)) return levelled("W", n->level());
    if (auto* n = dynamic_cast<const HnnInstructorNode*>(&node)) return levelled("F", n->level());
    if (auto* n = dynamic_cast<const HnnSumNode*>(&node)) return levelled("+", n->level());
    if (dynamic_cast<const HnnActionNode*>(&node)) return QStringLiteral("A");
    if (dynamic_cast<const HnnActionInstructorNode*>(&node)) return QStringLiteral("G");
    return node.name();
}

void HnnGraphBinding::fail(const std::string& problem) const {
    throw FWError("graph '" + text(graph_->name()) + "' is not a complete hierarchical navigation network: " + problem,
                  graph_->errorLocation());
}

HnnGraphBinding::HnnGraphBinding(FactorGraph& graph) : graph_(&graph) {
    const auto P = byLevel<HnnPositionNode>(graph);
    const auto D = byLevel<HnnDestinationNode>(graph);
    const auto S = byLevel<HnnSubgoalNode>(graph);
    const auto g = byLevel<HnnInstructionNode>(graph);
    const auto V = byLevel<HnnPositionMapNode>(graph);
    const auto W = byLevel<HnnDestinationMapNode>(graph);
    const auto F = byLevel<HnnInstructorNode>(graph);
    const auto plus = byLevel<HnnSumNode>(graph);
    const std::vector<HnnActionNode*> A = graph.childrenOfType<HnnActionNode>();
    const std::vector<HnnActionInstructorNode*> G = graph.childrenOfType<HnnActionInstructorNode>();

    // The levels: 0 .. the highest level of a P, D or S node.
    int top = -1;
    if (!P.empty()) top = std::max(top, P.rbegin()->first);
    if (!D.empty()) top = std::max(top, D.rbegin()->first);
    if (!S.empty()) top = std::max(top, S.rbegin()->first);
    if (top < 0) fail("it has no P(0), D(0) or S(0), so no level 0");
    const int L = top + 1;

    // Each node at most once, and only at a level the network has.
    auto checkOnce = [this, top](const auto& nodes, int lowest, int highest, const char* what) {
        for (const auto& [level, list] : nodes) {
            if (list.size() > 1)
                fail("two nodes are " + describe(*list[0]) + " and " + describe(*list[1]) +
                     "; each node of the network exists once");
            if (level < lowest || level > highest)
                fail(describe(*list[0]) + " lies outside the network: " + what +
                     (highest < lowest ? std::string(" exist only below the top level")
                                       : " exist at the levels " + std::to_string(lowest) + " to " +
                                             std::to_string(highest)) +
                     ", and the network's top level (its highest P, D or S node) is " + std::to_string(top));
        }
    };
    checkOnce(g, 0, L - 2, "instruction nodes g(h)");
    checkOnce(V, -1, L - 2, "position maps V(h)");
    checkOnce(W, -1, L - 2, "destination maps W(h)");
    checkOnce(F, 0, L - 2, "instructors F(h)");
    checkOnce(plus, 0, L - 1, "+ nodes");
    checkOnce(P, -1, L - 1, "position nodes P(h)");
    checkOnce(D, -1, L - 1, "destination nodes D(h)");
    checkOnce(S, 0, L - 1, "subgoal nodes S(h)");
    if (A.size() > 1) fail("two nodes are " + describe(*A[0]) + " and " + describe(*A[1]) + "; there is one action node");
    if (G.size() > 1)
        fail("two nodes are " + describe(*G[0]) + " and " + describe(*G[1]) + "; there is one action instructor");

    // Every node present.
    std::vector<std::string> missing;
    auto need = [&missing](const auto& nodes, const char* letter, int from, int to, auto& into) {
        into.assign(at(to - from + 1), nullptr);
        for (int h = from; h <= to; ++h) {
            auto it = nodes.find(h);
            if (it == nodes.end())
                missing.push_back(text(levelled(letter, h)));
            else
                into[at(h - from)] = it->second.front();
        }
    };
    need(P, "P", -1, L - 1, positions_);
    need(D, "D", -1, L - 1, destinations_);
    need(S, "S", 0, L - 1, subgoals_);
    need(g, "g", 0, L - 2, instructions_);
    need(V, "V", -1, L - 2, positionMaps_);
    need(W, "W", -1, L - 2, destinationMaps_);
    need(F, "F", 0, L - 2, instructors_);
    need(plus, "+", 0, L - 1, sums_);
    if (A.empty())
        missing.push_back("A");
    else
        action_ = A.front();
    if (G.empty())
        missing.push_back("G");
    else
        actionInstructor_ = G.front();
    if (!missing.empty()) {
        std::string list;
        for (const std::string& m : missing) list += (list.empty() ? "" : ", ") + m;
        fail("it lacks " + list);
    }

    // State counts.
    shape_.positions = position(-1)->states();
    shape_.actions = action_->states();
    if (destination(-1)->states() != shape_.positions)
        fail(describe(*destination(-1)) + " has " + std::to_string(destination(-1)->states()) + " states, but " +
             describe(*position(-1)) + " has " + std::to_string(shape_.positions) +
             ": both are the world's positions");
    for (int h = 0; h < L; ++h) {
        const int n = position(h)->states();
        shape_.levels.push_back(n);
        std::vector<const VariableNode*> same = {destination(h), subgoal(h)};
        if (h + 1 < L) same.push_back(instruction(h));
        for (const VariableNode* v : same)
            if (v->states() != n)
                fail(describe(*v) + " has " + std::to_string(v->states()) + " states, but " + describe(*position(h)) +
                     " has " + std::to_string(n) + ": every variable of level " + std::to_string(h) +
                     " has the level's number of states");
    }

    // Every factor's axes, in order.
    std::set<const FactorNode*> factors;
    auto axes = [this, &factors](const FactorNode* f, const std::vector<const VariableNode*>& expected,
                                 const char* why) {
        factors.insert(f);
        const std::vector<VariableNode*>& actual = f->variables();
        if (std::equal(actual.begin(), actual.end(), expected.begin(), expected.end())) return;
        auto list = [](const auto& vars) {
            std::string s;
            for (const VariableNode* v : vars) s += (s.empty() ? "" : ", ") + text(label(*v));
            return s.empty() ? std::string("nothing") : s;
        };
        fail(describe(*f) + " must connect " + list(expected) + " in this order (" + why + "), but connects " +
             list(actual));
    };
    for (int h = -1; h + 1 < L; ++h) {
        axes(positionMap(h), {position(h + 1), position(h)}, "the output first");
        axes(destinationMap(h), {destination(h + 1), destination(h)}, "the output first");
    }
    for (int h = 0; h + 1 < L; ++h)
        axes(instructor(h), {instruction(h), position(h), subgoal(h + 1)}, "the output first");
    for (int h = 0; h < L; ++h) {
        if (h + 1 < L)
            axes(sum(h), {subgoal(h), destination(h), instruction(h)}, "the output first");
        else
            axes(sum(h), {subgoal(h), destination(h)}, "the output first; the top level has no instruction");
    }
    axes(actionInstructor_, {action_, position(0), subgoal(0)}, "the output first");

    // Nothing else attached to the network's variables.
    std::vector<const VariableNode*> variables = {action_};
    for (int h = -1; h < L; ++h) {
        variables.push_back(position(h));
        variables.push_back(destination(h));
        if (h >= 0) variables.push_back(subgoal(h));
        if (h >= 0 && h + 1 < L) variables.push_back(instruction(h));
    }
    for (const VariableNode* v : variables)
        for (const FactorNode* f : v->connectedFactors())
            if (!factors.count(f))
                fail("'" + text(f->name()) + "' is connected to " + describe(*v) +
                     " but is not a node of the network; it would change the network's messages");

    const std::string problem = shape_.problem();
    if (!problem.empty()) fail(problem);
}

HnnPositionNode* HnnGraphBinding::position(int h) const { return positions_.at(at(h + 1)); }
HnnDestinationNode* HnnGraphBinding::destination(int h) const { return destinations_.at(at(h + 1)); }
HnnSubgoalNode* HnnGraphBinding::subgoal(int h) const { return subgoals_.at(at(h)); }
HnnInstructionNode* HnnGraphBinding::instruction(int h) const { return instructions_.at(at(h)); }
HnnPositionMapNode* HnnGraphBinding::positionMap(int h) const { return positionMaps_.at(at(h + 1)); }
HnnDestinationMapNode* HnnGraphBinding::destinationMap(int h) const { return destinationMaps_.at(at(h + 1)); }
HnnInstructorNode* HnnGraphBinding::instructor(int h) const { return instructors_.at(at(h)); }
HnnSumNode* HnnGraphBinding::sum(int h) const { return sums_.at(at(h)); }

HnnNetwork HnnGraphBinding::compile() const {
    const int L = levelCount();
    // One destination weight: the + nodes below the top level must agree.
    const HnnSumNode* first = sum(L > 1 ? 0 : L - 1);
    const double alpha = first->destinationWeight();
    for (int h = 1; h + 1 < L; ++h)
        if (sum(h)->destinationWeight() != alpha)
            fail(describe(*sum(h)) + " has the destination weight " + std::to_string(sum(h)->destinationWeight()) +
                 " and " + describe(*first) + " " + std::to_string(alpha) +
                 "; the compiled network has one weight for every level");

    HnnNetwork network(shape_);
    network.setDestinationWeight(alpha);
    auto copy = [this](const FactorNode* f, std::vector<double>& into) {
        if (f->table().size() != into.size())
            fail(describe(*f) + " has a table of " + std::to_string(f->table().size()) + " entries, not " +
                 std::to_string(into.size()) + "; the graph changed after it was bound");
        std::copy(f->table().begin(), f->table().end(), into.begin());
    };
    for (int h = -1; h + 1 < L; ++h) {
        copy(positionMap(h), network.positionMap(h).weights);
        copy(destinationMap(h), network.destinationMap(h).weights);
    }
    for (int h = 0; h + 1 < L; ++h) copy(instructor(h), network.instructor(h));
    copy(actionInstructor_, network.actionInstructor());
    return network;
}

void HnnGraphBinding::store(const HnnNetwork& network) {
    const HnnShape& s = network.shape();
    if (s.positions != shape_.positions || s.actions != shape_.actions || s.levels != shape_.levels)
        throw FWError("graph '" + text(graph_->name()) +
                          "': the network to store has another shape than the graph's network (positions, actions "
                          "or states per level differ)",
                      graph_->errorLocation());
    const double alpha = network.destinationWeight();
    if (!(alpha >= 0.0 && alpha <= 1.0))
        throw FWError("graph '" + text(graph_->name()) + "': the network's destination weight " +
                          std::to_string(alpha) + " is outside [0, 1]",
                      graph_->errorLocation());
    const int L = levelCount();
    std::vector<std::pair<FactorNode*, const std::vector<double>*>> writes;
    for (int h = -1; h + 1 < L; ++h) {
        writes.emplace_back(positionMap(h), &network.positionMap(h).weights);
        writes.emplace_back(destinationMap(h), &network.destinationMap(h).weights);
    }
    for (int h = 0; h + 1 < L; ++h) writes.emplace_back(instructor(h), &network.instructor(h));
    writes.emplace_back(actionInstructor_, &network.actionInstructor());
    // All or nothing: every table is checked before the first is written.
    for (const auto& [node, table] : writes) {
        if (node->table().size() != table->size())
            fail(describe(*node) + " has a table of " + std::to_string(node->table().size()) + " entries, not " +
                 std::to_string(table->size()) + "; the graph changed after it was bound");
        for (const double x : *table)
            if (!std::isfinite(x) || x < 0)
                throw FWError("graph '" + text(graph_->name()) + "': the network's table for " + describe(*node) +
                                  " has the entry " + std::to_string(x) + "; table entries must be finite and >= 0",
                              graph_->errorLocation());
    }
    for (const auto& [node, table] : writes)
        if (node->table() != *table) node->setTable(*table);
    for (int h = 0; h < L; ++h) sum(h)->setDestinationWeight(alpha);
}

void HnnGraphBinding::setPositionAndDestination(int position, int destination) {
    // Both checked before either changes.
    for (const auto& [node, state] : {std::pair<VariableNode*, int>(this->position(-1), position),
                                      std::pair<VariableNode*, int>(this->destination(-1), destination)})
        if (state < 0 || state >= node->states())
            throw FWError("graph '" + text(graph_->name()) + "': " + describe(*node) + " has no state " +
                              std::to_string(state) + " (it has " + std::to_string(node->states()) + ")",
                          node->errorLocation("evidence"));
    this->position(-1)->clamp(position);
    this->destination(-1)->clamp(destination);
}
