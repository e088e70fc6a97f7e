#include "factorgraph/engine/MapSearch.h"

#include "factorgraph/engine/CompiledGraph.h"
#include "factorgraph/engine/FactorKernels.h"

#include <algorithm>

namespace MapSearch {

namespace {

std::size_t us(int i) { return static_cast<std::size_t>(i); }

// Backtracking over the variables' domains (the states still possible),
// kept generalised arc consistent: a state stays in a domain only while
// each factor of its variable has a non-zero entry that uses it and only
// states still in the other variables' domains. Choosing a state empties
// the rest of the domain and propagates; a domain that runs empty undoes
// the choice. The next variable is the one with the fewest states left
// (ties: lowest index), which keeps the search near the conflict.
class Search {
public:
    Search(const Inputs& in, std::size_t budget) : in_(in), g_(in.graph), budget_(budget) {}

    bool run(std::vector<int>& x) {
        const int nv = g_.variableCount();
        alive_.assign(in_.varOffset[us(nv)], 0);
        count_.assign(us(nv), 0);
        for (int v = 0; v < nv; ++v)
            for (int s = 0; s < g_.states(v); ++s)
                if (in_.evidence[in_.varOffset[us(v)] + us(s)] > 0.0) {
                    alive_[in_.varOffset[us(v)] + us(s)] = 1;
                    ++count_[us(v)];
                }
        queued_.assign(us(g_.factorCount()), 0);
        for (int f = 0; f < g_.factorCount(); ++f) enqueue(f);
        if (!propagate()) return false;

        struct Level {
            int variable;
            std::vector<int> states;  // in the order they are tried
            std::size_t next = 0;
            std::size_t trailMark = 0;
        };
        std::vector<Level> levels;
        for (;;) {
            const int v = mostConstrainedOpenVariable();
            if (v < 0) break;  // every domain is a single state: a solution
            levels.push_back({v, statesByPreference(v, x[us(v)]), 0, trail_.size()});
            // Try states of the top level; on exhaustion go back a level.
            while (!levels.empty()) {
                Level& level = levels.back();
                undoTo(level.trailMark);
                if (level.next == level.states.size()) {
                    levels.pop_back();
                    continue;
                }
                if (spent_ > budget_) return false;
                if (choose(level.variable, level.states[level.next++])) break;
            }
            if (levels.empty()) return false;  // no assignment of positive probability
        }
        for (int v = 0; v < nv; ++v) {
            const std::size_t o = in_.varOffset[us(v)];
            x[us(v)] = static_cast<int>(std::find(alive_.begin() + static_cast<std::ptrdiff_t>(o),
                                                  alive_.begin() + static_cast<std::ptrdiff_t>(o) + g_.states(v),
                                                  char{1}) -
                                        (alive_.begin() + static_cast<std::ptrdiff_t>(o)));
        }
        return true;
    }

private:
    int mostConstrainedOpenVariable() {
        spent_ += us(g_.variableCount());  // the scan counts against the budget too
        int best = -1;
        for (int v = 0; v < g_.variableCount(); ++v)
            if (count_[us(v)] > 1 && (best < 0 || count_[us(v)] < count_[us(best)])) best = v;
        return best;
    }

    std::vector<int> statesByPreference(int v, int first) const {
        const std::size_t o = in_.varOffset[us(v)];
        const double* p = in_.preference + o;
        std::vector<int> s;
        for (int k = 0; k < g_.states(v); ++k)
            if (alive_[o + us(k)]) s.push_back(k);
        std::stable_sort(s.begin(), s.end(), [&](int a, int b) {
            if (p[a] != p[b]) return p[a] > p[b];
            return a == first && b != first;
        });
        return s;
    }

    // Keeps only state s of v and propagates; false on a wipe-out (the
    // caller undoes).
    bool choose(int v, int s) {
        for (int k = 0; k < g_.states(v); ++k)
            if (k != s) remove(v, k);
        return propagate();
    }

    void remove(int v, int s) {
        const std::size_t i = in_.varOffset[us(v)] + us(s);
        if (!alive_[i]) return;
        alive_[i] = 0;
        --count_[us(v)];
        trail_.push_back({v, s});
        for (const int* e = g_.variableEdgesBegin(v); e != g_.variableEdgesEnd(v); ++e) enqueue(g_.edgeFactor(*e));
    }

    void undoTo(std::size_t mark) {
        while (trail_.size() > mark) {
            const auto [v, s] = trail_.back();
            trail_.pop_back();
            alive_[in_.varOffset[us(v)] + us(s)] = 1;
            ++count_[us(v)];
        }
    }

    void enqueue(int f) {
        if (queued_[us(f)]) return;
        queued_[us(f)] = 1;
        queue_.push_back(f);
    }

    bool propagate() {
        bool ok = true;
        while (!queue_.empty()) {
            const int f = queue_.back();
            queue_.pop_back();
            queued_[us(f)] = 0;
            if (ok) ok = revise(f);  // after a wipe-out only the queue is emptied
        }
        return ok;
    }

    // Removes the states of f's variables that no usable entry of f
    // supports; false if a domain runs empty.
    bool revise(int f) {
        const int d = g_.degree(f);
        if (d == 0) return true;
        const int* vars = g_.factorVariables(f);
        const int* dims = g_.factorDims(f);
        const double* t = g_.table(f);
        const std::size_t n = g_.tableSize(f);
        spent_ += n;
        std::size_t base[FactorKernels::kMaxDegree];
        std::size_t total = 0;
        for (int a = 0; a < d; ++a) {
            base[a] = total;
            total += us(dims[a]);
        }
        supported_.assign(total, 0);
        int state[FactorKernels::kMaxDegree] = {};
        for (std::size_t i = 0; i < n; ++i) {
            if (t[i] > 0.0) {
                bool usable = true;
                for (int a = 0; a < d && usable; ++a) usable = alive_[in_.varOffset[us(vars[a])] + us(state[a])] != 0;
                if (usable)
                    for (int a = 0; a < d; ++a) supported_[base[a] + us(state[a])] = 1;
            }
            for (int a = 0; a < d && ++state[a] == dims[a]; ++a) state[a] = 0;
        }
        for (int a = 0; a < d; ++a) {
            const int v = vars[a];
            for (int s = 0; s < dims[a]; ++s)
                if (!supported_[base[a] + us(s)]) remove(v, s);
            if (count_[us(v)] == 0) return false;
        }
        return true;
    }

    const Inputs& in_;
    const CompiledGraph& g_;
    const std::size_t budget_;
    std::size_t spent_ = 0;
    std::vector<char> alive_;  // per variable state (at varOffset): still possible
    std::vector<int> count_;   // per variable: states alive
    std::vector<std::pair<int, int>> trail_;  // removed (variable, state), for undo
    std::vector<int> queue_;
    std::vector<char> queued_;
    std::vector<char> supported_;
};

}  // namespace

bool findPositiveAssignment(const Inputs& in, std::vector<int>& x, std::size_t budget) {
    return Search(in, budget).run(x);
}

}  // namespace MapSearch
