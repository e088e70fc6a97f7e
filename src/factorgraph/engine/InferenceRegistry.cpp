#include "factorgraph/engine/InferenceRegistry.h"

#include "factorgraph/engine/BuiltInAlgorithms.h"
#include "factorgraph/engine/bp/LoopySchedule.h"
#include "framework/FWError.h"

#include <cmath>
#include <limits>

namespace InferenceRegistry {

namespace {

using Kind = Setting::Kind;

std::vector<std::vector<std::string>> scheduleChoices() {
    std::vector<std::vector<std::string>> choices;
    for (const LoopyScheduleInfo& s : loopySchedules()) {
        std::vector<std::string> names{s.name};
        names.insert(names.end(), s.aliases.begin(), s.aliases.end());
        choices.push_back(names);
    }
    return choices;
}

std::vector<Setting> bpSettings() {
    return {
        {"schedule", Kind::Choice, "seq", "the loopy update order", scheduleChoices(), 0, 0, false},
        {"tol", Kind::Number, "1e-09", "stop when no variable belief changes by more than this (L-inf)", {}, 0,
         std::numeric_limits<double>::infinity(), false},
        {"maxiter", Kind::Integer, "10000", "largest number of sweeps", {}, 1, 2147483647, false},
        {"damping", Kind::Number, "0", "new = (1 - damping) * computed + damping * old", {}, 0, 1, true},
        {"threads", Kind::Integer, "1", "worker threads of the parallel schedule (same results)", {}, 1, 64, false},
        {"loopy", Kind::Choice, "0", "1: iterate on forests too instead of the exact two-pass schedule",
         {{"0", "no", "false"}, {"1", "yes", "true"}}, 0, 0, false},
    };
}

std::vector<Setting> exactSettings() {
    return {{"maxentries", Kind::Integer, "0",
             "largest junction tree allowed, in table entries (0: half the machine's memory)", {}, 0, 1e15, false}};
}

// The value in canonical spelling, or throws naming method and key.
std::string checkValue(const std::string& method, const Setting& s, const std::string& value) {
    auto bad = [&]() -> FWError {
        return FWError("inference method " + method + ": " + s.key + "='" + value + "' is not " + s.allowed());
    };
    if (s.kind == Kind::Choice) {
        for (const auto& names : s.choices)
            for (const std::string& n : names)
                if (n == value) return names.front();
        throw bad();
    }
    double x = 0;
    if (!InferenceSettings::parseNumber(value, x) || std::isnan(x)) throw bad();
    if (x < s.minimum || x > s.maximum || (s.belowMaximum && x >= s.maximum)) throw bad();
    if (s.kind == Kind::Integer) {
        if (x != std::floor(x)) throw bad();
        return std::to_string(static_cast<long long>(x));
    }
    return InferenceSettings::formatNumber(x);
}

std::string methodNames() {
    std::string names;
    for (const Method& m : methods()) names += (names.empty() ? "" : ", ") + m.name;
    return names;
}

const std::string& value(const InferenceSettings& s, const char* key) {
    const std::string* v = s.find(key);
    if (!v) throw FWError("inference settings '" + s.toString() + "' lack '" + key + "'");
    return *v;
}

double number(const InferenceSettings& s, const char* key) {
    double x = 0;
    if (!InferenceSettings::parseNumber(value(s, key), x))
        throw FWError("inference settings '" + s.toString() + "': " + key + " is not a number");
    return x;
}

}  // namespace

std::string Setting::allowed() const {
    if (kind == Kind::Choice) {
        std::string text;
        for (std::size_t i = 0; i < choices.size(); ++i)
            text += (i == 0 ? "" : i + 1 == choices.size() ? " or " : ", ") + choices[i].front();
        return text;
    }
    const std::string lo = InferenceSettings::formatNumber(minimum);
    if (std::isinf(maximum)) return std::string(kind == Kind::Integer ? "an integer" : "a number") + " >= " + lo;
    return std::string(kind == Kind::Integer ? "an integer" : "a number") + " in [" + lo + ", " +
           InferenceSettings::formatNumber(maximum) + (belowMaximum ? ")" : "]");
}

const std::vector<Method>& methods() {
    static const std::vector<Method> table = {
        {"bp", "sum-product belief propagation: marginals, log Z (exact on forests, Bethe otherwise)", bpSettings(), false,
         &BuiltInAlgorithms::createBeliefPropagation},
        {"maxprod", "max-product belief propagation: max-marginals and a MAP assignment", bpSettings(), true,
         &BuiltInAlgorithms::createBeliefPropagation},
        {"exact", "exact marginals and log Z by a junction tree", exactSettings(), false,
         &BuiltInAlgorithms::createExact},
        {"exact-map", "the exact MAP assignment by max-product on the junction tree", exactSettings(), true,
         &BuiltInAlgorithms::createExact},
    };
    return table;
}

const Method* find(const std::string& name) {
    for (const Method& m : methods())
        if (m.name == name) return &m;
    return nullptr;
}

InferenceSettings canonical(const InferenceSettings& settings) {
    const Method* m = find(settings.method());
    if (!m) throw FWError("unknown inference method '" + settings.method() + "' (known: " + methodNames() + ")");
    for (const auto& kv : settings.values()) {
        bool known = false;
        for (const Setting& s : m->settings) known = known || s.key == kv.first;
        if (!known) {
            std::string keys;
            for (const Setting& s : m->settings) keys += (keys.empty() ? "" : ", ") + s.key;
            throw FWError("inference method " + m->name + " has no setting '" + kv.first +
                          "' (its settings: " + (keys.empty() ? "none" : keys) + ")");
        }
    }
    InferenceSettings out(m->name);
    for (const Setting& s : m->settings) {
        const std::string* v = settings.find(s.key);
        out.set(s.key, checkValue(m->name, s, v ? *v : s.defaultValue));
    }
    return out;
}

InferenceSettings canonical(const std::string& text) { return canonical(InferenceSettings::parse(text)); }

std::unique_ptr<InferenceAlgorithm> create(const InferenceSettings& settings, const CompiledGraph& graph) {
    const InferenceSettings c = canonical(settings);
    return find(c.method())->create(graph, c);
}

BPOptions bpOptions(const InferenceSettings& settings) {
    BPOptions o;
    o.maxProduct = settings.method() == "maxprod";
    o.schedule = value(settings, "schedule");
    o.tolerance = number(settings, "tol");
    o.maxIterations = static_cast<int>(number(settings, "maxiter"));
    o.damping = number(settings, "damping");
    o.threads = static_cast<int>(number(settings, "threads"));
    o.exactOnTrees = value(settings, "loopy") == "0";
    return o;
}

InferenceSettings fromBpOptions(const BPOptions& o) {
    InferenceSettings s(o.maxProduct ? "maxprod" : "bp");
    s.set("schedule", o.schedule);
    s.set("tol", InferenceSettings::formatNumber(o.tolerance));
    s.set("maxiter", std::to_string(o.maxIterations));
    s.set("damping", InferenceSettings::formatNumber(o.damping));
    s.set("threads", std::to_string(o.threads));
    s.set("loopy", o.exactOnTrees ? "0" : "1");
    return canonical(s);
}

double maxExactEntries(const InferenceSettings& settings) {
    return number(settings, "maxentries");
}

}  // namespace InferenceRegistry
