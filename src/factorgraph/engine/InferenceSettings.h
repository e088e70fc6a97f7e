#pragma once

#include <string>
#include <utility>
#include <vector>

// An inference method and its settings as one value with one textual form,
//   method[key=value,key=value,...]      e.g. bp[schedule=seq,tol=1e-09]
// the same in setup files, the editor's dialog, `fgcontrol-cli infer
// --method` and scripts. Names and keys are case-insensitive on input and
// lower-case on output; white space around names, keys and values is
// ignored. The text says nothing about which keys a method knows: that is
// the registry's (InferenceRegistry.h), which also fills in defaults.
class InferenceSettings {
public:
    InferenceSettings() = default;
    explicit InferenceSettings(std::string method) : method_(std::move(method)) {}

    // Throws FWError "inference settings 'TEXT': PROBLEM" for malformed text
    // (no method name, unbalanced brackets, an entry without '=', an empty
    // key, a key given twice, text after ']').
    static InferenceSettings parse(const std::string& text);
    std::string toString() const;

    const std::string& method() const { return method_; }
    void setMethod(std::string method) { method_ = std::move(method); }
    // In the order given.
    const std::vector<std::pair<std::string, std::string>>& values() const { return values_; }
    // nullptr when the key is not set.
    const std::string* find(const std::string& key) const;
    // Replaces the key's value, or appends the key.
    void set(const std::string& key, const std::string& value);

    // Numbers in their shortest text that reads back to the same double.
    static std::string formatNumber(double value);
    // The whole text as a number (C locale, as formatNumber writes it).
    static bool parseNumber(const std::string& text, double& value);

    bool operator==(const InferenceSettings& o) const { return method_ == o.method_ && values_ == o.values_; }
    bool operator!=(const InferenceSettings& o) const { return !(*this == o); }

private:
    std::string method_;
    std::vector<std::pair<std::string, std::string>> values_;
};
