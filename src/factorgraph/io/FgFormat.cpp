#include "factorgraph/io/FgFormat.h"

#include "storage/AtomicFile.h"

#include <climits>
#include <cmath>
#include <fstream>
#include <map>
#include <new>
#include <ostream>
#include <set>
#include <sstream>
#include <unordered_set>
#include <vector>

#include "factorgraph/io/TextScanner.h"

using fgio_detail::describe;
using fgio_detail::TextScanner;
using fgio_detail::Token;

namespace {

struct PendingFactor {
    std::vector<std::int64_t> labels;  // file order
    std::vector<double> table;
};

struct LabelUse {
    int states = 0;
    std::int64_t factor = 0;  // 1-based factor that first used the label
    long line = 0;
};

class FgReader {
public:
    FgReader(TextScanner& scanner, const ReadLimits& limits) : s_(scanner), limits_(limits) {}

    DiscreteModel read() {
        const Token header = s_.next();
        if (header.text.empty())
            throw s_.error(header.line, "the file is empty; expected the number of factors on the first line");
        std::int64_t factorCount = 0;
        if (!fgio_detail::parseInt64(header.text, factorCount) || factorCount < 0)
            throw s_.error(header.line, "expected the number of factors (an integer >= 0) as the first item, found " +
                                            describe(header.text));
        if (!s_.restOfLineBlank()) {
            const Token extra = s_.next();
            throw s_.error(header.line, "expected the number of factors alone on its line, found " +
                                            describe(extra.text) + " after it");
        }
        // Each factor needs at least two numbers (its variable and entry counts).
        if (static_cast<std::uint64_t>(factorCount) > s_.maxTokensLeft() / 2)
            throw s_.error(header.line, "the file declares " + std::to_string(factorCount) +
                                            " factors but the rest of it can hold at most " +
                                            std::to_string(s_.maxTokensLeft() / 2));
        factorCount_ = factorCount;

        std::vector<PendingFactor> pending;
        pending.reserve(static_cast<std::size_t>(factorCount));
        for (factorNo_ = 1; factorNo_ <= factorCount; ++factorNo_) pending.push_back(readFactor());

        const Token rest = s_.next();
        if (!rest.text.empty())
            throw s_.error(rest.line, "expected the end of the file after " + std::to_string(factorCount) +
                                          " factors, found " + describe(rest.text) +
                                          " (the counts in the file do not add up)");
        return build(pending);
    }

private:
    std::string where() const {
        return "factor " + std::to_string(factorNo_) + " of " + std::to_string(factorCount_);
    }

    fgio_detail::Expect expect(const std::string& what) const { return {where(), what}; }

    PendingFactor readFactor() {
        PendingFactor f;
        const std::int64_t n =
            s_.readInteger([&] { return expect("the number of variables"); }, 0, INT_MAX,
                           "an integer from 0 to 2147483647");
        s_.needTokens(2 * static_cast<std::uint64_t>(n) + 1, where(), std::to_string(n) + " variables");
        f.labels.reserve(static_cast<std::size_t>(n));
        std::unordered_set<std::int64_t> seen;
        for (std::int64_t i = 0; i < n; ++i) {
            const std::int64_t label = s_.readInteger(
                [&] { return expect("variable label " + std::to_string(i + 1) + " of " + std::to_string(n)); }, 0,
                INT64_MAX, "an integer >= 0");
            if (!seen.insert(label).second)
                throw s_.error(s_.lastLine(), where() + ": label " + std::to_string(label) +
                                                  " appears twice; a variable may occur only once in a factor");
            f.labels.push_back(label);
        }

        std::int64_t size = 1;
        for (std::int64_t label : f.labels) {
            const std::int64_t states = s_.readInteger(
                [&] { return expect("the cardinality of variable " + std::to_string(label)); }, 1, INT_MAX,
                "an integer from 1 to 2147483647");
            auto [it, fresh] =
                labels_.try_emplace(label, LabelUse{static_cast<int>(states), factorNo_, s_.lastLine()});
            if (!fresh && it->second.states != states)
                throw s_.error(s_.lastLine(), where() + ": variable " + std::to_string(label) + " has " +
                                                  std::to_string(states) + " states here but " +
                                                  std::to_string(it->second.states) + " in factor " +
                                                  std::to_string(it->second.factor) + " (line " +
                                                  std::to_string(it->second.line) + ")");
            if (size > limits_.maxFactorEntries / states)
                throw s_.error(s_.lastLine(), where() + ": the table would have more than " +
                                                  std::to_string(limits_.maxFactorEntries) + " entries (the limit)");
            size *= states;
        }
        if (size > limits_.maxTotalEntries - totalEntries_)
            throw s_.error(s_.lastLine(), where() + ": the tables would have more than " +
                                              std::to_string(limits_.maxTotalEntries) + " entries in all (the limit)");
        totalEntries_ += size;

        const std::int64_t k = s_.readInteger([&] { return expect("the number of listed entries"); }, 0,
                                              INT64_MAX, "an integer >= 0");
        s_.needTokens(2 * static_cast<std::uint64_t>(k), where(), std::to_string(k) + " entries");
        try {
            f.table.assign(static_cast<std::size_t>(size), 0.0);
        } catch (const std::bad_alloc&) {
            throw s_.error(s_.lastLine(),
                           where() + ": not enough memory for a table of " + std::to_string(size) + " entries");
        }
        for (std::int64_t e = 1; e <= k; ++e) {
            auto entry = [&] { return "entry " + std::to_string(e) + " of " + std::to_string(k); };
            const std::int64_t index =
                s_.readInteger([&] { return expect("the index of " + entry()); }, INT64_MIN, INT64_MAX, "an integer");
            if (index < 0 || index >= size)
                throw s_.error(s_.lastLine(), where() + ": index " + std::to_string(index) + " of " + entry() +
                                                  " is outside the table (0.." + std::to_string(size - 1) + ")");
            f.table[static_cast<std::size_t>(index)] = s_.readValue([&] { return expect("the value of " + entry()); });
        }
        return f;
    }

    DiscreteModel build(std::vector<PendingFactor>& pending) const {
        if (labels_.size() > static_cast<std::size_t>(INT_MAX))
            throw s_.error(s_.lastLine(), "the file has more variables than supported");
        DiscreteModel model;
        std::map<std::int64_t, int> index;  // labels_ is ordered: ascending label order
        model.variables.reserve(labels_.size());
        for (const auto& [label, use] : labels_) {
            index.emplace(label, static_cast<int>(model.variables.size()));
            model.variables.push_back(DiscreteVariable{std::to_string(label), use.states});
        }
        model.factors.reserve(pending.size());
        for (PendingFactor& p : pending) {
            DiscreteFactor f;
            f.variables.reserve(p.labels.size());
            for (std::int64_t label : p.labels) f.variables.push_back(index.at(label));
            f.table = std::move(p.table);
            model.factors.push_back(std::move(f));
        }
        return model;
    }

    TextScanner& s_;
    const ReadLimits& limits_;
    std::int64_t factorCount_ = 0;
    std::int64_t factorNo_ = 0;
    std::int64_t totalEntries_ = 0;
    std::map<std::int64_t, LabelUse> labels_;
};

bool isCanonicalLabel(const std::string& label) {
    if (label.empty() || label.size() > 19) return false;
    for (char c : label)
        if (c < '0' || c > '9') return false;
    if (label.size() > 1 && label[0] == '0') return false;
    std::int64_t v = 0;
    return fgio_detail::parseInt64(label, v);
}

}  // namespace

DiscreteModel readFg(std::istream& in, const std::string& fileName, const ReadLimits& limits) {
    TextScanner scanner(fgio_detail::readWholeStream(in, fileName), fileName);
    return FgReader(scanner, limits).read();
}

DiscreteModel readFgFile(const std::string& path, const ReadLimits& limits) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw FWError::inFile(path, -1, "cannot open the file for reading");
    return readFg(in, path, limits);
}

bool fgLabelsUsable(const DiscreteModel& model) {
    std::set<std::string> seen;
    for (const DiscreteVariable& v : model.variables)
        if (!isCanonicalLabel(v.label) || !seen.insert(v.label).second) return false;
    return true;
}

void writeFg(std::ostream& out, const DiscreteModel& model, const FgWriteOptions& options) {
    model.validate();
    const bool useLabels = fgLabelsUsable(model);
    auto name = [&](int v) {
        return useLabels ? model.variables[static_cast<std::size_t>(v)].label : std::to_string(v);
    };

    std::string text;
    if (!options.comment.empty()) {
        std::size_t start = 0;
        while (start <= options.comment.size()) {
            std::size_t end = options.comment.find('\n', start);
            if (end == std::string::npos) end = options.comment.size();
            text += "# " + options.comment.substr(start, end - start) + "\n";
            start = end + 1;
        }
    }
    text += std::to_string(model.factors.size()) + "\n";
    for (const DiscreteFactor& f : model.factors) {
        text += "\n" + std::to_string(f.variables.size()) + "\n";
        for (std::size_t i = 0; i < f.variables.size(); ++i) text += (i ? " " : "") + name(f.variables[i]);
        text += "\n";
        for (std::size_t i = 0; i < f.variables.size(); ++i)
            text += (i ? " " : "") +
                    std::to_string(model.variables[static_cast<std::size_t>(f.variables[i])].states);
        text += "\n";
        std::size_t listed = 0;
        for (double v : f.table)
            if (!options.onlyNonZeros || v != 0) ++listed;
        text += std::to_string(listed) + "\n";
        for (std::size_t i = 0; i < f.table.size(); ++i)
            if (!options.onlyNonZeros || f.table[i] != 0)
                text += std::to_string(i) + " " + fgio_detail::formatDouble(f.table[i]) + "\n";
        // Keep the buffer small on big models.
        if (text.size() > (1u << 20)) {
            out.write(text.data(), static_cast<std::streamsize>(text.size()));
            text.clear();
        }
    }
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
    if (!out) throw FWError("writing the .fg file failed");
}

void writeFgFile(const std::string& path, const DiscreteModel& model, const FgWriteOptions& options) {
    // Written aside and renamed over `path` (AtomicFile): a kill or a full
    // disk while writing leaves the previous file as it was.
    std::ostringstream text;
    try {
        writeFg(text, model, options);
    } catch (const FWError& e) {
        FWError::Location where;
        where.file = path;
        throw e.within(where);
    }
    writeFileAtomically(path, text.str());
}

bool sameModel(const DiscreteModel& a, const DiscreteModel& b, std::string* difference) {
    auto differ = [&](const std::string& what) {
        if (difference) *difference = what;
        return false;
    };
    if (a.variables.size() != b.variables.size())
        return differ("variable count " + std::to_string(a.variables.size()) + " vs " +
                      std::to_string(b.variables.size()));
    for (std::size_t i = 0; i < a.variables.size(); ++i) {
        if (a.variables[i].label != b.variables[i].label)
            return differ("variable " + std::to_string(i) + ": label '" + a.variables[i].label + "' vs '" +
                          b.variables[i].label + "'");
        if (a.variables[i].states != b.variables[i].states)
            return differ("variable " + std::to_string(i) + ": states " + std::to_string(a.variables[i].states) +
                          " vs " + std::to_string(b.variables[i].states));
    }
    if (a.factors.size() != b.factors.size())
        return differ("factor count " + std::to_string(a.factors.size()) + " vs " + std::to_string(b.factors.size()));
    for (std::size_t i = 0; i < a.factors.size(); ++i) {
        const DiscreteFactor& fa = a.factors[i];
        const DiscreteFactor& fb = b.factors[i];
        if (fa.variables != fb.variables) return differ("factor " + std::to_string(i) + ": variables differ");
        if (fa.cpd != fb.cpd) return differ("factor " + std::to_string(i) + ": cpd flag differs");
        if (fa.table.size() != fb.table.size()) return differ("factor " + std::to_string(i) + ": table sizes differ");
        for (std::size_t j = 0; j < fa.table.size(); ++j)
            if (!(fa.table[j] == fb.table[j]))
                return differ("factor " + std::to_string(i) + ", entry " + std::to_string(j) + ": " +
                              fgio_detail::formatDouble(fa.table[j]) + " vs " +
                              fgio_detail::formatDouble(fb.table[j]));
    }
    return true;
}
