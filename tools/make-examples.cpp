// Writes the example setups in examples/ from code, so that they can be
// regenerated after a format change:  build/tools/fgc-make-examples examples
#include "examplemodule/Foo.h"
#include "factorgraph/FactorGraph.h"
#include "factorgraph/FactorNode.h"
#include "factorgraph/VariableNode.h"
#include "framework/FWError.h"
#include "framework/FWSetupFile.h"

#include <QCoreApplication>
#include <QDir>

#include <cmath>
#include <iostream>

namespace {

// Fixed setup ids keep the files stable when they are regenerated.
void save(FWRoot& root, const QString& dir, const QString& name, const QString& uid) {
    root.setSetupUid(uid);
    const QString xml = QDir(dir).filePath(name + QStringLiteral(".xml"));
    FWSetupFile::save(root, xml, FWSetupFile::dataPathFor(xml));
    std::cout << "wrote " << xml.toStdString() << "\n";
}

// The classic sprinkler network as a factor graph of CPDs: cloudy -> sprinkler,
// cloudy -> rain, (sprinkler, rain) -> wet grass; the grass is seen wet.
void sprinkler(const QString& dir) {
    FWRoot root;
    auto* g = new FactorGraph(QStringLiteral("sprinkler"), &root);
    VariableNode* cloudy = g->addVariable(QStringLiteral("cloudy"), 2, QPointF(0, 0));
    VariableNode* sprinklerOn = g->addVariable(QStringLiteral("sprinkler"), 2, QPointF(-160, 160));
    VariableNode* rain = g->addVariable(QStringLiteral("rain"), 2, QPointF(160, 160));
    VariableNode* wet = g->addVariable(QStringLiteral("wetGrass"), 2, QPointF(0, 320));
    // Tables: first axis fastest; state 1 = true.
    g->addFactor(QStringLiteral("P(cloudy)"), {cloudy}, QPointF(0, -90))->setTable({0.5, 0.5});
    g->addFactor(QStringLiteral("P(sprinkler|cloudy)"), {sprinklerOn, cloudy}, QPointF(-90, 80))
        ->setTable({0.5, 0.5, 0.9, 0.1});
    g->addFactor(QStringLiteral("P(rain|cloudy)"), {rain, cloudy}, QPointF(90, 80))->setTable({0.8, 0.2, 0.2, 0.8});
    g->addFactor(QStringLiteral("P(wet|sprinkler,rain)"), {wet, sprinklerOn, rain}, QPointF(0, 240))
        ->setTable({1.0, 0.0, 0.1, 0.9, 0.1, 0.9, 0.01, 0.99});
    wet->clamp(1);
    auto* foo = new Foo(QStringLiteral("foo"), &root);
    foo->content = QStringLiteral("The grass is wet: did it rain?");
    foo->factorGraph = g;
    save(root, dir, QStringLiteral("default"), QStringLiteral("5b0f3a55-6f0e-4c1b-9b9e-000000000001"));
}

// Fig. 3.10-style population codes through a CPD factor: A and B code an
// angle with 12 states each, C = A + B (mod 12); the factor is in CPD mode so
// each output message is computed with the table normalised along its axis.
void populationCodeSum(const QString& dir) {
    FWRoot root;
    auto* g = new FactorGraph(QStringLiteral("population code sum"), &root);
    const int n = 12;
    VariableNode* a = g->addVariable(QStringLiteral("A"), n, QPointF(-160, 0));
    VariableNode* b = g->addVariable(QStringLiteral("B"), n, QPointF(160, 0));
    VariableNode* c = g->addVariable(QStringLiteral("C"), n, QPointF(0, 200));
    FactorNode* f = g->addFactor(QStringLiteral("C = A + B"), {a, b, c}, QPointF(0, 90));
    std::vector<double> table(static_cast<std::size_t>(n * n * n), 0.0);
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) table[static_cast<std::size_t>(i + n * (j + n * ((i + j) % n)))] = 1.0;
    f->setTable(table);
    f->setCpdMode(true);
    // Exponential-decay population codes centred on states 3 and 5 (§3.2.7).
    auto code = [n](int centre) {
        std::vector<double> e(static_cast<std::size_t>(n));
        for (int s = 0; s < n; ++s) {
            const int d = std::min(std::abs(s - centre), n - std::abs(s - centre));
            e[static_cast<std::size_t>(s)] = std::exp(-1.5 * d);
        }
        return e;
    };
    a->setSoftEvidence(code(3));
    b->setSoftEvidence(code(5));
    save(root, dir, QStringLiteral("population-code-sum"), QStringLiteral("5b0f3a55-6f0e-4c1b-9b9e-000000000002"));
}

// A loopy example: a 4x4 Ising-like grid of binary variables.
void grid(const QString& dir) {
    FWRoot root;
    auto* g = new FactorGraph(QStringLiteral("grid 4x4"), &root);
    const int n = 4;
    std::vector<VariableNode*> v;
    for (int r = 0; r < n; ++r)
        for (int c = 0; c < n; ++c)
            v.push_back(g->addVariable(QStringLiteral("x%1%2").arg(r).arg(c), 2, QPointF(200.0 * c, 200.0 * r)));
    const double coupling = std::exp(0.4), field = std::exp(0.2);
    for (int r = 0; r < n; ++r)
        for (int c = 0; c < n; ++c) {
            VariableNode* here = v[static_cast<std::size_t>(r * n + c)];
            g->addFactor(QStringLiteral("h%1%2").arg(r).arg(c), {here}, here->position() + QPointF(50, -50))
                ->setTable({1.0 / field, field});
            if (c + 1 < n)
                g->addFactor(QStringLiteral("J%1%2-right").arg(r).arg(c), {here, v[static_cast<std::size_t>(r * n + c + 1)]},
                             here->position() + QPointF(100, 0))
                    ->setTable({coupling, 1.0 / coupling, 1.0 / coupling, coupling});
            if (r + 1 < n)
                g->addFactor(QStringLiteral("J%1%2-down").arg(r).arg(c), {here, v[static_cast<std::size_t>((r + 1) * n + c)]},
                             here->position() + QPointF(0, 100))
                    ->setTable({coupling, 1.0 / coupling, 1.0 / coupling, coupling});
        }
    save(root, dir, QStringLiteral("grid-4x4"), QStringLiteral("5b0f3a55-6f0e-4c1b-9b9e-000000000003"));
}

}  // namespace

int main(int argc, char** argv) {
    QCoreApplication app(argc, argv);
    if (argc != 2) {
        std::cerr << "usage: fgc-make-examples OUTDIR\n";
        return 2;
    }
    try {
        const QString dir = QString::fromLocal8Bit(argv[1]);
        sprinkler(dir);
        populationCodeSum(dir);
        grid(dir);
    } catch (const FWError& e) {
        std::cerr << "fgc-make-examples: " << e.what() << "\n";
        return 2;
    }
    return 0;
}
