#pragma once

#include "datasources/worlds/WorldGenerators.h"

#include <cstdint>

// The draws an agent needs (uniform, below n, a chance, in proportion to
// weights) from the worlds' portable engine (randomBelow, randomUnit: the
// same numbers on every machine and standard library). Each world of an
// experiment is seeded from its index, so results do not depend on
// threads, ranks or shards.
class PortableRandom {
public:
    explicit PortableRandom(std::uint64_t seed = 1) : engine_(seed) {}
    void seed(std::uint64_t s) { engine_.seed(s); }

    // Uniform in [0, 1), 53 random bits.
    double uniform() { return randomUnit(engine_); }
    // Uniform in [0, n), n >= 1.
    int below(int n) { return static_cast<int>(randomBelow(engine_, static_cast<std::uint64_t>(n))); }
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
    RandomEngine& engine() { return engine_; }

private:
    RandomEngine engine_;
};
