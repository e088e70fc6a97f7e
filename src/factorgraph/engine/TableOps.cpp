#include "factorgraph/engine/TableOps.h"

#include "framework/FWError.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace TableOps {
namespace {

std::size_t us(int i) { return static_cast<std::size_t>(i); }

void checkShape(const std::vector<double>& table, const std::vector<int>& dims) {
    std::size_t n = 1;
    for (int d : dims) {
        if (d < 1) throw FWError("table operation: every axis needs at least 1 state");
        n *= us(d);
    }
    if (n != table.size())
        throw FWError("table operation: the table has " + std::to_string(table.size()) +
                      " entries but its dims need " + std::to_string(n));
}

void checkAxis(const std::vector<int>& dims, int axis) {
    if (axis < 0 || us(axis) >= dims.size())
        throw FWError("table operation: axis " + std::to_string(axis) + " does not exist (the table has " +
                      std::to_string(dims.size()) + " axes)");
}

// Sizes of the axes faster than `axis` (inner) and slower (outer).
std::size_t innerSize(const std::vector<int>& dims, int axis) {
    std::size_t n = 1;
    for (int k = 0; k < axis; ++k) n *= us(dims[us(k)]);
    return n;
}

}  // namespace

std::vector<double> addAxis(const std::vector<double>& table, const std::vector<int>& dims, int position,
                            int newStates) {
    checkShape(table, dims);
    if (position < 0 || us(position) > dims.size())
        throw FWError("addAxis: position " + std::to_string(position) + " is outside 0.." +
                      std::to_string(dims.size()));
    if (newStates < 1) throw FWError("addAxis: the new axis needs at least 1 state");
    const std::size_t inner = innerSize(dims, position);
    const std::size_t outer = table.size() / inner;
    std::vector<double> out(table.size() * us(newStates));
    for (std::size_t o = 0; o < outer; ++o)
        for (std::size_t y = 0; y < us(newStates); ++y)
            std::copy_n(table.begin() + static_cast<std::ptrdiff_t>(o * inner), inner,
                        out.begin() + static_cast<std::ptrdiff_t>((o * us(newStates) + y) * inner));
    return out;
}

std::vector<double> removeAxis(const std::vector<double>& table, const std::vector<int>& dims, int axis) {
    checkShape(table, dims);
    checkAxis(dims, axis);
    const std::size_t inner = innerSize(dims, axis);
    const std::size_t c = us(dims[us(axis)]);
    const std::size_t outer = table.size() / (inner * c);
    std::vector<double> out(inner * outer, 0.0);
    for (std::size_t o = 0; o < outer; ++o)
        for (std::size_t y = 0; y < c; ++y) {
            const double* src = table.data() + (o * c + y) * inner;
            double* dst = out.data() + o * inner;
            for (std::size_t i = 0; i < inner; ++i) dst[i] += src[i];
        }
    return out;
}

std::vector<double> resizeAxis(const std::vector<double>& table, const std::vector<int>& dims, int axis,
                               int newStates) {
    checkShape(table, dims);
    checkAxis(dims, axis);
    if (newStates < 1) throw FWError("resizeAxis: an axis needs at least 1 state");
    const std::size_t inner = innerSize(dims, axis);
    const std::size_t n = us(dims[us(axis)]);
    const std::size_t m = us(newStates);
    const std::size_t outer = table.size() / (inner * n);
    // For each new state: the two old states around its centre and the weight.
    std::vector<std::size_t> lo(m), hi(m);
    std::vector<double> frac(m);
    for (std::size_t j = 0; j < m; ++j) {
        // Old index coordinate of the new centre: old state i sits at i.
        double p = (static_cast<double>(j) + 0.5) * static_cast<double>(n) / static_cast<double>(m) - 0.5;
        p = std::min(std::max(p, 0.0), static_cast<double>(n - 1));
        const double f = std::floor(p);
        lo[j] = static_cast<std::size_t>(f);
        hi[j] = std::min(lo[j] + 1, n - 1);
        frac[j] = p - f;
    }
    std::vector<double> out(inner * m * outer);
    for (std::size_t o = 0; o < outer; ++o)
        for (std::size_t j = 0; j < m; ++j) {
            const double* a = table.data() + (o * n + lo[j]) * inner;
            const double* b = table.data() + (o * n + hi[j]) * inner;
            double* dst = out.data() + (o * m + j) * inner;
            const double w = frac[j];
            for (std::size_t i = 0; i < inner; ++i) dst[i] = w == 0.0 ? a[i] : (1.0 - w) * a[i] + w * b[i];
        }
    return out;
}

std::vector<int> permutedDims(const std::vector<int>& dims, const std::vector<int>& newOrder) {
    if (newOrder.size() != dims.size())
        throw FWError("permuteAxes: the order has " + std::to_string(newOrder.size()) + " entries for " +
                      std::to_string(dims.size()) + " axes");
    std::vector<char> seen(dims.size(), 0);
    std::vector<int> out(dims.size());
    for (std::size_t i = 0; i < newOrder.size(); ++i) {
        const int a = newOrder[i];
        if (a < 0 || us(a) >= dims.size() || seen[us(a)])
            throw FWError("permuteAxes: the order is not a permutation of 0.." + std::to_string(dims.size() - 1));
        seen[us(a)] = 1;
        out[i] = dims[us(a)];
    }
    return out;
}

std::vector<double> permuteAxes(const std::vector<double>& table, const std::vector<int>& dims,
                                const std::vector<int>& newOrder) {
    checkShape(table, dims);
    const std::vector<int> nd = permutedDims(dims, newOrder);
    const std::size_t d = dims.size();
    // Stride in the OLD table of each NEW axis; walk the new table in memory
    // order with an odometer that updates the source offset on carries only.
    std::vector<std::size_t> oldStride(d, 1);
    for (std::size_t k = 1; k < d; ++k) oldStride[k] = oldStride[k - 1] * us(dims[k - 1]);
    std::vector<std::size_t> srcStride(d);
    for (std::size_t i = 0; i < d; ++i) srcStride[i] = oldStride[us(newOrder[i])];
    std::vector<double> out(table.size());
    std::vector<int> state(d, 0);
    std::size_t src = 0;
    for (std::size_t k = 0; k < out.size(); ++k) {
        out[k] = table[src];
        for (std::size_t a = 0; a < d; ++a) {
            src += srcStride[a];
            if (++state[a] < nd[a]) break;
            src -= srcStride[a] * us(nd[a]);
            state[a] = 0;
        }
    }
    return out;
}

}  // namespace TableOps
