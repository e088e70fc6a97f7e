#pragma once

#include <cstdint>
#include <random>

// Random numbers that are the same on every machine and standard library:
// std::mt19937_64's output is fixed by the standard, its distributions are
// not. Each world of an experiment is seeded from its index, so results do
// not depend on threads, ranks or shards.
class PortableRandom {
public:
    explicit PortableRandom(std::uint64_t seed = 1) : engine_(seed) {}
    void seed(std::uint64_t s) { engine_.seed(s); }

    // Uniform in [0, 1), 53 random bits.
    double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
    // Uniform in [0, n), n >= 1 (rejection keeps it unbiased).
    int below(int n) {
        const std::uint64_t range = static_cast<std::uint64_t>(n);
        const std::uint64_t limit = UINT64_MAX - UINT64_MAX % range;
        std::uint64_t x = engine_();
        while (x >= limit) x = engine_();
        return static_cast<int>(x % range);
    }
    // True with probability p.
    bool chance(double p) { return uniform() < p; }
    // An index drawn with probability proportional to weights[i] (all >= 0);
    // uniform when they sum to zero.
    template <class Weights>
    int proportional(const Weights& weights, int n) {
        double total = 0;
        for (int i = 0; i < n; ++i) total += weights[i];
        if (!(total > 0)) return below(n);
        double x = uniform() * total;
        for (int i = 0; i < n; ++i) {
            x -= weights[i];
            if (x < 0) return i;
        }
        for (int i = n - 1; i >= 0; --i)
            if (weights[i] > 0) return i;
        return n - 1;
    }
    std::uint64_t raw() { return engine_(); }

private:
    std::mt19937_64 engine_;
};
