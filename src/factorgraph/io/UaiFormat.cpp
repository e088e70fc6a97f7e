#include "factorgraph/io/UaiFormat.h"

#include <algorithm>
#include <climits>
#include <fstream>
#include <new>
#include <ostream>
#include <sstream>
#include <unordered_map>
#include <vector>

#include "factorgraph/io/TextScanner.h"
#include "storage/AtomicFile.h"

using fgio_detail::describe;
using fgio_detail::Expect;
using fgio_detail::TextScanner;
using fgio_detail::Token;

namespace {

std::string upper(std::string_view s) {
    std::string u(s);
    for (char& c : u)
        if (c >= 'a' && c <= 'z') c = static_cast<char>(c - 'a' + 'A');
    return u;
}

DiscreteModel parseUai(TextScanner& s, const ReadLimits& limits) {
    const Token kind = s.next();
    if (kind.text.empty()) throw s.error(kind.line, "the file is empty; expected MARKOV or BAYES");
    const std::string type = upper(kind.text);
    if (type != "MARKOV" && type != "BAYES")
        throw s.error(kind.line, "expected MARKOV or BAYES as the first word, found " + describe(kind.text));

    DiscreteModel model;
    const std::int64_t nvars = s.readInteger([] { return Expect{"the header", "the number of variables"}; }, 0,
                                             INT_MAX, "an integer from 0 to 2147483647");
    s.needTokens(static_cast<std::uint64_t>(nvars) + 1, "the header", std::to_string(nvars) + " variables");
    model.variables.reserve(static_cast<std::size_t>(nvars));
    // Every variable's states count too: inference keeps a belief and
    // messages of that length per variable.
    std::int64_t total = 0;
    for (std::int64_t v = 0; v < nvars; ++v) {
        const std::int64_t states = s.readInteger(
            [&] { return Expect{"the header", "the cardinality of variable " + std::to_string(v)}; }, 1, INT_MAX,
            "an integer from 1 to 2147483647");
        if (states > limits.maxVariableStates)
            throw s.error(s.lastLine(), "the header: variable " + std::to_string(v) + " has " + std::to_string(states) +
                                            " states, more than " + std::to_string(limits.maxVariableStates) +
                                            " (the limit)");
        if (states > limits.maxTotalEntries - total)
            throw s.error(s.lastLine(), "the header: variable " + std::to_string(v) + " has " + std::to_string(states) +
                                            " states; with the others that is more than " +
                                            std::to_string(limits.maxTotalEntries) + " entries in all (the limit)");
        total += states;
        model.variables.push_back(DiscreteVariable{std::to_string(v), static_cast<int>(states)});
    }

    const std::int64_t nfun = s.readInteger([] { return Expect{"the header", "the number of functions"}; }, 0,
                                            INT_MAX, "an integer from 0 to 2147483647");
    // Each function needs a scope size and a table size at least.
    s.needTokens(2 * static_cast<std::uint64_t>(nfun), "the header", std::to_string(nfun) + " functions");
    auto function = [&](std::int64_t i) { return "function " + std::to_string(i + 1) + " of " + std::to_string(nfun); };

    model.factors.resize(static_cast<std::size_t>(nfun));
    std::vector<std::int64_t> sizes(static_cast<std::size_t>(nfun));
    for (std::int64_t i = 0; i < nfun; ++i) {
        const std::string scope = "the scope of " + function(i);
        const std::int64_t k =
            s.readInteger([&] { return Expect{scope, "the number of variables"}; }, 0, nvars,
                          "an integer from 0 to the number of variables");
        std::vector<int> vars;
        vars.reserve(static_cast<std::size_t>(k));
        std::int64_t size = 1;
        for (std::int64_t j = 0; j < k; ++j) {
            const std::int64_t v = s.readInteger(
                [&] { return Expect{scope, "variable " + std::to_string(j + 1) + " of " + std::to_string(k)}; }, 0,
                nvars - 1, "a variable number from 0 to the number of variables - 1");
            if (std::find(vars.begin(), vars.end(), v) != vars.end())
                throw s.error(s.lastLine(), scope + ": variable " + std::to_string(v) +
                                                " appears twice; a variable may occur only once in a function");
            vars.push_back(static_cast<int>(v));
            const int states = model.variables[static_cast<std::size_t>(v)].states;
            if (size > limits.maxFactorEntries / states)
                throw s.error(s.lastLine(), scope + ": the table would have more than " +
                                                std::to_string(limits.maxFactorEntries) + " entries (the limit)");
            size *= states;
        }
        if (size > limits.maxTotalEntries - total)
            throw s.error(s.lastLine(), scope + ": the tables would have more than " +
                                            std::to_string(limits.maxTotalEntries) + " entries in all (the limit)");
        total += size;
        // UAI varies the last scope variable fastest, DiscreteFactor the first.
        std::reverse(vars.begin(), vars.end());
        model.factors[static_cast<std::size_t>(i)].variables = std::move(vars);
        sizes[static_cast<std::size_t>(i)] = size;
    }

    for (std::int64_t i = 0; i < nfun; ++i) {
        const std::string table = "the table of " + function(i);
        const std::int64_t size = sizes[static_cast<std::size_t>(i)];
        const std::int64_t count =
            s.readInteger([&] { return Expect{table, "the number of entries"}; }, 0, INT64_MAX, "an integer >= 0");
        if (count != size)
            throw s.error(s.lastLine(), table + ": the number of entries is " + std::to_string(count) + ", expected " +
                                            std::to_string(size) + " (the product of the scope's cardinalities)");
        s.needTokens(static_cast<std::uint64_t>(size), table, std::to_string(size) + " entries");
        std::vector<double>& values = model.factors[static_cast<std::size_t>(i)].table;
        try {
            values.reserve(static_cast<std::size_t>(size));
        } catch (const std::bad_alloc&) {
            throw s.error(s.lastLine(), table + ": not enough memory for " + std::to_string(size) + " entries");
        }
        for (std::int64_t e = 0; e < size; ++e)
            values.push_back(s.readValue(
                [&] { return Expect{table, "entry " + std::to_string(e + 1) + " of " + std::to_string(size)}; }));
    }

    const Token rest = s.next();
    if (!rest.text.empty())
        throw s.error(rest.line, "expected the end of the file after the table of the last function, found " +
                                     describe(rest.text) + " (the counts in the file do not add up)");
    return model;
}

// Where each evidence item was, so that checks against the model can name
// the line.
struct EvidItem {
    int variable;
    int state;
    long line;
};

std::vector<EvidItem> parseEvid(const std::string& text, const std::string& fileName) {
    // First pass: the layout. UAI-2014 is "N v1 x1 ... vN xN" (2N+1 numbers).
    // UAI-2010 puts the number of samples alone on the first line and one
    // sample "N v1 x1 ..." per following line (2N+2 numbers for one sample:
    // an even count, so it is never confused with the odd UAI-2014 count).
    TextScanner probe(text, fileName);
    const Token first = probe.next();
    if (first.text.empty()) throw probe.error(first.line, "the file is empty; expected the number of observed variables");
    std::int64_t firstValue = 0;
    if (!fgio_detail::parseInt64(first.text, firstValue) || firstValue < 0)
        throw probe.error(first.line, "expected the number of observed variables (an integer >= 0) as the first "
                                      "item, found " + describe(first.text));
    const bool firstAlone = probe.restOfLineBlank();
    std::uint64_t tokens = 1;
    while (!probe.next().text.empty()) ++tokens;
    const bool newLayout = tokens == 1 + 2 * static_cast<std::uint64_t>(firstValue);
    const bool oldLayout = !newLayout && firstAlone && tokens > 1;

    TextScanner s(text, fileName);
    std::string where = "the evidence";
    if (oldLayout) {
        s.readInteger([] { return Expect{"the evidence", "the number of samples"}; }, 0, INT64_MAX, "an integer");
        if (firstValue != 1)
            throw s.error(first.line, "the file holds " + std::to_string(firstValue) +
                                          " evidence samples (UAI-2010 layout); only files with exactly one are "
                                          "supported");
        where = "the evidence sample";
    }
    const std::int64_t n = s.readInteger([&] { return Expect{where, "the number of observed variables"}; }, 0,
                                         INT_MAX, "an integer from 0 to 2147483647");
    s.needTokens(2 * static_cast<std::uint64_t>(n), where, std::to_string(n) + " observed variables");
    std::vector<EvidItem> items;
    items.reserve(static_cast<std::size_t>(n));
    for (std::int64_t i = 0; i < n; ++i) {
        auto item = [&] { return "observation " + std::to_string(i + 1) + " of " + std::to_string(n); };
        const std::int64_t v = s.readInteger([&] { return Expect{where, "the variable of " + item()}; }, 0, INT_MAX,
                                             "a variable number >= 0");
        const long line = s.lastLine();
        const std::int64_t x = s.readInteger([&] { return Expect{where, "the state of " + item()}; }, 0, INT_MAX,
                                             "a state number >= 0");
        items.push_back(EvidItem{static_cast<int>(v), static_cast<int>(x), line});
    }
    const Token rest = s.next();
    if (!rest.text.empty())
        throw s.error(rest.line, "expected the end of the file after " + std::to_string(n) +
                                     " observations, found " + describe(rest.text) +
                                     " (the counts in the file do not add up)");
    return items;
}

StateEvidence collect(const std::vector<EvidItem>& items, const std::string& fileName, const DiscreteModel* model) {
    std::unordered_map<std::string, int> index;
    if (model)
        for (std::size_t i = 0; i < model->variables.size(); ++i)
            index.emplace(model->variables[i].label, static_cast<int>(i));
    StateEvidence states;
    for (const EvidItem& item : items) {
        if (model) {
            auto it = index.find(std::to_string(item.variable));
            if (it == index.end())
                throw FWError::inFile(fileName, item.line, "the evidence names variable " +
                                                               std::to_string(item.variable) +
                                                               ", which the model does not have");
            const int states = model->variables[static_cast<std::size_t>(it->second)].states;
            if (item.state >= states)
                throw FWError::inFile(fileName, item.line, "the evidence gives variable " +
                                                               std::to_string(item.variable) + " state " +
                                                               std::to_string(item.state) + ", expected 0.." +
                                                               std::to_string(states - 1));
        }
        auto [it, fresh] = states.emplace(item.variable, item.state);
        if (!fresh && it->second != item.state)
            throw FWError::inFile(fileName, item.line, "variable " + std::to_string(item.variable) +
                                                           " is observed twice, in state " +
                                                           std::to_string(it->second) + " and in state " +
                                                           std::to_string(item.state));
    }
    return states;
}

void appendLine(std::string& text, const std::vector<std::string>& items) {
    for (std::size_t i = 0; i < items.size(); ++i) text += (i ? " " : "") + items[i];
    text += "\n";
}

FWError specError(const std::string& problem) {
    FWError::Location where;
    where.parameter = "--evidence";
    return FWError(problem, where);
}

std::string trimmed(const std::string& s) {
    const std::size_t b = s.find_first_not_of(" \t");
    if (b == std::string::npos) return {};
    const std::size_t e = s.find_last_not_of(" \t");
    return s.substr(b, e - b + 1);
}

}  // namespace

DiscreteModel readUai(std::istream& in, const std::string& fileName, const ReadLimits& limits) {
    TextScanner scanner(fgio_detail::readWholeStream(in, fileName), fileName);
    return parseUai(scanner, limits);
}

DiscreteModel readUaiFile(const std::string& path, const ReadLimits& limits) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw FWError::inFile(path, -1, "cannot open the file for reading");
    return readUai(in, path, limits);
}

void writeUai(std::ostream& out, const DiscreteModel& model) {
    model.validate();
    std::string text = "MARKOV\n" + std::to_string(model.variables.size()) + "\n";
    std::vector<std::string> items;
    for (const DiscreteVariable& v : model.variables) items.push_back(std::to_string(v.states));
    appendLine(text, items);
    text += std::to_string(model.factors.size()) + "\n";
    for (const DiscreteFactor& f : model.factors) {
        items.assign(1, std::to_string(f.variables.size()));
        for (auto it = f.variables.rbegin(); it != f.variables.rend(); ++it) items.push_back(std::to_string(*it));
        appendLine(text, items);
    }
    for (const DiscreteFactor& f : model.factors) {
        text += "\n" + std::to_string(f.table.size()) + "\n";
        for (std::size_t i = 0; i < f.table.size(); ++i)
            text += fgio_detail::formatDouble(f.table[i]) + ((i + 1) % 8 == 0 || i + 1 == f.table.size() ? "\n" : " ");
        if (text.size() > (1u << 20)) {
            out.write(text.data(), static_cast<std::streamsize>(text.size()));
            text.clear();
        }
    }
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
    if (!out) throw FWError("writing the .uai file failed");
}

void writeUaiFile(const std::string& path, const DiscreteModel& model) {
    std::ostringstream text;
    try {
        writeUai(text, model);
    } catch (const FWError& e) {
        FWError::Location where;
        where.file = path;
        throw e.within(where);
    }
    writeFileAtomically(path, text.str());
}

StateEvidence readUaiEvid(std::istream& in, const std::string& fileName) {
    return collect(parseEvid(fgio_detail::readWholeStream(in, fileName), fileName), fileName, nullptr);
}

StateEvidence readUaiEvid(std::istream& in, const std::string& fileName, const DiscreteModel& model) {
    return collect(parseEvid(fgio_detail::readWholeStream(in, fileName), fileName), fileName, &model);
}

StateEvidence readUaiEvidFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw FWError::inFile(path, -1, "cannot open the file for reading");
    return readUaiEvid(in, path);
}

StateEvidence readUaiEvidFile(const std::string& path, const DiscreteModel& model) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw FWError::inFile(path, -1, "cannot open the file for reading");
    return readUaiEvid(in, path, model);
}

Evidence evidenceFromStates(const StateEvidence& states, const DiscreteModel& model) {
    std::unordered_map<std::string, std::size_t> index;
    for (std::size_t i = 0; i < model.variables.size(); ++i) index.emplace(model.variables[i].label, i);
    Evidence evidence(model.variables.size());
    for (const auto& [variable, state] : states) {
        auto it = index.find(std::to_string(variable));
        if (it == index.end())
            throw FWError("the evidence names variable " + std::to_string(variable) +
                          ", which the model does not have");
        const int count = model.variables[it->second].states;
        if (state < 0 || state >= count)
            throw FWError("the evidence gives variable " + std::to_string(variable) + " state " +
                          std::to_string(state) + ", expected 0.." + std::to_string(count - 1));
        evidence[it->second].assign(static_cast<std::size_t>(count), 0.0);
        evidence[it->second][static_cast<std::size_t>(state)] = 1.0;
    }
    return evidence;
}

Evidence parseEvidenceSpec(const std::string& spec, const DiscreteModel& model) {
    std::unordered_map<std::string, std::size_t> index;
    for (std::size_t i = 0; i < model.variables.size(); ++i) index.emplace(model.variables[i].label, i);
    Evidence evidence(model.variables.size());
    std::vector<int> given(model.variables.size(), -1);
    if (trimmed(spec).empty()) return evidence;

    std::size_t start = 0;
    for (int itemNo = 1;; ++itemNo) {
        std::size_t end = spec.find(',', start);
        if (end == std::string::npos) end = spec.size();
        const std::string item = trimmed(spec.substr(start, end - start));
        const std::string which = "item " + std::to_string(itemNo);
        if (item.empty()) throw specError(which + " is empty; expected LABEL=STATE[,LABEL=STATE...]");
        const std::size_t eq = item.find('=');
        if (eq == std::string::npos)
            throw specError(which + " '" + item + "' has no '='; expected LABEL=STATE");
        const std::string label = trimmed(item.substr(0, eq));
        const std::string stateText = trimmed(item.substr(eq + 1));
        if (label.empty()) throw specError(which + " '" + item + "' has no label before '='; expected LABEL=STATE");
        auto it = index.find(label);
        if (it == index.end()) throw specError("unknown variable '" + label + "' in " + which);
        const int count = model.variables[it->second].states;
        std::int64_t state = -1;
        if (!fgio_detail::parseInt64(stateText, state))
            throw specError(which + ": the state of '" + label + "' must be an integer from 0 to " +
                            std::to_string(count - 1) + ", found '" + stateText + "'");
        if (state < 0 || state >= count)
            throw specError(which + ": state " + std::to_string(state) + " of '" + label + "' is out of range 0.." +
                            std::to_string(count - 1));
        int& previous = given[it->second];
        if (previous >= 0 && previous != state)
            throw specError("variable '" + label + "' is given twice, in state " + std::to_string(previous) +
                            " and in state " + std::to_string(state));
        previous = static_cast<int>(state);
        evidence[it->second].assign(static_cast<std::size_t>(count), 0.0);
        evidence[it->second][static_cast<std::size_t>(state)] = 1.0;
        if (end == spec.size()) break;
        start = end + 1;
    }
    return evidence;
}
