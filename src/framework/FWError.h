#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

// Where an error happened; every field is optional.
struct FWErrorLocation {
    std::string file;
    long line = -1;          // 1-based; -1 = unknown
    long column = -1;        // 1-based; -1 = unknown
    std::int64_t byteOffset = -1;
    std::int64_t objectId = -1;
    std::string objectType;
    std::string parameter;
};

// The one error type of FGControl. It says what went wrong and where: a file,
// a position in it (line/column for text, byte offset for binary), the object
// and the parameter concerned. Loaders throw it; the CLI prints what() and
// exits 2, the GUI shows it in a dialog. Deliberately Qt-free so that the
// inference engine can use it too.
class FWError : public std::runtime_error {
public:
    using Location = FWErrorLocation;

    explicit FWError(const std::string& problem, Location where = Location())
        : std::runtime_error(format(problem, where)), problem_(problem), where_(std::move(where)) {}

    const std::string& problem() const { return problem_; }
    const Location& where() const { return where_; }

    // Returns a copy whose location is completed with the fields of `outer`
    // that this error does not know yet (e.g. a reader knows the line, the
    // caller knows the file name).
    FWError within(const Location& outer) const {
        Location merged = where_;
        if (merged.file.empty()) merged.file = outer.file;
        if (merged.line < 0) merged.line = outer.line;
        if (merged.column < 0) merged.column = outer.column;
        if (merged.byteOffset < 0) merged.byteOffset = outer.byteOffset;
        if (merged.objectId < 0) merged.objectId = outer.objectId;
        if (merged.objectType.empty()) merged.objectType = outer.objectType;
        if (merged.parameter.empty()) merged.parameter = outer.parameter;
        return FWError(problem_, merged);
    }

    static FWError inFile(const std::string& file, long line, const std::string& problem) {
        Location l;
        l.file = file;
        l.line = line;
        return FWError(problem, l);
    }

    // Control characters copied from the input (a name with a newline, say)
    // are shown escaped, so that every message is exactly one line.
    static std::string oneLine(const std::string& text) {
        std::string out;
        out.reserve(text.size());
        for (const char c : text) {
            const auto u = static_cast<unsigned char>(c);
            if (c == '\n') {
                out += "\\n";
            } else if (c == '\r') {
                out += "\\r";
            } else if (c == '\t') {
                out += "\\t";
            } else if (u < 0x20 || u == 0x7f) {
                static const char hex[] = "0123456789abcdef";
                out += "\\x";
                out += hex[u >> 4];
                out += hex[u & 15];
            } else {
                out += c;
            }
        }
        return out;
    }

private:
    // "file:line:column: object 12 (FactorNode), parameter 'x': problem"
    static std::string format(const std::string& problem, const Location& w) {
        std::string s;
        if (!w.file.empty()) {
            s += w.file;
            if (w.line >= 0) {
                s += ":" + std::to_string(w.line);
                if (w.column >= 0) s += ":" + std::to_string(w.column);
            }
            if (w.byteOffset >= 0) s += " (byte " + std::to_string(w.byteOffset) + ")";
            s += ": ";
        } else if (w.line >= 0) {
            s += "line " + std::to_string(w.line) + ": ";
        } else if (w.byteOffset >= 0) {
            s += "byte " + std::to_string(w.byteOffset) + ": ";
        }
        if (w.objectId >= 0) {
            s += "object " + std::to_string(w.objectId);
            if (!w.objectType.empty()) s += " (" + w.objectType + ")";
            s += w.parameter.empty() ? ": " : ", ";
        } else if (!w.objectType.empty()) {
            s += w.objectType + (w.parameter.empty() ? ": " : ", ");
        }
        if (!w.parameter.empty()) s += "parameter '" + w.parameter + "': ";
        return oneLine(s + problem);
    }


    std::string problem_;
    Location where_;
};
