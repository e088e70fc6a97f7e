#include "factorgraph/engine/InferenceSettings.h"

#include "framework/FWError.h"

#include <algorithm>
#include <cctype>
#include <charconv>

namespace {

std::string trimmed(const std::string& s) {
    std::size_t b = 0, e = s.size();
    while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
    while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
    return s.substr(b, e - b);
}

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return s;
}

}  // namespace

InferenceSettings InferenceSettings::parse(const std::string& text) {
    auto fail = [&text](const std::string& problem) -> void {
        throw FWError("inference settings '" + text + "': " + problem);
    };
    InferenceSettings s;
    const std::size_t open = text.find('[');
    s.method_ = lower(trimmed(text.substr(0, open)));
    if (s.method_.empty()) fail("no method name (e.g. bp, maxprod, exact, exact-map)");
    if (s.method_.find_first_of("],=") != std::string::npos) fail("the method name ends at '['");
    if (open == std::string::npos) return s;
    const std::size_t close = text.rfind(']');
    if (close == std::string::npos || close < open) fail("no ']' after '['");
    if (!trimmed(text.substr(close + 1)).empty()) fail("text after ']'");
    const std::string body = text.substr(open + 1, close - open - 1);
    if (body.find_first_of("[]") != std::string::npos) fail("brackets inside the settings");
    if (trimmed(body).empty()) return s;
    std::size_t start = 0;
    for (;;) {
        const std::size_t comma = body.find(',', start);
        const std::string entry = body.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
        const std::size_t eq = entry.find('=');
        if (eq == std::string::npos) fail("'" + trimmed(entry) + "' is not key=value");
        const std::string key = lower(trimmed(entry.substr(0, eq)));
        if (key.empty()) fail("an entry without a key");
        if (s.find(key)) fail("'" + key + "' is given twice");
        s.values_.emplace_back(key, trimmed(entry.substr(eq + 1)));
        if (comma == std::string::npos) break;
        start = comma + 1;
    }
    return s;
}

std::string InferenceSettings::toString() const {
    std::string out = method_;
    if (values_.empty()) return out;
    out += '[';
    for (std::size_t i = 0; i < values_.size(); ++i) {
        if (i) out += ',';
        out += values_[i].first + '=' + values_[i].second;
    }
    out += ']';
    return out;
}

const std::string* InferenceSettings::find(const std::string& key) const {
    for (const auto& kv : values_)
        if (kv.first == key) return &kv.second;
    return nullptr;
}

void InferenceSettings::set(const std::string& key, const std::string& value) {
    for (auto& kv : values_)
        if (kv.first == key) {
            kv.second = value;
            return;
        }
    values_.emplace_back(key, value);
}

std::string InferenceSettings::formatNumber(double value) {
    // std::to_chars: the shortest round-trip form, independent of the
    // locale (the editor runs with the user's LC_NUMERIC).
    char buf[40];
    const auto r = std::to_chars(buf, buf + sizeof buf, value);
    return std::string(buf, r.ptr);
}

bool InferenceSettings::parseNumber(const std::string& text, double& value) {
    if (text.empty()) return false;
    const char* end = text.data() + text.size();
    const auto r = std::from_chars(text.data(), end, value);
    return r.ec == std::errc() && r.ptr == end;
}
