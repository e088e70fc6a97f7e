#pragma once

#include "factorgraph/engine/CompiledGraph.h"

#include <cstddef>
#include <vector>

// The belief p(X_a | Y^i) of one factor for one data point, as handed to the
// factor node trainers. It keeps only the entries that can be non-zero: with
// single-state evidence on some of the factor's variables only the slice at
// the observed states can be, so a 36x36x11 factor with both angles observed
// has 11 such entries instead of 14256. Trainers add it to their
// accumulators with addTo(), which touches just those entries.
//
// Tables are in the engine's memory order (first axis fastest).
class FactorBelief {
public:
    // A view of a dense belief (tableSize entries, normalised); not copied,
    // so `values` must outlive the use of this object.
    void setDense(const double* values, std::size_t tableSize);

    // b(x) = table(x) * prod_k incoming_k(x_k) / Z (the factor belief of
    // sum-product BP, eq. A.8 before summing out), evaluated only where every
    // incoming message is non-zero. `incoming` holds `degree` messages of
    // dims[k] entries. Reuses its buffers: no allocation once they are large
    // enough. Throws FWError when the product is zero everywhere.
    void computeFromMessages(const double* table, const int* dims, const std::size_t* strides, int degree,
                             const MessageView* incoming);

    std::size_t tableSize() const { return tableSize_; }
    // Stored entries (tableSize() when dense).
    std::size_t entryCount() const { return dense_ ? tableSize_ : values_.size(); }
    bool isDense() const { return dense_; }

    // accumulator[x] += weight * b(x) for every stored entry.
    void addTo(double* accumulator, double weight = 1.0) const;
    // The belief as a full table.
    void toDense(std::vector<double>& table) const;

private:
    bool dense_ = true;
    const double* denseValues_ = nullptr;
    std::size_t tableSize_ = 0;
    std::vector<std::size_t> indices_;
    std::vector<double> values_;
    // Per axis: the states whose incoming message is non-zero.
    std::vector<std::vector<int>> support_;
    std::vector<int> odometer_;
};
