#pragma once

#include "factorgraph/engine/InferenceAlgorithm.h"
#include "factorgraph/engine/InferenceSettings.h"
#include "factorgraph/engine/bp/BPOptions.h"

#include <memory>
#include <string>
#include <vector>

// The inference methods by name, with the keys each accepts. Setup files,
// the editor, the command line and the Python module create algorithms
// here and nowhere else. A new method is one InferenceAlgorithm subclass
// and one entry in the table of InferenceRegistry.cpp.
namespace InferenceRegistry {

struct Setting {
    enum class Kind { Choice, Number, Integer };
    std::string key;
    Kind kind = Kind::Number;
    std::string defaultValue;
    std::string summary;  // one line: what it does
    // Choice: the values allowed, each with its accepted aliases (the first
    // spelling is canonical).
    std::vector<std::vector<std::string>> choices;
    // Number, Integer: the range; `belowMaximum` makes the maximum exclusive.
    double minimum = 0, maximum = 0;
    bool belowMaximum = false;
    // What the values may be, for messages and help ("a number in [0, 1)").
    std::string allowed() const;
};

struct Method {
    std::string name;
    std::string summary;
    std::vector<Setting> settings;
    bool decodesMap = false;  // fills InferenceResult::map (and max-marginals)
    // From canonical settings (every key present and checked).
    std::unique_ptr<InferenceAlgorithm> (*create)(const CompiledGraph& graph, const InferenceSettings& settings);
};

const std::vector<Method>& methods();
const Method* find(const std::string& name);  // nullptr when unknown

// Checks the settings against the method's keys and values and returns
// them in canonical form: every key in the table's order, defaults filled
// in, aliases and numbers spelt canonically. Throws FWError naming the
// method, key and problem; the message lists what is allowed.
InferenceSettings canonical(const InferenceSettings& settings);
InferenceSettings canonical(const std::string& text);  // parse + canonical

std::unique_ptr<InferenceAlgorithm> create(const InferenceSettings& settings, const CompiledGraph& graph);

/// @name Conversions for the BP methods (bp, maxprod)
/// @{
// Canonical settings -> options (schedule, tolerance, ...; maxProduct from the method).
BPOptions bpOptions(const InferenceSettings& settings);
// Options -> canonical settings of "maxprod" or "bp".
InferenceSettings fromBpOptions(const BPOptions& options);
/// @}

// The junction tree's limit in table entries (exact, exact-map; 0 = default).
double maxExactEntries(const InferenceSettings& settings);

}  // namespace InferenceRegistry
