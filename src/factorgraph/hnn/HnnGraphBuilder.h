#pragma once

#include <vector>

class FactorGraph;

// The inference settings an HNN graph runs with: sequential BP, iterating
// even where the graph is a tree (one level), until the beliefs stop
// changing. The factors are in the network's order, so one sweep reaches
// the fixed point and the next confirms it.
extern const char* const hnnGraphInference;

// Adds a complete hierarchical navigation network (Figs. 4.4, 4.7) to
// `graph`: `positions` world positions, `actions` actions, levels[h] states
// at level h, the + nodes' destination weight `alpha`.
//
// Names: "position" and "destination" for P(-1) and D(-1) (the inputs the
// world clamps), "P(h)", "D(h)", "S(h)", "g(h)", "V(h)", "W(h)", "F(h)",
// "+(h)" with the level in brackets, "G" and "A". Axes as HnnNodes.h
// gives them. Layout on the canvas as in Fig. 4.4: the position side on the
// left, the destination side on the right, level 0 at the bottom and each
// level above the one below it, the inputs, G and A underneath. Tables:
// HnnNetwork's initial state (maps uniform, 1 / outputs; instructors and G
// zero; + nodes ones). The graph's inference becomes hnnGraphInference.
//
// Refuses (FWError naming the graph, before anything is added) a bad shape
// (HnnShape::problem), an alpha outside [0, 1], levels whose tables would be
// larger than FactorNode::maxTableEntries() (the + node's and F's tables
// have n^3 entries: the graph form suits levels up to a few hundred states;
// the compiled HnnNetwork has no such limit), and a graph that holds HNN
// nodes already.
void buildHnnGraph(FactorGraph& graph, int positions, int actions, const std::vector<int>& levels, double alpha = 0.9);
