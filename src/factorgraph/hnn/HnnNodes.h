#pragma once

#include "factorgraph/FactorNode.h"
#include "factorgraph/VariableNode.h"

#include <memory>

namespace hnn {
class SumRule;
}

// The node types of a hierarchical navigation network (§4.4, Figs. 4.4 and
// 4.7) as nodes of an ordinary FactorGraph. The directed message flow of
// the network comes from the factor-like nodes' message rules
// (HnnMessageRules.h): each sends the HNN message to its output variable
// (axis 0) and uniform messages back, so that belief propagation leaves
// every variable forwarding the one message that reaches it from upstream.
// HnnGraphBuilder creates a whole network, HnnGraphBinding finds it in a
// graph and converts it to and from the compiled HnnNetwork.
//
// Levels: the world's position and the destination enter at level -1 (the
// nodes P(-1), D(-1)); the levels of the network are 0 .. L-1; the maps
// V(h), W(h) lead from level h to h+1 (h = -1 .. L-2); F(h) sends subgoals
// from level h+1 down to level h (h = 0 .. L-2).

// Variable-like HNN nodes with a level (abstract).
class HnnVariableNode : public VariableNode {
public:
    static constexpr int maximumLevel = 255;

    explicit HnnVariableNode(const QString& name = QString(), FWSerializable* parent = nullptr);
    QString getType() const override { return QStringLiteral("HnnVariableNode"); }
    void serializeParameters(FWParameterSynchronizationInterface& archive) override;

    int level() const { return level_; }
    // Throws FWError for a level outside [minimumLevel(), maximumLevel].
    void setLevel(int level);
    // -1 for the nodes that exist at the input level, else 0.
    virtual int minimumLevel() const { return 0; }

private:
    int level_ = 0;
};

// P(h): the current position at level h; P(-1) is the world's position
// (one state per position, clamped to the current one).
class HnnPositionNode : public HnnVariableNode {
public:
    using HnnVariableNode::HnnVariableNode;
    QString getType() const override { return QStringLiteral("HnnPositionNode"); }
    int minimumLevel() const override { return -1; }
};

// D(h): the destination at level h; D(-1) is the world's destination.
class HnnDestinationNode : public HnnVariableNode {
public:
    using HnnVariableNode::HnnVariableNode;
    QString getType() const override { return QStringLiteral("HnnDestinationNode"); }
    int minimumLevel() const override { return -1; }
};

// S(h): the subgoals at level h (the + node's weighted sum, eq. 4.5).
class HnnSubgoalNode : public HnnVariableNode {
public:
    using HnnVariableNode::HnnVariableNode;
    QString getType() const override { return QStringLiteral("HnnSubgoalNode"); }
};

// g(h): the subgoals F(h) proposes (eq. 4.3) on their way to the + node.
// Fig. 4.7 draws F(h) -> + as a direct edge between two square nodes; a
// bipartite factor graph needs a variable between two factors, and this is
// it (it forwards F(h)'s message like every HNN variable).
class HnnInstructionNode : public HnnVariableNode {
public:
    using HnnVariableNode::HnnVariableNode;
    QString getType() const override { return QStringLiteral("HnnInstructionNode"); }
};

// A: the elementary action (K states); its belief is G's message.
class HnnActionNode : public VariableNode {
public:
    using VariableNode::VariableNode;
    QString getType() const override { return QStringLiteral("HnnActionNode"); }
};

// Factor-like HNN nodes with a level (abstract).
class HnnFactorNode : public FactorNode {
public:
    static constexpr int maximumLevel = HnnVariableNode::maximumLevel;

    explicit HnnFactorNode(const QString& name = QString(), FWSerializable* parent = nullptr);
    QString getType() const override { return QStringLiteral("HnnFactorNode"); }
    void serializeParameters(FWParameterSynchronizationInterface& archive) override;

    int level() const { return level_; }
    // Throws FWError for a level outside [minimumLevel(), maximumLevel].
    void setLevel(int level);
    virtual int minimumLevel() const { return 0; }

private:
    int level_ = 0;
};

// V(h) (eq. 4.1), h = -1 .. L-2: axes (P(h+1), P(h)), the output first, so
// that the table (first axis fastest) is HnnMap::weights,
// t[i + n(h+1) * j] = v_ij. With any other number of axes the node is an
// ordinary factor (no rule) until it is wired as a map.
class HnnPositionMapNode : public HnnFactorNode {
public:
    using HnnFactorNode::HnnFactorNode;
    QString getType() const override { return QStringLiteral("HnnPositionMapNode"); }
    int minimumLevel() const override { return -1; }
    std::shared_ptr<const FactorMessageRule> messageRule() const override;
};

// W(h) (eq. 4.2): the same over (D(h+1), D(h)).
class HnnDestinationMapNode : public HnnFactorNode {
public:
    using HnnFactorNode::HnnFactorNode;
    QString getType() const override { return QStringLiteral("HnnDestinationMapNode"); }
    int minimumLevel() const override { return -1; }
    std::shared_ptr<const FactorMessageRule> messageRule() const override;
};

// F(h) (eq. 4.3), h = 0 .. L-2: axes (g(h) [k], P(h) [i], S(h+1) [j]); the
// table is HnnNetwork::instructor(h), f[(j * n + i) * n + k]. A rule only
// with three axes.
class HnnInstructorNode : public HnnFactorNode {
public:
    using HnnFactorNode::HnnFactorNode;
    QString getType() const override { return QStringLiteral("HnnInstructorNode"); }
    std::shared_ptr<const FactorMessageRule> messageRule() const override;
};

// The + node at level h (eqs. 4.5-4.7): axes (S(h), D(h), g(h)); at the
// top level L-1 there is no instructor above, and the node has the axes
// (S, D) only (its subgoals are the destination). The rule does not read the
// table; it stays all ones (a table over three axes of n states has n^3
// entries: acceptable for the level sizes of §4.6, n <= 64). A rule only
// with two or three axes of equal state counts.
class HnnSumNode : public HnnFactorNode {
public:
    explicit HnnSumNode(const QString& name = QString(), FWSerializable* parent = nullptr);
    QString getType() const override { return QStringLiteral("HnnSumNode"); }
    void serializeParameters(FWParameterSynchronizationInterface& archive) override;
    std::shared_ptr<const FactorMessageRule> messageRule() const override;

    // alpha of eq. 4.5: the destination's weight against the level above
    // (default 0.9, §4.4.5). Throws FWError outside [0, 1]. Without effect
    // at the top level.
    double destinationWeight() const { return alpha_; }
    void setDestinationWeight(double alpha);

private:
    double alpha_ = 0.9;
    std::shared_ptr<const hnn::SumRule> rule_;
};

// G: axes (A [k], P(0) [i], S(0) [j]); the table is
// HnnNetwork::actionInstructor(), [(j * n(0) + i) * K + k]. The rule of F.
class HnnActionInstructorNode : public FactorNode {
public:
    using FactorNode::FactorNode;
    QString getType() const override { return QStringLiteral("HnnActionInstructorNode"); }
    std::shared_ptr<const FactorMessageRule> messageRule() const override;
};
