#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <istream>
#include <string>
#include <string_view>

#include "framework/FWError.h"

// Internal helper shared by the .fg, .uai and .evid readers; not part of the
// io API. The readers load the whole input into memory first so that they
// know how much is left: a declared count can then be checked against what
// the rest of the file could possibly hold before anything is allocated.
namespace fgio_detail {

// describe(): 'token' for messages, at most 40 characters, control bytes
// escaped, and "end of file" for the empty token.
//
// parseInt64(): integer in decimal form, optionally with a '+'; false if the
// token is not an integer or does not fit.
//
// parseDouble(): decimal floating point ("1", "2.0", "1e0", ".5e1", "+3").
// Values too small to represent become 0, values too large give TooLarge.
// NaN / inf are returned as such and left to the caller to reject.
std::string describe(std::string_view token);
bool parseInt64(std::string_view token, std::int64_t& value);
enum class NumberParse { Ok, NotANumber, TooLarge };
NumberParse parseDouble(std::string_view token, double& value);

// What a reader expects next, for messages: "<where>: expected <what>".
// Built only when an error is reported (callers pass a lambda returning it).
struct Expect {
    std::string where;  // e.g. "factor 3 of 5"
    std::string what;   // e.g. "the cardinality of variable 7"
};

struct Token {
    std::string_view text;  // empty at end of input
    long line = 0;          // 1-based line of the token
};

class TextScanner {
public:
    TextScanner(std::string text, std::string fileName);

    // Next white-space separated token. Lines whose first non-blank
    // character is '#' are skipped wherever they are (libDAI only skips them
    // at the top; being lenient costs nothing). Returns an empty token at the
    // end of the input.
    Token next();

    // True if nothing but blanks (and a '\r') follows on the current line.
    bool restOfLineBlank() const;

    // Upper bound on the number of tokens that can still follow: k tokens need
    // at least 2k-1 bytes.
    std::size_t maxTokensLeft() const { return (text_.size() - pos_ + 1) / 2; }

    // Line at the current position (after the last token read).
    long line() const { return line_; }

    const std::string& fileName() const { return fileName_; }

    FWError error(long line, const std::string& problem) const { return FWError::inFile(fileName_, line, problem); }

    // Line of the last non-empty token returned by next().
    long lastLine() const { return lastLine_; }

    // Next token as an integer in [min, max]; `rule` says that range in
    // words. Throws naming the file, the line and what was expected.
    template <class ExpectFn>
    std::int64_t readInteger(ExpectFn&& expect, std::int64_t min, std::int64_t max, const char* rule) {
        const Token t = next();
        if (t.text.empty()) throw endOfFile(t, expect());
        std::int64_t v = 0;
        if (!parseInt64(t.text, v)) {
            const Expect e = expect();
            throw error(t.line, e.where + ": expected " + e.what + " (" + rule + "), found " + describe(t.text));
        }
        if (v < min || v > max) {
            const Expect e = expect();
            throw error(t.line, e.where + ": " + e.what + " is " + std::to_string(v) + ", expected " + rule);
        }
        return v;
    }

    // Next token as a table value: finite and >= 0 (-0 becomes 0).
    template <class ExpectFn>
    double readValue(ExpectFn&& expect) {
        const Token t = next();
        if (t.text.empty()) throw endOfFile(t, expect());
        double v = 0;
        const char* problem = nullptr;
        switch (parseDouble(t.text, v)) {
        case NumberParse::NotANumber: problem = "is not a number"; break;
        case NumberParse::TooLarge: problem = "is infinite"; break;
        case NumberParse::Ok:
            if (std::isnan(v)) problem = "is NaN";
            else if (std::isinf(v)) problem = "is infinite";
            else if (v < 0) problem = "is negative";
            break;
        }
        if (problem) {
            const Expect e = expect();
            throw error(t.line, e.where + ": " + e.what + " " + problem + " (found " + describe(t.text) +
                                    "), expected a finite number >= 0");
        }
        return v + 0.0;  // + 0.0 turns -0 into 0
    }

    // "declares <what> but the rest of the file can hold at most N numbers"
    // unless `count` more tokens can still follow.
    void needTokens(std::uint64_t count, const std::string& where, const std::string& what) const {
        if (count > maxTokensLeft())
            throw error(lastLine_, where + " declares " + what + " but the rest of the file can hold at most " +
                                       std::to_string(maxTokensLeft()) + " numbers");
    }

private:
    std::string text_;
    std::string fileName_;
    std::size_t pos_ = 0;
    long line_ = 1;
    long lastLine_ = 1;
    bool atLineStart_ = true;

    FWError endOfFile(const Token& t, const Expect& e) const {
        return error(t.line, "the file ends in " + e.where + ", expected " + e.what);
    }
};

// Reads the rest of the stream; throws FWError naming the file if it fails.
std::string readWholeStream(std::istream& in, const std::string& fileName);

// Formats like printf("%.17g") but independent of the C locale (a Qt
// application sets LC_NUMERIC from the environment, which could turn the
// decimal point into a comma).
std::string formatDouble(double value);

}  // namespace fgio_detail
