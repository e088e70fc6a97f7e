#include "gui/jobs/InferenceResults.h"

void InferenceResults::store(qint64 graphId, GraphResult result) {
    results_[graphId] = std::move(result);
    ++generation_;
    emit updated(graphId);
}

void InferenceResults::clear(qint64 graphId) {
    if (results_.erase(graphId)) emit updated(graphId);
}

void InferenceResults::clearAll() {
    std::vector<qint64> ids;
    for (const auto& entry : results_) ids.push_back(entry.first);
    results_.clear();
    for (qint64 id : ids) emit updated(id);
}

const InferenceResults::GraphResult* InferenceResults::result(qint64 graphId) const {
    auto it = results_.find(graphId);
    return it == results_.end() ? nullptr : &it->second;
}

std::vector<double> InferenceResults::marginal(qint64 graphId, qint64 variableId) const {
    const GraphResult* r = result(graphId);
    if (!r) return {};
    auto it = r->marginals.find(variableId);
    return it == r->marginals.end() ? std::vector<double>() : it->second;
}

std::vector<double> InferenceResults::message(qint64 graphId, qint64 factorId, qint64 variableId,
                                              Direction direction) const {
    const GraphResult* r = result(graphId);
    if (!r) return {};
    const auto& messages = direction == Direction::FactorToVariable ? r->factorToVariable : r->variableToFactor;
    auto it = messages.find({factorId, variableId});
    return it == messages.end() ? std::vector<double>() : it->second;
}
