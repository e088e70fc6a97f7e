#include "factorgraph/engine/TableOps.h"

#include "RandomModels.h"
#include "framework/FWError.h"

#include <gtest/gtest.h>

#include <numeric>

namespace {

std::size_t product(const std::vector<int>& d) {
    std::size_t n = 1;
    for (int x : d) n *= static_cast<std::size_t>(x);
    return n;
}

// Value at a multi-index (first axis fastest).
double at(const std::vector<double>& t, const std::vector<int>& dims, const std::vector<int>& s) {
    std::size_t idx = 0, stride = 1;
    for (std::size_t a = 0; a < dims.size(); ++a) {
        idx += stride * static_cast<std::size_t>(s[a]);
        stride *= static_cast<std::size_t>(dims[a]);
    }
    return t[idx];
}

template <class F>
void forEachIndex(const std::vector<int>& dims, F f) {
    std::vector<int> s(dims.size(), 0);
    for (std::size_t i = 0, n = product(dims); i < n; ++i) {
        f(s);
        for (std::size_t a = 0; a < dims.size() && ++s[a] == dims[a]; ++a) s[a] = 0;
    }
}

const std::vector<int> kDims{3, 2, 4};

TEST(TableOps, AddAxisReplicatesSoTheOldFunctionIsUnchanged) {
    std::mt19937 rng(1);
    const auto t = testmodels::randomTable(rng, product(kDims));
    for (int pos = 0; pos <= 3; ++pos) {
        const auto u = TableOps::addAxis(t, kDims, pos, 5);
        std::vector<int> nd = kDims;
        nd.insert(nd.begin() + pos, 5);
        ASSERT_EQ(u.size(), t.size() * 5);
        forEachIndex(nd, [&](const std::vector<int>& s) {
            std::vector<int> old = s;
            old.erase(old.begin() + pos);
            EXPECT_EQ(at(u, nd, s), at(t, kDims, old));
        });
        // Summing the new axis out gives newStates times the old table.
        const auto back = TableOps::removeAxis(u, nd, pos);
        for (std::size_t i = 0; i < t.size(); ++i) EXPECT_NEAR(back[i], 5.0 * t[i], 1e-14);
    }
}

TEST(TableOps, RemoveAxisSumsTheAxisOut) {
    std::mt19937 rng(2);
    const auto t = testmodels::randomTable(rng, product(kDims));
    for (int axis = 0; axis < 3; ++axis) {
        const auto u = TableOps::removeAxis(t, kDims, axis);
        std::vector<int> nd = kDims;
        nd.erase(nd.begin() + axis);
        forEachIndex(nd, [&](const std::vector<int>& s) {
            double sum = 0.0;
            for (int y = 0; y < kDims[static_cast<std::size_t>(axis)]; ++y) {
                std::vector<int> full = s;
                full.insert(full.begin() + axis, y);
                sum += at(t, kDims, full);
            }
            EXPECT_NEAR(at(u, nd, s), sum, 1e-14);
        });
    }
}

TEST(TableOps, ResizeAxisKeepsValuesAtTheSameStateCountAndInterpolatesLinearly) {
    std::mt19937 rng(3);
    const auto t = testmodels::randomTable(rng, product(kDims));
    for (int axis = 0; axis < 3; ++axis) EXPECT_EQ(TableOps::resizeAxis(t, kDims, axis, kDims[static_cast<std::size_t>(axis)]), t);
    // f(a, b, c) = g(a, b) * (1 + 2 * centre(c)) with centre(c) = (c + 0.5) / 4:
    // linear in the centre, so resampling gives the linear function at the new
    // centres between the outer old centres (growing and shrinking).
    std::vector<double> lin(product(kDims));
    forEachIndex(kDims, [&](const std::vector<int>& s) {
        const std::size_t i = static_cast<std::size_t>(s[0] + 3 * (s[1] + 2 * s[2]));
        lin[i] = (1.0 + s[0] + s[1]) * (1.0 + 2.0 * (s[2] + 0.5) / 4.0);
    });
    for (int m : {2, 3, 7, 12}) {
        const auto u = TableOps::resizeAxis(lin, kDims, 2, m);
        const std::vector<int> nd{3, 2, m};
        forEachIndex(nd, [&](const std::vector<int>& s) {
            double centre = (s[2] + 0.5) / m;
            centre = std::min(std::max(centre, 0.5 / 4), 3.5 / 4);  // clamped beyond the outer centres
            EXPECT_NEAR(at(u, nd, s), (1.0 + s[0] + s[1]) * (1.0 + 2.0 * centre), 1e-12);
        });
    }
    // Constant along the axis stays constant.
    const auto c = TableOps::addAxis(t, kDims, 1, 3);
    const auto r = TableOps::resizeAxis(c, {3, 3, 2, 4}, 1, 8);
    const auto back = TableOps::removeAxis(r, {3, 8, 2, 4}, 1);
    for (std::size_t i = 0; i < t.size(); ++i) EXPECT_NEAR(back[i], 8.0 * t[i], 1e-13);
}

TEST(TableOps, PermuteAxesMovesEveryEntryAndInvertsExactly) {
    std::mt19937 rng(4);
    const std::vector<int> dims{3, 2, 4, 2};
    const auto t = testmodels::randomTable(rng, product(dims));
    const std::vector<int> order{2, 0, 3, 1};
    const auto u = TableOps::permuteAxes(t, dims, order);
    const auto nd = TableOps::permutedDims(dims, order);
    EXPECT_EQ(nd, (std::vector<int>{4, 3, 2, 2}));
    forEachIndex(dims, [&](const std::vector<int>& s) {
        std::vector<int> ns(4);
        for (std::size_t i = 0; i < 4; ++i) ns[i] = s[static_cast<std::size_t>(order[i])];
        EXPECT_EQ(at(u, nd, ns), at(t, dims, s));
    });
    std::vector<int> inverse(4);
    for (int i = 0; i < 4; ++i) inverse[static_cast<std::size_t>(order[static_cast<std::size_t>(i)])] = i;
    EXPECT_EQ(TableOps::permuteAxes(u, nd, inverse), t);
}

TEST(TableOps, RejectsBadArguments) {
    const std::vector<double> t(24, 1.0);
    EXPECT_THROW(TableOps::addAxis(t, kDims, 4, 2), FWError);
    EXPECT_THROW(TableOps::addAxis(t, {3, 2}, 0, 2), FWError);
    EXPECT_THROW(TableOps::removeAxis(t, kDims, 3), FWError);
    EXPECT_THROW(TableOps::resizeAxis(t, kDims, 0, 0), FWError);
    EXPECT_THROW(TableOps::permuteAxes(t, kDims, {0, 0, 1}), FWError);
}

}  // namespace
