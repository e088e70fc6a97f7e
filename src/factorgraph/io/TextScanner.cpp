#include "factorgraph/io/TextScanner.h"

#include <charconv>
#include <cmath>
#include <iterator>
#include <limits>
#include <sstream>
#include <system_error>

namespace fgio_detail {

namespace {

bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }
bool isSpace(char c) { return isBlank(c) || c == '\n'; }
bool isDigit(char c) { return c >= '0' && c <= '9'; }

}  // namespace

TextScanner::TextScanner(std::string text, std::string fileName)
    : text_(std::move(text)), fileName_(std::move(fileName)) {}

Token TextScanner::next() {
    while (pos_ < text_.size()) {
        const char c = text_[pos_];
        if (c == '\n') {
            ++line_;
            ++pos_;
            atLineStart_ = true;
        } else if (isBlank(c)) {
            ++pos_;
        } else if (c == '#' && atLineStart_) {
            while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
        } else {
            break;
        }
    }
    Token t;
    // At the end, name the last line that has text rather than the empty
    // "line" after a final newline.
    t.line = (pos_ == text_.size() && line_ > 1 && text_.back() == '\n') ? line_ - 1 : line_;
    const std::size_t start = pos_;
    while (pos_ < text_.size() && !isSpace(text_[pos_])) ++pos_;
    if (pos_ > start) {
        atLineStart_ = false;
        lastLine_ = line_;
    }
    t.text = std::string_view(text_).substr(start, pos_ - start);
    return t;
}

bool TextScanner::restOfLineBlank() const {
    for (std::size_t p = pos_; p < text_.size() && text_[p] != '\n'; ++p)
        if (!isBlank(text_[p])) return false;
    return true;
}

std::string readWholeStream(std::istream& in, const std::string& fileName) {
    std::ostringstream buffer;
    if (in.peek() != std::char_traits<char>::eof()) buffer << in.rdbuf();
    if (in.bad()) throw FWError::inFile(fileName, -1, "cannot read the file");
    return buffer.str();
}

std::string describe(std::string_view token) {
    if (token.empty()) return "end of file";
    static const char hex[] = "0123456789abcdef";
    std::string s = "'";
    const std::size_t shown = token.size() > 40 ? 40 : token.size();
    for (std::size_t i = 0; i < shown; ++i) {
        const auto c = static_cast<unsigned char>(token[i]);
        if (c < 0x20 || c >= 0x7f) {
            s += "\\x";
            s += hex[c >> 4];
            s += hex[c & 15];
        } else {
            s += static_cast<char>(c);
        }
    }
    if (shown < token.size()) s += "...";
    return s + "'";
}

bool parseInt64(std::string_view token, std::int64_t& value) {
    // from_chars rejects a leading '+', which istream >> (libDAI) accepts.
    if (!token.empty() && token[0] == '+') token.remove_prefix(1);
    if (token.empty()) return false;
    const char* end = token.data() + token.size();
    auto r = std::from_chars(token.data(), end, value);
    return r.ec == std::errc() && r.ptr == end;
}

NumberParse parseDouble(std::string_view token, double& value) {
    std::string_view body = token;
    if (!body.empty() && body[0] == '+') body.remove_prefix(1);
    // from_chars also accepts "inf"/"nan" and hex digits only in hex mode;
    // only decimal forms get here (plus inf/nan, rejected by the caller).
    if (body.empty() || body[0] == '+') return NumberParse::NotANumber;
    const char* end = body.data() + body.size();
    auto r = std::from_chars(body.data(), end, value, std::chars_format::general);
    if (r.ptr != end) return NumberParse::NotANumber;
    if (r.ec == std::errc()) return NumberParse::Ok;
    if (r.ec != std::errc::result_out_of_range) return NumberParse::NotANumber;

    // Out of range: decide between underflow (-> 0) and overflow from the
    // decimal magnitude, i.e. the position of the first non-zero digit plus
    // the exponent.
    std::size_t i = 0;
    const bool negative = body[0] == '-';
    if (negative) ++i;
    long long magnitude = 0;
    bool seenPoint = false, seenNonZero = false;
    long long digitsBeforePoint = 0, zerosAfterPoint = 0;
    for (; i < body.size() && (isDigit(body[i]) || body[i] == '.'); ++i) {
        if (body[i] == '.') {
            seenPoint = true;
        } else if (!seenNonZero && body[i] == '0') {
            if (seenPoint) ++zerosAfterPoint;
        } else {
            seenNonZero = true;
            if (!seenPoint) ++digitsBeforePoint;
        }
    }
    magnitude = seenNonZero && digitsBeforePoint > 0 ? digitsBeforePoint : -zerosAfterPoint;
    if (i < body.size() && (body[i] == 'e' || body[i] == 'E')) {
        std::string_view ex = body.substr(i + 1);
        bool exNegative = false;
        if (!ex.empty() && (ex[0] == '+' || ex[0] == '-')) {
            exNegative = ex[0] == '-';
            ex.remove_prefix(1);
        }
        long long e = 0;
        for (char c : ex) {
            if (!isDigit(c)) break;
            if (e < 1000000000LL) e = e * 10 + (c - '0');
        }
        magnitude += exNegative ? -e : e;
    }
    if (magnitude > 0) return NumberParse::TooLarge;
    value = negative ? -0.0 : 0.0;
    return NumberParse::Ok;
}

std::string formatDouble(double value) {
    char buffer[64];
    auto r = std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::general, 17);
    return std::string(buffer, r.ptr);
}

}  // namespace fgio_detail
