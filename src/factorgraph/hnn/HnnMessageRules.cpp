#include "factorgraph/hnn/HnnMessageRules.h"

#include <algorithm>
#include <cstddef>

namespace hnn {

namespace {

std::size_t sz(int n) { return static_cast<std::size_t>(n); }

bool wanted(int axis, int onlyAxis) { return onlyAxis < 0 || onlyAxis == axis; }

// The upstream messages: all ones on every axis but the output axis 0.
void onesUpstream(const int* dims, int degree, double* const* out, int onlyAxis) {
    for (int a = 1; a < degree; ++a)
        if (wanted(a, onlyAxis)) std::fill(out[a], out[a] + dims[a], 1.0);
}

// An all-zero message is sent as a uniform one.
void uniformIfZero(double* m, int n) {
    if (std::all_of(m, m + n, [](double x) { return x == 0.0; })) std::fill(m, m + n, 1.0);
}

// out += w * x / sum(x); a zero sum counts as a uniform x.
void addNormalised(const double* x, int n, double w, double* out) {
    double sum = 0.0;
    for (int i = 0; i < n; ++i) sum += x[i];
    if (sum > 0.0) {
        const double f = w / sum;
        for (int i = 0; i < n; ++i) out[i] += f * x[i];
    } else {
        const double f = w / n;
        for (int i = 0; i < n; ++i) out[i] += f;
    }
}

}  // namespace

void MapRule::messages(const double* table, const int* dims, int degree, const double* const* in,
                       double* const* out, int onlyAxis, bool) const {
    if (degree < 1) return;
    onesUpstream(dims, degree, out, onlyAxis);
    if (!wanted(0, onlyAxis)) return;
    const int outputs = dims[0];
    double* o = out[0];
    std::fill(o, o + outputs, 0.0);
    if (degree == 2) {
        for (int j = 0; j < dims[1]; ++j) {
            const double w = in[1][j];
            if (w == 0.0) continue;
            const double* column = table + sz(j) * sz(outputs);
            for (int i = 0; i < outputs; ++i) o[i] += w * column[i];
        }
    }
    uniformIfZero(o, outputs);
}

void InstructorRule::messages(const double* table, const int* dims, int degree, const double* const* in,
                              double* const* out, int onlyAxis, bool) const {
    if (degree < 1) return;
    onesUpstream(dims, degree, out, onlyAxis);
    if (!wanted(0, onlyAxis)) return;
    const int nk = dims[0];
    double* o = out[0];
    std::fill(o, o + nk, 0.0);
    if (degree == 3) {
        const int ni = dims[1];
        const int nj = dims[2];
        for (int j = 0; j < nj; ++j) {
            const double sj = in[2][j];
            if (sj == 0.0) continue;
            for (int i = 0; i < ni; ++i) {
                const double w = sj * in[1][i];
                if (w == 0.0) continue;
                const double* row = table + (sz(j) * sz(ni) + sz(i)) * sz(nk);
                for (int k = 0; k < nk; ++k) o[k] += w * row[k];
            }
        }
    }
    uniformIfZero(o, nk);
}

void SumRule::messages(const double*, const int* dims, int degree, const double* const* in, double* const* out,
                       int onlyAxis, bool) const {
    if (degree < 1) return;
    onesUpstream(dims, degree, out, onlyAxis);
    if (!wanted(0, onlyAxis)) return;
    const int n = dims[0];
    double* o = out[0];
    std::fill(o, o + n, 0.0);
    // The node's axes have equal state counts when it is wired as a +
    // node (HnnSumNode gives its rule only then); min() keeps a miswired
    // use inside the messages.
    if (degree == 2) {
        addNormalised(in[1], std::min(n, dims[1]), 1.0, o);
    } else if (degree == 3) {
        addNormalised(in[1], std::min(n, dims[1]), alpha_, o);
        addNormalised(in[2], std::min(n, dims[2]), 1.0 - alpha_, o);
    }
    uniformIfZero(o, n);
}

}  // namespace hnn
