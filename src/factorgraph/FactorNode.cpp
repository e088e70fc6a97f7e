#include "factorgraph/FactorNode.h"

#include "factorgraph/FactorGraph.h"
#include "factorgraph/VariableNode.h"
#include "factorgraph/engine/TableOps.h"
#include "framework/FWAllocationBudget.h"
#include "framework/FWSerializableFactory.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>

REGISTER_SERIALIZABLE(FactorNode, Node)

namespace {
// Upper bound on a table, so that a file or an edit cannot make the program
// allocate more than it can hold.
std::size_t tableLimit = std::size_t(1) << 27;

// Saturates instead of wrapping, so a size check can never be fooled.
std::size_t product(const std::vector<int>& dims) {
    std::size_t n = 1;
    for (int d : dims) {
        const std::size_t k = static_cast<std::size_t>(std::max(d, 0));
        if (k != 0 && n > std::numeric_limits<std::size_t>::max() / k) return std::numeric_limits<std::size_t>::max();
        n *= k;
    }
    return n;
}
}  // namespace

FactorNode::FactorNode(const QString& name, FWSerializable* parent) : Node(name, parent) {}

std::size_t FactorNode::maxTableEntries() { return tableLimit; }
void FactorNode::setMaxTableEntries(std::size_t entries) { tableLimit = entries; }

void FactorNode::serializeParameters(FWParameterSynchronizationInterface& archive) {
    Node::serializeParameters(archive);
    if (archive.openSection(QStringLiteral("FactorNode")) == ARCHIVE_OK) {
        int count = dimensionality();
        archive.synchronize(QStringLiteral("connections"), count,
                            [] {
                                FWParameterOptions o = FWParameterOptions::range(0, 64);
                                o.readOnly = true;
                                return o;
                            }());
        if (archive.isSaving()) {
            for (int i = 0; i < count; ++i) {
                FWSerializableReference ref(variables_[static_cast<std::size_t>(i)]);
                archive.synchronize(QStringLiteral("variable%1").arg(i), ref);
            }
            std::vector<int> shape = dims();
            archive.synchronize(QStringLiteral("shape"), shape, FWParameterOptions::readOnlyValue());
        } else if (variables_.empty()) {
            // Only a freshly created node takes its connections from an
            // archive (the XML loader); an edit never rewires a factor.
            std::vector<FWSerializableReference> refs(static_cast<std::size_t>(count));
            for (int i = 0; i < count; ++i)
                archive.synchronize(QStringLiteral("variable%1").arg(i), refs[static_cast<std::size_t>(i)]);
            std::vector<int> shape;
            archive.synchronize(QStringLiteral("shape"), shape);
            const bool fromFile = std::any_of(refs.begin(), refs.end(),
                                              [](const FWSerializableReference& r) { return r.pendingId() != 0; });
            if (fromFile) {
                // The declared shape is charged to the load's budget now,
                // before any factor of the file allocates its table; the
                // relink checks it against the variables.
                if (!shape.empty()) {
                    if (product(shape) > tableLimit)
                        throw FWError("the table would have " + std::to_string(product(shape)) +
                                          " entries, more than the " + std::to_string(tableLimit) +
                                          " one factor may have",
                                      errorLocation("shape"));
                    FWAllocationBudget::charge(static_cast<std::int64_t>(product(shape)), errorLocation("shape"));
                }
                pendingConnections_ = std::move(refs);
                loadedShape_ = std::move(shape);
            }
        }
        bool cpd = cpd_;
        archive.synchronize(QStringLiteral("cpd"), cpd);
        archive.closeSection();
        if (archive.isLoading() && cpd != cpd_) setCpdMode(cpd);
    }
}

void FactorNode::establishConnections() {
    Node::establishConnections();
    if (pendingConnections_.empty()) return;
    std::vector<VariableNode*> vars;
    for (std::size_t i = 0; i < pendingConnections_.size(); ++i) {
        const QString name = QStringLiteral("variable%1").arg(i);
        FWSerializable* target =
            pendingConnections_[i].resolve(root(), QStringLiteral("VariableNode"), this, name);
        auto* v = dynamic_cast<VariableNode*>(target);
        if (!v) throw FWError("connection " + std::to_string(i) + " is empty", errorLocation("connections"));
        if (v->parent() != parent())
            throw FWError("variable " + std::to_string(v->id()) + " belongs to another graph", errorLocation(qPrintable(name)));
        if (std::find(vars.begin(), vars.end(), v) != vars.end())
            throw FWError("variable " + std::to_string(v->id()) + " is connected twice", errorLocation(qPrintable(name)));
        vars.push_back(v);
    }
    std::vector<int> shape;
    for (VariableNode* v : vars) shape.push_back(v->states());
    if (!loadedShape_.empty() && loadedShape_ != shape)
        throw FWError("the stored shape does not match the connected variables' state counts", errorLocation("shape"));
    if (product(shape) > tableLimit)
        throw FWError("the table would have " + std::to_string(product(shape)) + " entries, more than the " +
                          std::to_string(tableLimit) + " one factor may have",
                      errorLocation("shape"));
    // Charged here only when the file declared no shape (see serializeParameters).
    if (loadedShape_.empty())
        FWAllocationBudget::charge(static_cast<std::int64_t>(product(shape)), errorLocation("shape"));
    variables_ = std::move(vars);
    pendingConnections_.clear();
    loadedShape_.clear();
    table_.assign(product(shape), 1.0);
    if (FactorGraph* g = graph()) g->structureChanged();
}

void FactorNode::serializeData(FWParameterSynchronizationInterface& archive) {
    if (archive.openSection(QStringLiteral("FactorNode")) == ARCHIVE_OK) {
        std::vector<double> t = table_;
        archive.synchronizeArray(QStringLiteral("table"), t, table_.size());
        archive.closeSection();
        if (archive.isLoading() && t != table_) setTable(std::move(t));
    }
}

int FactorNode::axisOf(const VariableNode* v) const {
    auto it = std::find(variables_.begin(), variables_.end(), v);
    return it == variables_.end() ? -1 : static_cast<int>(it - variables_.begin());
}

std::vector<int> FactorNode::dims() const {
    std::vector<int> d;
    d.reserve(variables_.size());
    for (VariableNode* v : variables_) d.push_back(v->states());
    return d;
}

void FactorNode::connect(VariableNode* v, int position) {
    if (!v) throw FWError("cannot connect to nothing", errorLocation("connections"));
    if (axisOf(v) >= 0)
        throw FWError("'" + v->name().toStdString() + "' is already connected", errorLocation("connections"));
    if (v->parent() != parent())
        throw FWError("'" + v->name().toStdString() + "' belongs to another graph", errorLocation("connections"));
    const int n = dimensionality();
    if (position < 0 || position > n) position = n;
    if (table_.size() * static_cast<std::size_t>(v->states()) > tableLimit)
        throw FWError("connecting '" + v->name().toStdString() + "' would make the table larger than " +
                          std::to_string(tableLimit) + " entries",
                      errorLocation("connections"));
    table_ = TableOps::addAxis(table_, dims(), position, v->states());
    variables_.insert(variables_.begin() + position, v);
    if (FactorGraph* g = graph()) g->structureChanged();
    reportChange(FWChange::Kind::LinkChanged, v);
}

void FactorNode::disconnect(VariableNode* v) {
    const int axis = axisOf(v);
    if (axis < 0) return;
    table_ = TableOps::removeAxis(table_, dims(), axis);
    variables_.erase(variables_.begin() + axis);
    if (FactorGraph* g = graph()) g->structureChanged();
    reportChange(FWChange::Kind::LinkChanged, v);
}

void FactorNode::reorderAxes(const std::vector<int>& newOrder) {
    std::vector<int> check = newOrder;
    std::sort(check.begin(), check.end());
    std::vector<int> identity(variables_.size());
    std::iota(identity.begin(), identity.end(), 0);
    if (check != identity) throw FWError("not a permutation of the factor's axes", errorLocation("connections"));
    table_ = TableOps::permuteAxes(table_, dims(), newOrder);
    std::vector<VariableNode*> vars;
    for (int i : newOrder) vars.push_back(variables_[static_cast<std::size_t>(i)]);
    variables_ = std::move(vars);
    if (FactorGraph* g = graph()) g->structureChanged();
    reportChange(FWChange::Kind::LinkChanged);  // the same links, in another order
}

void FactorNode::resizeAxisOf(VariableNode* v, int newStates) {
    const int axis = axisOf(v);
    if (axis < 0) return;
    const std::size_t others = table_.size() / static_cast<std::size_t>(v->states());
    if (others * static_cast<std::size_t>(newStates) > tableLimit)
        throw FWError("resizing '" + v->name().toStdString() + "' would make the table too large", errorLocation("shape"));
    table_ = TableOps::resizeAxis(table_, dims(), axis, newStates);
    reportChange(FWChange::Kind::DataChanged);
}

void FactorNode::setTable(std::vector<double> table) {
    if (table.size() != product(dims()))
        throw FWError("table has " + std::to_string(table.size()) + " entries, expected " +
                          std::to_string(product(dims())),
                      errorLocation("table"));
    for (std::size_t i = 0; i < table.size(); ++i)
        if (!std::isfinite(table[i]) || table[i] < 0)
            throw FWError("entry " + std::to_string(i) + " is " + std::to_string(table[i]) +
                              "; factor entries must be finite and >= 0",
                          errorLocation("table"));
    table_ = std::move(table);
    tableChanged();
}

std::size_t FactorNode::linearIndex(const std::vector<int>& states) const {
    if (states.size() != variables_.size())
        throw FWError("expected " + std::to_string(variables_.size()) + " states", errorLocation("table"));
    std::size_t index = 0, stride = 1;
    for (std::size_t i = 0; i < states.size(); ++i) {
        const int n = variables_[i]->states();
        if (states[i] < 0 || states[i] >= n)
            throw FWError("state " + std::to_string(states[i]) + " of axis " + std::to_string(i) + " is outside [0, " +
                              std::to_string(n) + ")",
                          errorLocation("table"));
        index += static_cast<std::size_t>(states[i]) * stride;
        stride *= static_cast<std::size_t>(n);
    }
    return index;
}

double FactorNode::entry(const std::vector<int>& states) const { return table_[linearIndex(states)]; }

void FactorNode::setEntry(const std::vector<int>& states, double value) {
    if (!std::isfinite(value) || value < 0) throw FWError("factor entries must be finite and >= 0", errorLocation("table"));
    table_[linearIndex(states)] = value;
    tableChanged();
}

void FactorNode::fillUniform() {
    std::fill(table_.begin(), table_.end(), 1.0);
    tableChanged();
}

void FactorNode::fillRandom(std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> uniform(0.0, 1.0);
    for (double& x : table_) x = 1.0 - uniform(rng);  // (0, 1]
    tableChanged();
}

void FactorNode::normalize() {
    const double sum = std::accumulate(table_.begin(), table_.end(), 0.0);
    if (!(sum > 0)) throw FWError("the table is all zero and cannot be normalised", errorLocation("table"));
    for (double& x : table_) x /= sum;
    tableChanged();
}

void FactorNode::normalizeAlong(int axis) {
    if (axis < 0 || axis >= dimensionality()) throw FWError("no axis " + std::to_string(axis), errorLocation("table"));
    const std::vector<int> d = dims();
    std::size_t stride = 1;
    for (int i = 0; i < axis; ++i) stride *= static_cast<std::size_t>(d[static_cast<std::size_t>(i)]);
    const std::size_t n = static_cast<std::size_t>(d[static_cast<std::size_t>(axis)]);
    const std::size_t block = stride * n;
    for (std::size_t outer = 0; outer < table_.size(); outer += block)
        for (std::size_t inner = 0; inner < stride; ++inner) {
            double sum = 0;
            for (std::size_t k = 0; k < n; ++k) sum += table_[outer + inner + k * stride];
            for (std::size_t k = 0; k < n; ++k) {
                double& x = table_[outer + inner + k * stride];
                x = sum > 0 ? x / sum : 0.0;
            }
        }
    tableChanged();
}

void FactorNode::setCpdMode(bool on) {
    if (on == cpd_) return;
    cpd_ = on;
    if (FactorGraph* g = graph()) g->structureChanged();
    reportChange(FWChange::Kind::ParameterChanged);
}

void FactorNode::tableChanged() {
    if (FactorGraph* g = graph()) g->factorTableChanged(this);
    reportChange(FWChange::Kind::DataChanged);
}
