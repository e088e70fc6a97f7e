#pragma once

#include <QString>

class FactorGraph;
class FWSerializable;
class GraphTrainer;
class KatanaBaseModel;

// The kinematics factor graph of Fig. 3.20: the observed variables X, Y, Z,
// A1–A4 (the arm's standard DataVariables, `observedStates` states each)
// and two hidden variables H1, H2, joined by factors of degree <= 3. The
// text fixes four factors, two hidden variables and degree <= 3, not which
// variable joins which factor, so the wiring is a parameter: factors
// separated by ';', their variables by ',' ("X,Y,H1; H1,A1,H2; ..."). Two
// wirings are named, both trees (BP on them is exact):
//
//  - separatedWiring: F1(X, Y, H1) F2(H1, Z, H2) F3(H2, A1, A2) F4(H2, A3, A4)
//    — the Cartesian side and the joint side meet only in H2;
//  - radialWiring: F1(X, Y, H1) F2(H1, A1, H2) F3(H2, Z, A2) F4(H2, A3, A4)
//    — the base angle sits next to the horizontal position it decides, and
//    H2 is left to carry what A2–A4 depend on (the reach and height).
//
// The factors start from seeded random tables (EM needs
// asymmetric starting points for hidden states) and each gets an EMTrainer
// under a GraphTrainer linked to the arm.
struct KatanaGraphParts {
    FactorGraph* graph = nullptr;
    GraphTrainer* trainer = nullptr;
};

extern const char* const radialWiring;
extern const char* const separatedWiring;

struct KatanaGraphShape {
    int observedStates = 10;
    int hidden1States = 20;
    int hidden2States = 15;
    quint64 seed = 11;
    QString wiring = QString::fromLatin1(radialWiring);
};

// Creates the graph and its trainer as children of `parent`, named with
// `prefix` ("graph", "trainer"); creates or reconfigures the arm's standard
// variables. Throws FWError (nothing is added) for fewer than 2 states or a
// wiring that names an unknown variable, has a factor of more than three
// variables or of a repeated one, leaves an observed variable out or is not
// connected.
KatanaGraphParts buildKatanaGraph(FWSerializable& parent, KatanaBaseModel& arm, const KatanaGraphShape& shape,
                                  const QString& prefix = QString());
