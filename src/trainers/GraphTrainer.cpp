#include "trainers/GraphTrainer.h"

#include "datasources/DataModel.h"
#include "datasources/DataVariable.h"
#include "factorgraph/FactorGraph.h"
#include "factorgraph/FactorNode.h"
#include "factorgraph/VariableNode.h"
#include "factorgraph/engine/FactorKernels.h"
#include "framework/FWError.h"
#include "framework/FWParameterSynchronizationInterface.h"
#include "framework/FWSerializableFactory.h"
#include "trainers/AbstractTrainer.h"

#include <chrono>
#include <queue>
#include <string>

REGISTER_SERIALIZABLE(GraphTrainer, ExtendedConnectorClass)

namespace {
std::size_t us(int i) { return static_cast<std::size_t>(i); }
std::string quoted(const FWSerializable* s) { return "'" + s->name().toStdString() + "'"; }
}  // namespace

// A trainer that takes part in a round, and the slot of its factor's
// belief buffer (trainers of the same factor share one).
struct GraphTrainer::Participant {
    AbstractTrainer* trainer = nullptr;
    int slot = 0;
};

// An observed variable node and where its evidence comes from. A data
// variable with single-state encoding gives one-hot evidence at
// stateOf(value): its state is read from the trace directly, without
// selecting the data point and building the evidence vector.
struct GraphTrainer::Observed {
    int index = 0;  // compiled variable index
    VariableNode* node = nullptr;
    const DataVariable* singleState = nullptr;  // null: VariableNode::evidence()
    std::size_t column = 0;
    int shift = 0;
};

// Everything a round needs, checked before the first data point.
struct GraphTrainer::Plan {
    int first = 0;
    int last = -1;  // inclusive
    std::vector<Participant> participants;
    std::vector<int> slotFactors;                           // compiled factor index per slot
    std::vector<Observed> observed;
    int batchTurn = -1;                                     // index among the enabled batch trainers
    int batchTrainerCount = 0;
};

GraphTrainer::GraphTrainer(const QString& name, FWSerializable* parent) : ExtendedConnectorClass(name, parent) {
    declareConnectedSerializable(QStringLiteral("graph"), QStringLiteral("FactorGraph"), &graph_,
                                 QStringLiteral("trained factor graph:"));
    declareConnectedSerializable(QStringLiteral("dataModel"), QStringLiteral("DataModel"), &dataModel_,
                                 QStringLiteral("training data:"));
}

GraphTrainer::~GraphTrainer() = default;

void GraphTrainer::serializeParameters(FWParameterSynchronizationInterface& archive) {
    ExtendedConnectorClass::serializeParameters(archive);
    if (archive.openSection(QStringLiteral("GraphTrainer")) == ARCHIVE_OK) {
        synchronizeConnectedSerializable(archive, &graph_);
        synchronizeConnectedSerializable(archive, &dataModel_);
        archive.synchronize(QStringLiteral("firstDataPoint"), firstDataPoint_, FWParameterOptions::range(-1, 2e9));
        archive.synchronize(QStringLiteral("lastDataPoint"), lastDataPoint_, FWParameterOptions::range(-1, 2e9));
        archive.synchronize(QStringLiteral("rounds"), rounds_, FWParameterOptions::range(1, 1e9));
        archive.synchronize(QStringLiteral("stepsDone"), stepsDone_, FWParameterOptions::readOnlyValue());
        archive.synchronize(QStringLiteral("nextBatchTrainer"), nextBatchTrainer_, FWParameterOptions::readOnlyValue());
        archive.synchronize(QStringLiteral("logLikelihoodHistory"), history_, FWParameterOptions::readOnlyValue());
        archive.closeSection();
    }
}

FWError::Location GraphTrainer::here(const char* parameter) const { return errorLocation(parameter); }

void GraphTrainer::setGraph(FactorGraph* graph) { setConnectedSerializable(QStringLiteral("graph"), graph); }
void GraphTrainer::setDataModel(DataModel* model) { setConnectedSerializable(QStringLiteral("dataModel"), model); }

void GraphTrainer::setDataPointRange(int first, int last) {
    if (first < -1 || last < -1 || (first >= 0 && last >= 0 && last < first))
        throw FWError("the data point range [" + std::to_string(first) + ", " + std::to_string(last) +
                          "] is invalid (-1 = from the first / to the last point)",
                      here("firstDataPoint"));
    firstDataPoint_ = first;
    lastDataPoint_ = last;
    contentsChanged();
}

void GraphTrainer::setRounds(int rounds) {
    if (rounds < 1) throw FWError("at least one round, not " + std::to_string(rounds), here("rounds"));
    rounds_ = rounds;
    contentsChanged();
}

std::vector<AbstractTrainer*> GraphTrainer::trainers() const { return childrenOfType<AbstractTrainer>(); }

void GraphTrainer::clearHistory() {
    history_.clear();
    stepsDone_ = 0;
    contentsChanged();
}

void GraphTrainer::validate() const { makePlan(true); }

GraphTrainer::Plan GraphTrainer::makePlan(bool forTraining) const {
    if (!graph_) throw FWError("no factor graph is linked", here("graph"));
    if (!dataModel_) throw FWError("no data model is linked", here("dataModel"));
    dataModel_->validate();
    const int count = dataModel_->dataPointCount();
    if (count == 0)
        throw FWError("data model " + quoted(dataModel_) + " has no data points (record or load a trace first)",
                      here("dataModel"));
    Plan plan;
    plan.first = firstDataPoint_ < 0 ? 0 : firstDataPoint_;
    plan.last = lastDataPoint_ < 0 ? count - 1 : lastDataPoint_;
    if (plan.first >= count || plan.last >= count || plan.last < plan.first)
        throw FWError("the data point range [" + std::to_string(plan.first) + ", " + std::to_string(plan.last) +
                          "] is outside the " + std::to_string(count) + " data points of " + quoted(dataModel_),
                      here("firstDataPoint"));

    const CompiledGraph& compiled = graph_->compiled();
    std::vector<char> isObserved(us(compiled.variableCount()), 0);
    for (VariableNode* node : graph_->variables()) {
        if (!node->observed()) continue;
        FWSerializable* source = node->evidenceSourceObject();
        if (!source)
            throw FWError("observed variable node " + quoted(node) + " is not linked to a data variable", here());
        auto* variable = dynamic_cast<DataVariable*>(source);
        if (!variable || variable->model() != dataModel_)
            throw FWError("observed variable node " + quoted(node) + " takes its evidence from " + quoted(source) +
                              ", which is not a data variable of data model " + quoted(dataModel_),
                          here());
        const int index = graph_->indexOf(node);
        isObserved[us(index)] = 1;
        Observed o;
        o.index = index;
        o.node = node;
        const int column = dataModel_->columnOf(variable->quantity());
        if (variable->encoding() == DataVariable::Encoding::SingleState && variable->states() == node->states() &&
            column >= 0) {
            o.singleState = variable;
            o.column = us(column);
            o.shift = variable->timeShift();
        }
        plan.observed.push_back(o);
    }
    if (!forTraining) return plan;

    std::vector<AbstractTrainer*> enabled;
    for (AbstractTrainer* t : trainers())
        if (t->enabled()) enabled.push_back(t);
    if (enabled.empty()) throw FWError("no trainer is enabled; nothing to train", here());
    std::vector<AbstractTrainer*> batchTrainers;
    for (AbstractTrainer* t : enabled)
        if (t->isBatchTrainer()) batchTrainers.push_back(t);
    plan.batchTrainerCount = static_cast<int>(batchTrainers.size());
    AbstractTrainer* turn = nullptr;
    if (!batchTrainers.empty()) {
        plan.batchTurn = nextBatchTrainer_ % plan.batchTrainerCount;
        turn = batchTrainers[us(plan.batchTurn)];
    }

    for (AbstractTrainer* t : enabled) {
        FactorNode* factor = t->factor();
        if (!factor) throw FWError("trainer " + quoted(t) + " is not bound to a factor node", here());
        const int f = graph_->indexOf(factor);
        if (f < 0)
            throw FWError("trainer " + quoted(t) + ": factor " + quoted(factor) + " is not a node of graph " +
                              quoted(graph_),
                          here());
        if (plan.observed.empty())
            throw FWError("trainer " + quoted(t) + ": the graph has no observed variable; nothing to learn", here());
        // Is any observed variable reachable from the factor? If not, its
        // clamped and unclamped beliefs are equal: the data say nothing about it.
        std::vector<char> seenVariable(us(compiled.variableCount()), 0), seenFactor(us(compiled.factorCount()), 0);
        std::queue<int> factors;
        factors.push(f);
        seenFactor[us(f)] = 1;
        bool reachesObserved = false;
        while (!factors.empty() && !reachesObserved) {
            const int g = factors.front();
            factors.pop();
            for (int a = 0; a < compiled.degree(g); ++a) {
                const int v = compiled.factorVariables(g)[a];
                if (seenVariable[us(v)]) continue;
                seenVariable[us(v)] = 1;
                if (isObserved[us(v)]) reachesObserved = true;
                for (const int* e = compiled.variableEdgesBegin(v); e != compiled.variableEdgesEnd(v); ++e) {
                    const int h = compiled.edgeFactor(*e);
                    if (!seenFactor[us(h)]) {
                        seenFactor[us(h)] = 1;
                        factors.push(h);
                    }
                }
            }
        }
        if (!reachesObserved)
            throw FWError("trainer " + quoted(t) + ": factor " + quoted(factor) +
                              " is connected to no observed variable anywhere in the graph; nothing to learn",
                          here());
        if (t->isBatchTrainer() && t != turn) continue;  // not its turn this round
        Participant p;
        p.trainer = t;
        p.slot = -1;
        for (std::size_t s = 0; s < plan.slotFactors.size(); ++s)
            if (plan.slotFactors[s] == f) p.slot = static_cast<int>(s);
        if (p.slot < 0) {
            p.slot = static_cast<int>(plan.slotFactors.size());
            plan.slotFactors.push_back(f);
        }
        plan.participants.push_back(p);
    }
    return plan;
}

GraphTrainer::RoundReport GraphTrainer::runBatch(const Plan& plan, bool update, const std::atomic<bool>* cancel) {
    const auto start = std::chrono::steady_clock::now();
    RoundReport report;
    const CompiledGraph& compiled = graph_->compiled();
    BPOptions options = graph_->bpOptions();
    options.maxProduct = false;
    options.returnFactorBeliefs = false;  // read in place (factorBelief), never copied
    options.factorBeliefs = true;
    // One BP for the whole round: it holds the compiled graph by reference,
    // which the trainers' table updates change in place; it is made again
    // each round because an edit between rounds may rebuild the graph.
    BeliefPropagation bp(compiled, options);

    // 1. p(X_a) and log Z without evidence, once per update.
    const std::size_t slots = plan.slotFactors.size();
    double unclampedLogZ = 0.0;
    try {
        const InferenceResult unclamped = bp.run(Evidence());
        unclampedLogZ = unclamped.logZ;
        report.exact = unclamped.exact;
    } catch (const FWError& e) {
        throw FWError("without evidence: " + e.problem(), here());
    }
    if (beliefs_.size() < slots) beliefs_.resize(slots);
    if (unclampedBeliefs_.size() < slots) unclampedBeliefs_.resize(slots);
    for (std::size_t s = 0; s < slots; ++s) {
        const MessageView b = bp.factorBelief(plan.slotFactors[s]);
        unclampedBeliefs_[s].assign(b.begin(), b.end());
    }

    // On forests the exact pass leaves every variable->factor message final,
    // so a trained factor's belief is its table times those messages: only
    // the entries where all of them are non-zero are computed (the slice at
    // the observed states), and BP need not form any factor belief itself.
    const bool beliefsFromMessages = compiled.isForest() && options.exactOnTrees;
    if (beliefsFromMessages) options.factorBeliefs = false;
    // The trainers read beliefs and the messages into trained factors, never
    // a factor's message into an observed leaf.
    options.messagesToLeavesAtEvidence = fastPaths_;
    bp.setOptions(options);

    const int points = plan.last - plan.first + 1;
    for (const Participant& p : plan.participants) p.trainer->beginBatch(points);
    Evidence evidence(us(compiled.variableCount()));
    MessageView incoming[FactorKernels::kMaxDegree];
    double clampedLogZSum = 0.0;
    int presented = 0;  // data points whose clamped run is done
    auto cancelled = [&]() {
        if (!cancel || !cancel->load(std::memory_order_relaxed)) return false;
        report.completed = false;
        report.points = presented;
        report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        return true;
    };
    // The clamped run for the evidence now in `evidence`, shared by `count`
    // data points (the first of them is `point`, named in errors).
    auto present = [&](int point, int count) {
        InferenceResult clamped;
        try {
            clamped = bp.run(evidence);
        } catch (const FWError& error) {
            throw FWError("data point " + std::to_string(point) + ": " + error.problem(), here());
        }
        clampedLogZSum += count * clamped.logZ;
        report.exact = report.exact && clamped.exact;
        for (std::size_t s = 0; s < slots; ++s) {
            const int f = plan.slotFactors[s];
            if (beliefsFromMessages) {
                for (int a = 0; a < compiled.degree(f); ++a) incoming[a] = bp.variableToFactor(bp.edgeOf(f, a));
                beliefs_[s].computeFromMessages(compiled.table(f), compiled.factorDims(f), compiled.factorStrides(f),
                                                compiled.degree(f), incoming);
            } else {
                const MessageView b = bp.factorBelief(f);
                beliefs_[s].setDense(b.data, b.size);
            }
        }
        for (const Participant& p : plan.participants) p.trainer->dataPoint(clamped, beliefs_[us(p.slot)], count);
        presented += count;
    };

    // Read every data point's evidence. Points whose observed nodes all get
    // one-hot evidence are grouped by it: equal evidence gives the same
    // clamped run (messages start uniform in every run), so each distinct
    // one-hot pattern is run once and counted with its number of points.
    // Other evidence (population codes, soft evidence) is run point by point.
    const std::size_t observedCount = plan.observed.size();
    groupIndex_.clear();
    groupFirstPoint_.clear();
    groupPoints_.clear();
    groupStates_.clear();
    groupValues_.clear();
    std::string key;
    std::vector<int> pointStates(observedCount);
    std::vector<double> pointValues(observedCount);
    bool allSingleState = fastPaths_;
    for (const Observed& o : plan.observed) allSingleState = allSingleState && o.singleState;
    const std::vector<double>& trace = dataModel_->trace();
    const std::size_t columns = dataModel_->columnCount();
    for (int i = plan.first; i <= plan.last; ++i) {
        if (((i - plan.first) & 63) == 0 && cancelled()) return report;
        key.clear();
        bool oneHot = true;
        if (allSingleState) {
            for (std::size_t o = 0; o < observedCount; ++o) {
                const Observed& observed = plan.observed[o];
                const double value = trace[us(i + observed.shift) * columns + observed.column];
                pointStates[o] = observed.singleState->stateOf(value);
                pointValues[o] = 1.0;
                key.append(reinterpret_cast<const char*>(&pointStates[o]), sizeof(int));
            }
        } else {
            dataModel_->selectDataPoint(i);
            for (std::size_t o = 0; o < observedCount; ++o) {
                const Observed& observed = plan.observed[o];
                std::vector<double>& e = evidence[us(observed.index)];
                try {
                    e = observed.node->evidence();
                } catch (const FWError& error) {
                    throw FWError("data point " + std::to_string(i) + ", variable node " + quoted(observed.node) +
                                      ": " + error.problem(),
                                  error.where());
                }
                if (e.empty())
                    throw FWError("data point " + std::to_string(i) + ": variable node " + quoted(observed.node) +
                                      " got no evidence from its data variable " +
                                      quoted(observed.node->evidenceSourceObject()),
                                  here());
                if (!oneHot || !fastPaths_) continue;
                // A wrong size or all zeros: the run reports it.
                int state = -1;
                oneHot = static_cast<int>(e.size()) == observed.node->states();
                for (std::size_t x = 0; x < e.size() && oneHot; ++x)
                    if (e[x] != 0.0) {
                        oneHot = state < 0;
                        state = static_cast<int>(x);
                    }
                if (!oneHot || state < 0) {
                    oneHot = false;
                    continue;
                }
                pointStates[o] = state;
                pointValues[o] = e[us(state)];
                key.append(reinterpret_cast<const char*>(&pointStates[o]), sizeof(int));
                key.append(reinterpret_cast<const char*>(&pointValues[o]), sizeof(double));
            }
            if (!oneHot || !fastPaths_) {
                present(i, 1);
                continue;
            }
        }
        const auto found = groupIndex_.find(key);
        if (found != groupIndex_.end()) {
            ++groupPoints_[us(found->second)];
            continue;
        }
        groupIndex_.emplace(key, static_cast<int>(groupFirstPoint_.size()));
        groupFirstPoint_.push_back(i);
        groupPoints_.push_back(1);
        groupStates_.insert(groupStates_.end(), pointStates.begin(), pointStates.end());
        groupValues_.insert(groupValues_.end(), pointValues.begin(), pointValues.end());
    }
    // The data variables hold the last point's values, as after selecting
    // every point in turn.
    if (allSingleState) dataModel_->selectDataPoint(plan.last);
    // One clamped run per one-hot pattern, in the order of first appearance.
    for (std::size_t g = 0; g < groupFirstPoint_.size(); ++g) {
        if ((g & 63) == 0 && cancelled()) return report;
        for (std::size_t o = 0; o < observedCount; ++o) {
            const Observed& observed = plan.observed[o];
            std::vector<double>& e = evidence[us(observed.index)];
            e.assign(us(observed.node->states()), 0.0);
            e[us(groupStates_[g * observedCount + o])] = groupValues_[g * observedCount + o];
        }
        present(groupFirstPoint_[g], groupPoints_[g]);
    }
    report.points = points;
    report.logLikelihood = clampedLogZSum - points * unclampedLogZ;

    // 3. Updates, all from the same p(X_a).
    if (update)
        for (const Participant& p : plan.participants) {
            const std::vector<double>& b = unclampedBeliefs_[us(p.slot)];
            p.trainer->endBatch(MessageView{b.data(), b.size()});
        }
    report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return report;
}

GraphTrainer::RoundReport GraphTrainer::trainRound(const std::atomic<bool>* cancel) {
    const Plan plan = makePlan(true);
    const RoundReport report = runBatch(plan, true, cancel);
    if (!report.completed) return report;
    if (plan.batchTrainerCount > 0) nextBatchTrainer_ = (plan.batchTurn + 1) % plan.batchTrainerCount;
    ++stepsDone_;
    history_.push_back(report.logLikelihood);
    contentsChanged();
    return report;
}

std::vector<GraphTrainer::RoundReport> GraphTrainer::train(int rounds, const Progress& progress,
                                                           const std::atomic<bool>* cancel) {
    if (rounds <= 0) rounds = rounds_;
    std::vector<RoundReport> reports;
    for (int r = 1; r <= rounds; ++r) {
        if (cancel && cancel->load()) break;
        const RoundReport report = trainRound(cancel);
        if (!report.completed) break;
        reports.push_back(report);
        if (progress) progress(report, r, rounds);
    }
    return reports;
}

double GraphTrainer::logLikelihood() { return runBatch(makePlan(false), false, nullptr).logLikelihood; }
