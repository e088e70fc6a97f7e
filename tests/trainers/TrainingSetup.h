#pragma once

// A small training setup for the trainer tests: a RecordedDataModel whose
// quantities hold discrete states (value = state + 0.5, so single-state
// encoding gives back the state), a FactorGraph with observed and hidden
// variable nodes, and a GraphTrainer linked to both.

#include "datasources/DataModel.h"
#include "datasources/DataVariable.h"
#include "factorgraph/FactorGraph.h"
#include "factorgraph/FactorNode.h"
#include "factorgraph/VariableNode.h"
#include "framework/FWRoot.h"
#include "trainers/GraphTrainer.h"

#include <QStringList>

#include <memory>
#include <random>
#include <set>
#include <tuple>
#include <vector>

struct TrainingSetup {
    std::unique_ptr<FWRoot> root = std::make_unique<FWRoot>();
    RecordedDataModel* model = nullptr;
    FactorGraph* graph = nullptr;
    GraphTrainer* trainer = nullptr;

    explicit TrainingSetup(const QStringList& quantities) {
        model = new RecordedDataModel(QStringLiteral("data"), root.get());
        model->setQuantities(quantities);
        graph = new FactorGraph(QStringLiteral("graph"), root.get());
        trainer = new GraphTrainer(QStringLiteral("trainer"), root.get());
        trainer->setGraph(graph);
        trainer->setDataModel(model);
    }

    // An observed variable node of `states` states fed by quantity `quantity`.
    VariableNode* observed(const QString& quantity, int states) {
        DataVariable* dv = model->addVariable(quantity, quantity, states, 0, states);
        VariableNode* node = graph->addVariable(quantity, states);
        node->setObserved(true);
        node->setEvidenceSource(dv);
        return node;
    }

    VariableNode* hidden(const QString& name, int states) { return graph->addVariable(name, states); }

    // One data point of states (one per quantity).
    void append(const std::vector<int>& states) {
        std::vector<double> values;
        for (int s : states) values.push_back(s + 0.5);
        model->appendDataPoint(values);
    }
};

// Samples joint configurations from a table in the engine's memory order
// (first axis fastest), reproducibly for a seed.
class TableSampler {
public:
    TableSampler(const std::vector<double>& table, std::vector<int> dims, unsigned seed)
        : dims_(std::move(dims)), distribution_(table.begin(), table.end()), random_(seed) {}

    std::vector<int> next() {
        std::size_t index = distribution_(random_);
        std::vector<int> states;
        for (int d : dims_) {
            states.push_back(static_cast<int>(index % static_cast<std::size_t>(d)));
            index /= static_cast<std::size_t>(d);
        }
        return states;
    }

private:
    std::vector<int> dims_;
    std::discrete_distribution<std::size_t> distribution_;
    std::mt19937 random_;
};

// Model (e) in small (Fig. 3.9 / eq. 3.6): F(A, A+1, H) G(H, S, M), H
// hidden, random starting tables (symmetric ones would leave the hidden
// states indistinguishable), and 1500 points of a noisy pendulum-like rule
// A+1 = A + S + M - 2 (mod 5); few states, so the points repeat their
// patterns many times.
struct HiddenVariableModel {
    TrainingSetup setup{QStringList{"a", "a1", "s", "m"}};
    FactorNode *f1 = nullptr, *f2 = nullptr;
    std::set<std::tuple<int, int, int, int>> patterns;

    HiddenVariableModel() {
        VariableNode* a = setup.observed("a", 5);
        VariableNode* a1 = setup.observed("a1", 5);
        VariableNode* s = setup.observed("s", 3);
        VariableNode* m = setup.observed("m", 3);
        VariableNode* h = setup.hidden("h", 3);
        f1 = setup.graph->addFactor("F", {a, a1, h});
        f2 = setup.graph->addFactor("G", {h, s, m});
        f1->fillRandom(1);
        f2->fillRandom(2);
        std::mt19937 random(5);
        std::uniform_int_distribution<int> state5(0, 4), state3(0, 2), noise(0, 9);
        for (int i = 0; i < 1500; ++i) {
            const int av = state5(random), sv = state3(random), mv = state3(random);
            int next = (av + sv + mv - 2 + 5) % 5;
            if (noise(random) == 0) next = state5(random);
            setup.append({av, next, sv, mv});
            patterns.emplace(av, next, sv, mv);
        }
    }
};
