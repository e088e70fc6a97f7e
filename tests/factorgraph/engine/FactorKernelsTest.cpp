#include "factorgraph/engine/FactorKernels.h"

#include "RandomModels.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace {

// Direct evaluation of eq. A.8 (and its max form) by walking every entry.
std::vector<double> bruteForce(const std::vector<double>& t, const std::vector<int>& dims,
                               const std::vector<std::vector<double>>& in, int axis, bool max) {
    std::vector<double> out(static_cast<std::size_t>(dims[static_cast<std::size_t>(axis)]), 0.0);
    std::vector<int> s(dims.size(), 0);
    for (std::size_t i = 0; i < t.size(); ++i) {
        double w = t[i];
        for (std::size_t a = 0; a < dims.size(); ++a)
            if (static_cast<int>(a) != axis) w *= in[a][static_cast<std::size_t>(s[a])];
        double& o = out[static_cast<std::size_t>(s[static_cast<std::size_t>(axis)])];
        o = max ? std::max(o, w) : o + w;
        for (std::size_t a = 0; a < dims.size() && ++s[a] == dims[a]; ++a) s[a] = 0;
    }
    return out;
}

class KernelShapes : public ::testing::TestWithParam<std::vector<int>> {};

void checkShape(const std::vector<int>& dims, bool max, int onlyAxis) {
    std::mt19937 rng(42 + static_cast<unsigned>(dims.size()));
    std::size_t n = 1;
    for (int d : dims) n *= static_cast<std::size_t>(d);
    const std::vector<double> t = testmodels::randomTable(rng, n, 0.2);
    std::vector<std::vector<double>> in, out;
    std::vector<const double*> inp;
    std::vector<double*> outp;
    for (int d : dims) {
        in.push_back(testmodels::randomTable(rng, static_cast<std::size_t>(d)));
        out.emplace_back(static_cast<std::size_t>(d), -7.0);
    }
    for (std::size_t a = 0; a < dims.size(); ++a) {
        inp.push_back(in[a].data());
        outp.push_back(out[a].data());
    }
    std::vector<double> scratch(FactorKernels::scratchSize(dims.data(), static_cast<int>(dims.size())) + 1);
    const int d = static_cast<int>(dims.size());
    if (max)
        FactorKernels::maxProduct(t.data(), dims.data(), d, inp.data(), outp.data(), scratch.data(), onlyAxis);
    else
        FactorKernels::sumProduct(t.data(), dims.data(), d, inp.data(), outp.data(), scratch.data(), onlyAxis);
    for (int a = 0; a < d; ++a) {
        if (onlyAxis >= 0 && a != onlyAxis) continue;
        const std::vector<double> ref = bruteForce(t, dims, in, a, max);
        for (std::size_t x = 0; x < ref.size(); ++x)
            EXPECT_NEAR(out[static_cast<std::size_t>(a)][x], ref[x], 1e-12 * std::max(1.0, ref[x]))
                << "axis " << a << " state " << x;
    }
}

TEST_P(KernelShapes, SumProductMatchesDirectEquationA8OnEveryAxis) { checkShape(GetParam(), false, -1); }
TEST_P(KernelShapes, MaxProductMatchesDirectMaximisationOnEveryAxis) { checkShape(GetParam(), true, -1); }
TEST_P(KernelShapes, SingleAxisModeMatchesForEachAxis) {
    for (int a = 0; a < static_cast<int>(GetParam().size()); ++a) {
        checkShape(GetParam(), false, a);
        checkShape(GetParam(), true, a);
    }
}

INSTANTIATE_TEST_SUITE_P(Shapes, KernelShapes,
                         ::testing::Values(std::vector<int>{5}, std::vector<int>{2, 3}, std::vector<int>{1, 4},
                                           std::vector<int>{3, 1, 2}, std::vector<int>{4, 3, 2},
                                           std::vector<int>{2, 3, 2, 3}, std::vector<int>{3, 2, 4, 1, 2},
                                           std::vector<int>{7, 5, 3}, std::vector<int>{33, 17}));

// Clamped variables send one-hot messages and evidence with zeros narrows
// others: the kernels then work on the slices those messages leave non-zero.
// Every outgoing message (also the one to a clamped variable, which needs
// all its states) must still be eq. A.8 over the whole table.
// With supportOnly (bit k: out[k] is needed only within axis k's support),
// out[k] must be eq. A.8 within the support and 0 outside it.
void checkNarrowedMessages(const std::vector<int>& dims, const std::vector<std::pair<int, int>>& supports, bool max,
                           int onlyAxis, std::uint64_t supportOnly = 0) {
    std::mt19937 rng(7 + static_cast<unsigned>(dims.size()));
    std::size_t n = 1;
    for (int d : dims) n *= static_cast<std::size_t>(d);
    const std::vector<double> t = testmodels::randomTable(rng, n, 0.2);
    std::vector<std::vector<double>> in, out;
    std::vector<const double*> inp;
    std::vector<double*> outp;
    for (std::size_t a = 0; a < dims.size(); ++a) {
        in.push_back(testmodels::randomTable(rng, static_cast<std::size_t>(dims[a])));
        const auto [lo, hi] = supports[a];
        for (int x = 0; x < dims[a]; ++x)
            if (x < lo || x >= hi) in[a][static_cast<std::size_t>(x)] = 0.0;
        out.emplace_back(static_cast<std::size_t>(dims[a]), -7.0);
    }
    for (std::size_t a = 0; a < dims.size(); ++a) {
        inp.push_back(in[a].data());
        outp.push_back(out[a].data());
    }
    const int d = static_cast<int>(dims.size());
    std::vector<double> scratch(FactorKernels::scratchSize(dims.data(), d) + 1);
    if (max)
        FactorKernels::maxProduct(t.data(), dims.data(), d, inp.data(), outp.data(), scratch.data(), onlyAxis,
                                  supportOnly);
    else
        FactorKernels::sumProduct(t.data(), dims.data(), d, inp.data(), outp.data(), scratch.data(), onlyAxis,
                                  supportOnly);
    for (int a = 0; a < d; ++a) {
        const std::vector<double>& got = out[static_cast<std::size_t>(a)];
        if (onlyAxis >= 0 && a != onlyAxis) {
            EXPECT_TRUE(std::all_of(got.begin(), got.end(), [](double x) { return x == -7.0; })) << "axis " << a;
            continue;
        }
        const std::vector<double> ref = bruteForce(t, dims, in, a, max);
        const bool narrow = ((supportOnly >> a) & 1u) != 0;
        const auto [lo, hi] = supports[static_cast<std::size_t>(a)];
        for (std::size_t x = 0; x < ref.size(); ++x) {
            const bool outside = static_cast<int>(x) < lo || static_cast<int>(x) >= hi;
            if (narrow && outside)
                EXPECT_EQ(got[x], 0.0) << "axis " << a << " state " << x;
            else
                EXPECT_NEAR(got[x], ref[x], 1e-13 * std::max(1.0, ref[x])) << "axis " << a << " state " << x;
        }
    }
}

TEST(FactorKernels, OneHotAndNarrowedMessagesGiveEquationA8OnEveryAxis) {
    // Model (e)'s shapes: F(A, A+1, H) with A, A+1 clamped, G(H, S, M) with S, M clamped.
    for (bool max : {false, true}) {
        SCOPED_TRACE(max ? "max-product" : "sum-product");
        for (int only : {-1, 0, 1, 2}) {
            checkNarrowedMessages({36, 36, 11}, {{5, 6}, {35, 36}, {0, 11}}, max, only);
            checkNarrowedMessages({11, 11, 21}, {{0, 11}, {0, 1}, {13, 14}}, max, only);
            // A clamped fastest axis and a band of three states on the slowest.
            checkNarrowedMessages({12, 7, 30}, {{4, 5}, {0, 7}, {10, 13}}, max, only);
        }
        // Degree 4 with two wide axes between narrowed ones, and degree 2.
        checkNarrowedMessages({9, 8, 7, 10}, {{2, 3}, {0, 8}, {0, 7}, {9, 10}}, max, -1);
        checkNarrowedMessages({40, 50}, {{17, 18}, {0, 50}}, max, -1);
        checkNarrowedMessages({40, 50}, {{17, 18}, {3, 4}}, max, 1);
    }
}

TEST(FactorKernels, MessagesToLeavesAreComputedWithinTheirSupportOnlyWhenAsked) {
    // Model (e)'s shapes with the clamped axes in the mask (BP's leaves).
    for (bool max : {false, true}) {
        SCOPED_TRACE(max ? "max-product" : "sum-product");
        for (int only : {-1, 0, 1, 2}) {
            checkNarrowedMessages({36, 36, 11}, {{5, 6}, {35, 36}, {0, 11}}, max, only, 0b011);
            checkNarrowedMessages({11, 11, 21}, {{0, 11}, {0, 1}, {13, 14}}, max, only, 0b110);
            // A band of three states on a masked axis, and a mask on an unnarrowed axis.
            checkNarrowedMessages({12, 7, 30}, {{4, 5}, {0, 7}, {10, 13}}, max, only, 0b111);
        }
        checkNarrowedMessages({9, 8, 7, 10}, {{2, 3}, {0, 8}, {0, 7}, {9, 10}}, max, -1, 0b1001);
    }
}

// All d messages of one factor on the given ISA path, from fixed inputs.
std::vector<std::vector<double>> messagesOn(FactorKernels::Isa isa, const std::vector<int>& dims, bool max,
                                            int onlyAxis) {
    std::mt19937 rng(11 + static_cast<unsigned>(dims.size()));
    std::size_t n = 1;
    for (int d : dims) n *= static_cast<std::size_t>(d);
    const std::vector<double> t = testmodels::randomTable(rng, n, 0.2);
    std::vector<std::vector<double>> in, out;
    std::vector<const double*> inp;
    std::vector<double*> outp;
    for (int d : dims) {
        in.push_back(testmodels::randomTable(rng, static_cast<std::size_t>(d)));
        out.emplace_back(static_cast<std::size_t>(d), -7.0);
    }
    for (std::size_t a = 0; a < dims.size(); ++a) {
        inp.push_back(in[a].data());
        outp.push_back(out[a].data());
    }
    const int d = static_cast<int>(dims.size());
    std::vector<double> scratch(FactorKernels::scratchSize(dims.data(), d) + 1);
    const FactorKernels::Isa before = FactorKernels::activeIsa();
    EXPECT_TRUE(FactorKernels::setIsa(isa));
    if (max)
        FactorKernels::maxProduct(t.data(), dims.data(), d, inp.data(), outp.data(), scratch.data(), onlyAxis);
    else
        FactorKernels::sumProduct(t.data(), dims.data(), d, inp.data(), outp.data(), scratch.data(), onlyAxis);
    FactorKernels::setIsa(before);
    return out;
}

// The wide paths (AVX2, AVX-512: whichever this CPU has) against the
// portable one on shapes whose blocks are longer than one vector and have
// remainders: max-product bit-identical, sum-product within 1e-13 relative.
TEST(FactorKernels, WidePathsMatchThePortablePath) {
    using FactorKernels::Isa;
    EXPECT_FALSE(FactorKernels::setIsa(static_cast<Isa>(static_cast<int>(FactorKernels::supportedIsa()) + 1)));
    const std::vector<std::vector<int>> shapes{{37, 29}, {13, 11, 17}, {5, 7, 9, 11}, {3, 3, 3, 3, 3}, {1000, 3}};
    int compared = 0;
    for (Isa isa : {Isa::Avx2, Isa::Avx512}) {
        if (isa > FactorKernels::supportedIsa()) continue;
        SCOPED_TRACE(FactorKernels::isaName(isa));
        for (const auto& dims : shapes)
            for (int only : {-1, 0, static_cast<int>(dims.size()) - 1}) {
                EXPECT_EQ(messagesOn(isa, dims, true, only), messagesOn(Isa::Portable, dims, true, only));
                const auto wide = messagesOn(isa, dims, false, only);
                const auto portable = messagesOn(Isa::Portable, dims, false, only);
                for (std::size_t a = 0; a < dims.size(); ++a)
                    for (std::size_t x = 0; x < portable[a].size(); ++x)
                        EXPECT_NEAR(wide[a][x], portable[a][x], 1e-13 * std::fabs(portable[a][x])) << "axis " << a;
                ++compared;
            }
    }
    if (compared == 0) GTEST_SKIP() << "this CPU has no AVX2 or AVX-512";
}

TEST(FactorKernels, FactorProductIsTableTimesOuterProductOfMessages) {
    const std::vector<int> dims{3, 2, 4};
    std::mt19937 rng(3);
    const std::vector<double> t = testmodels::randomTable(rng, 24);
    std::vector<std::vector<double>> in{testmodels::randomTable(rng, 3), testmodels::randomTable(rng, 2),
                                        testmodels::randomTable(rng, 4)};
    const double* inp[3] = {in[0].data(), in[1].data(), in[2].data()};
    std::vector<double> b(24), scratch(FactorKernels::scratchSize(dims.data(), 3) + 1);
    FactorKernels::factorProduct(t.data(), dims.data(), 3, inp, b.data(), scratch.data());
    for (int z = 0, i = 0; z < 4; ++z)
        for (int y = 0; y < 2; ++y)
            for (int x = 0; x < 3; ++x, ++i)
                EXPECT_NEAR(b[static_cast<std::size_t>(i)],
                            t[static_cast<std::size_t>(i)] * in[0][static_cast<std::size_t>(x)] *
                                in[1][static_cast<std::size_t>(y)] * in[2][static_cast<std::size_t>(z)],
                            1e-15);
}

}  // namespace
