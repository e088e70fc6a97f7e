#pragma once

#include "factorgraph/hnn/HnnNetwork.h"

#include <QString>

#include <vector>

class FactorGraph;
class Node;
class HnnPositionNode;
class HnnDestinationNode;
class HnnSubgoalNode;
class HnnInstructionNode;
class HnnActionNode;
class HnnPositionMapNode;
class HnnDestinationMapNode;
class HnnInstructorNode;
class HnnSumNode;
class HnnActionInstructorNode;

// The HNN nodes of a FactorGraph, found by type and level, and the
// conversion between them and the compiled HnnNetwork that exploration,
// training and evaluation run on.
//
// The constructor checks that the graph holds one complete network: every
// node of levels -1 .. L-1 (L = 1 + the highest level of a P, D or S node)
// exactly once, the state counts (P(-1) and D(-1): the world's positions;
// P(h), D(h), S(h), g(h): n(h); A: the actions), every factor's axes in
// the order of HnnNodes.h, and no other factor attached to the network's
// variables. Other nodes may share the graph. Anything else is refused with
// an FWError that names the graph and what is wrong.
//
// A binding describes the graph as it was when it was made: make a new one
// after deleting or rewiring nodes.
class HnnGraphBinding {
public:
    explicit HnnGraphBinding(FactorGraph& graph);

    FactorGraph& graph() const { return *graph_; }
    const HnnShape& shape() const { return shape_; }
    int levelCount() const { return shape_.levelCount(); }

    /// @name The nodes
    /// @{
    HnnPositionNode* position(int h) const;        // h = -1 .. L-1
    HnnDestinationNode* destination(int h) const;  // h = -1 .. L-1
    HnnSubgoalNode* subgoal(int h) const;          // h = 0 .. L-1
    HnnInstructionNode* instruction(int h) const;  // h = 0 .. L-2
    HnnActionNode* action() const { return action_; }
    HnnPositionMapNode* positionMap(int h) const;        // h = -1 .. L-2
    HnnDestinationMapNode* destinationMap(int h) const;  // h = -1 .. L-2
    HnnInstructorNode* instructor(int h) const;          // h = 0 .. L-2
    HnnSumNode* sum(int h) const;                        // h = 0 .. L-1
    HnnActionInstructorNode* actionInstructor() const { return actionInstructor_; }
    /// @}

    // A new network with the graph's tables and the + nodes' destination
    // weight (the nodes below the top level must agree on it; the top
    // level's is used only when there is no other). Throws FWError when a
    // table no longer has its size or the weights differ.
    HnnNetwork compile() const;
    // Writes the network's tables (and its destination weight, into every +
    // node) back into the graph through FactorNode::setTable, as any table
    // edit. Throws FWError when the network's shape is not the graph's.
    void store(const HnnNetwork& network);

    // Clamps P(-1) to `position` and D(-1) to `destination`.
    void setPositionAndDestination(int position, int destination);

    // How the network's nodes are called in messages and by the builder:
    // "P(0)", "V(-1)", "+(1)", "G", "A"; for nodes of other types the name.
    static QString label(const Node& node);

private:
    [[noreturn]] void fail(const std::string& problem) const;

    FactorGraph* graph_;
    HnnShape shape_;
    // Index h + 1 for the vectors that start at level -1.
    std::vector<HnnPositionNode*> positions_;
    std::vector<HnnDestinationNode*> destinations_;
    std::vector<HnnSubgoalNode*> subgoals_;
    std::vector<HnnInstructionNode*> instructions_;
    std::vector<HnnPositionMapNode*> positionMaps_;
    std::vector<HnnDestinationMapNode*> destinationMaps_;
    std::vector<HnnInstructorNode*> instructors_;
    std::vector<HnnSumNode*> sums_;
    HnnActionNode* action_ = nullptr;
    HnnActionInstructorNode* actionInstructor_ = nullptr;
};
