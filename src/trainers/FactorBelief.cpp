#include "trainers/FactorBelief.h"

#include "framework/FWError.h"

#include <algorithm>

void FactorBelief::setDense(const double* values, std::size_t tableSize) {
    dense_ = true;
    denseValues_ = values;
    tableSize_ = tableSize;
}

void FactorBelief::computeFromMessages(const double* table, const int* dims, const std::size_t* strides, int degree,
                                       const MessageView* incoming) {
    dense_ = false;
    denseValues_ = nullptr;
    indices_.clear();
    values_.clear();
    tableSize_ = 1;
    if (support_.size() < static_cast<std::size_t>(degree)) support_.resize(static_cast<std::size_t>(degree));
    odometer_.assign(static_cast<std::size_t>(degree), 0);
    for (int k = 0; k < degree; ++k) {
        tableSize_ *= static_cast<std::size_t>(dims[k]);
        std::vector<int>& s = support_[static_cast<std::size_t>(k)];
        s.clear();
        for (int x = 0; x < dims[k]; ++x)
            if (incoming[k][static_cast<std::size_t>(x)] != 0.0) s.push_back(x);
        if (s.empty()) throw FWError("a message into a trained factor is all zero");
    }
    if (degree == 0) {
        indices_.push_back(0);
        values_.push_back(1.0);
        return;
    }
    // Walk the product of the supports (first axis fastest, as the table).
    double sum = 0.0;
    for (;;) {
        std::size_t index = 0;
        double weight = 1.0;
        for (int k = 0; k < degree; ++k) {
            const int x = support_[static_cast<std::size_t>(k)][static_cast<std::size_t>(odometer_[static_cast<std::size_t>(k)])];
            index += strides[k] * static_cast<std::size_t>(x);
            weight *= incoming[k][static_cast<std::size_t>(x)];
        }
        const double b = table[index] * weight;
        if (b != 0.0) {
            indices_.push_back(index);
            values_.push_back(b);
            sum += b;
        }
        int k = 0;
        for (; k < degree; ++k) {
            int& o = odometer_[static_cast<std::size_t>(k)];
            if (++o < static_cast<int>(support_[static_cast<std::size_t>(k)].size())) break;
            o = 0;
        }
        if (k == degree) break;
    }
    if (!(sum > 0.0)) throw FWError("evidence has probability zero: the belief of a trained factor is all zero");
    const double inv = 1.0 / sum;
    for (double& v : values_) v *= inv;
}

void FactorBelief::addTo(double* accumulator, double weight) const {
    if (dense_) {
        for (std::size_t i = 0; i < tableSize_; ++i) accumulator[i] += weight * denseValues_[i];
        return;
    }
    const std::size_t n = values_.size();
    for (std::size_t i = 0; i < n; ++i) accumulator[indices_[i]] += weight * values_[i];
}

void FactorBelief::toDense(std::vector<double>& table) const {
    table.assign(tableSize_, 0.0);
    addTo(table.data());
}
