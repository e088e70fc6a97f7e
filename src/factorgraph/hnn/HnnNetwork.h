#pragma once

#include <string>
#include <vector>

// The numbers of a hierarchical navigation network (§4.4, Figs. 4.4 and 4.7)
// in flat arrays, and its directed message passing: the compiled form that
// exploration, training and evaluation run on, thousands of times per
// second. The editable form (one node object per P, D, V, W, S, F, +, G, A)
// is built from and written back to this.
//
// Levels h = 0 .. L-1 hold n(h) states. The world's position and the
// destination enter as one-hot vectors over its positions through the input
// maps V(-1) and W(-1) (§4.6); V(h) and W(h) map level h to level h+1.
struct HnnShape {
    int positions = 0;        // of the world: the input vectors' length
    std::vector<int> levels;  // n(0), n(1), ...: states per level
    int actions = 0;          // K: the length of A's message

    int levelCount() const { return static_cast<int>(levels.size()); }
    // The numbers the network holds: maps, instructors and G.
    double parameterCount() const;
    // Empty when usable, else what is wrong ("level 1 has 0 states", a
    // network beyond maximumParameters, ...).
    std::string problem() const;

    // 2^26 numbers (512 MiB): far above §4.6's networks (about 40,000), far
    // below what would exhaust a machine running one network per core.
    static constexpr double maximumParameters = 67108864.0;
};

// A column-normalised map from `inputs` states to `outputs` states,
// p_out = M p_in (eqs. 4.1, 4.2). Stored column by column: an input state's
// weights are contiguous, which is what a one-hot input reads and what the
// normalisation after each learning step walks.
struct HnnMap {
    int inputs = 0;
    int outputs = 0;
    std::vector<double> weights;  // inputs * outputs; weights[j * outputs + i] = m_ij

    HnnMap() = default;
    HnnMap(int inputCount, int outputCount);
    const double* column(int j) const { return weights.data() + static_cast<std::size_t>(j) * outputs; }
    double* column(int j) { return weights.data() + static_cast<std::size_t>(j) * outputs; }
    // out = M in (out is resized), over in's entries above relativeCutoff
    // of its largest (significantEntries).
    void apply(const std::vector<double>& in, std::vector<double>& out, double relativeCutoff) const;
};

// The indices of x's entries above relativeCutoff times its largest (and
// above 1e-12): the terms a contraction with x has to add. Returns the
// largest entry (0 for an empty or all-zero x).
double significantEntries(const std::vector<double>& x, std::vector<int>& indices, double relativeCutoff);

class HnnNetwork {
public:
    // The messages of one pass, per level (Fig. 4.7): p = P(h)'s message
    // (current position), d = D(h)'s (destination), g = F(h)'s (subgoals
    // compatible with the level above), s = S(h)'s (the + node's weighted
    // sum, eq. 4.5); a = G's message to A (one value per action).
    struct Messages {
        std::vector<std::vector<double>> p, d, g, s;
        std::vector<double> a;
    };

    // Every parameter at a constant (§4.6: no knowledge of the world): the
    // maps uniform, the instructors zero. Throws FWError when the shape has
    // a problem().
    explicit HnnNetwork(HnnShape shape);

    const HnnShape& shape() const { return shape_; }
    int levelCount() const { return shape_.levelCount(); }
    int states(int level) const { return shape_.levels[static_cast<std::size_t>(level)]; }

    // h = -1 .. L-2.
    HnnMap& positionMap(int h) { return positionMaps_[static_cast<std::size_t>(h + 1)]; }
    const HnnMap& positionMap(int h) const { return positionMaps_[static_cast<std::size_t>(h + 1)]; }
    HnnMap& destinationMap(int h) { return destinationMaps_[static_cast<std::size_t>(h + 1)]; }
    const HnnMap& destinationMap(int h) const { return destinationMaps_[static_cast<std::size_t>(h + 1)]; }

    // F(h), h = 0 .. L-2 (eq. 4.3): f[(j * n(h) + i) * n(h) + k] = f_ijk for
    // j over S(h+1)'s states, i over P(h)'s, k over the subgoals at h.
    std::vector<double>& instructor(int h) { return instructors_[static_cast<std::size_t>(h)]; }
    const std::vector<double>& instructor(int h) const { return instructors_[static_cast<std::size_t>(h)]; }
    // G: g[(j * n(0) + i) * K + k] for j over S(0), i over P(0), k over actions.
    std::vector<double>& actionInstructor() { return actionInstructor_; }
    const std::vector<double>& actionInstructor() const { return actionInstructor_; }

    // The + node's weight of the destination against the level above (eq. 4.5).
    double destinationWeight() const { return alpha_; }
    void setDestinationWeight(double alpha) { alpha_ = alpha; }

    // One directed pass for a position and a destination: up through the
    // maps, down through the instructors, out at A (unless `withAction` is
    // false: training needs every message but A's).
    void propagate(int position, int destination, Messages& m, bool withAction = true) const;

    // Entries of a message below this fraction of its largest entry add no
    // term to a contraction. Learning makes every map entry decay
    // geometrically but never to zero; without the cut every message stays
    // dense and each pass costs the full tables. At 1e-6 a position's code
    // stayed dense for most of a §4.6 run; at 1e-3 it is sparse after about
    // a third of it, and a world trains in two thirds of the time with the
    // same spread of path penalties over 64 worlds (docs/performance.md,
    // "Hierarchical navigation networks"). The terms dropped change a
    // message by less than (number of states) * cutoff of its largest
    // entry. 0 computes every term (what the editor's node rules do).
    static constexpr double defaultRelativeCutoff = 1e-3;
    double relativeCutoff() const { return relativeCutoff_; }
    // In [0, 1); throws FWError otherwise.
    void setRelativeCutoff(double cutoff);

    // A's message for every (position, destination) pair, the way
    // propagate() computes it but sharing what does not depend on the
    // destination: out[(destination * N + position) * K + k].
    void actionMessagesForAllPairs(std::vector<double>& out) const;

private:
    void sendDown(int level, const std::vector<double>& p, const std::vector<double>& sAbove,
                  std::vector<double>& g) const;
    void combine(const std::vector<double>& d, const std::vector<double>& g, std::vector<double>& s) const;
    void sendAction(const std::vector<double>& p0, const std::vector<double>& s0, std::vector<double>& a) const;

    HnnShape shape_;
    std::vector<HnnMap> positionMaps_, destinationMaps_;
    std::vector<std::vector<double>> instructors_;
    std::vector<double> actionInstructor_;
    double alpha_ = 0.9;
    double relativeCutoff_ = defaultRelativeCutoff;
};
