#pragma once

// Helpers for the fgcontrol-cli tests: run a command in-process and parse
// what `infer` prints and what the libDAI reference TSVs hold.
#include "cli/CliCommands.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QString>
#include <QStringList>

#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace CliTest {

inline std::string dataDir() { return FGC_TEST_DATA; }

struct CliResult {
    int rc = -1;
    std::string out, err;
};

inline CliResult cli(const QStringList& args) {
    std::ostringstream out, err;
    CliResult r;
    r.rc = Cli::run(QStringList{QStringLiteral("fgcontrol-cli")} + args, out, err);
    r.out = out.str();
    r.err = err.str();
    return r;
}

inline QString q(const std::string& s) { return QString::fromStdString(s); }

inline std::vector<std::string> split(const std::string& s, char sep) {
    std::vector<std::string> parts;
    std::string cur;
    for (char c : s) {
        if (c == sep) {
            parts.push_back(cur);
            cur.clear();
        } else {
            cur += c;
        }
    }
    parts.push_back(cur);
    return parts;
}

inline std::vector<std::string> lines(const std::string& s) {
    std::vector<std::string> l = split(s, '\n');
    if (!l.empty() && l.back().empty()) l.pop_back();
    return l;
}

inline std::vector<double> numbers(const std::string& s, char sep) {
    std::vector<double> v;
    for (const std::string& p : split(s, sep)) {
        if (p.empty()) continue;
        v.push_back(std::strtod(p.c_str(), nullptr));
    }
    return v;
}

// What `infer` printed. `ok` is false when the layout is not the documented one.
struct InferOutput {
    bool ok = false;
    std::string problem;
    double logZ = 0.0;
    std::vector<std::string> labels;
    std::vector<std::vector<double>> marginals;
    std::map<std::string, std::vector<double>> byLabel;
    bool hasMap = false;
    std::vector<int> map;
    bool converged = false;
    int iterations = -1;
};

inline InferOutput parseInfer(const std::string& text) {
    InferOutput o;
    const std::vector<std::string> l = lines(text);
    if (l.size() < 2) {
        o.problem = "fewer than 2 lines";
        return o;
    }
    std::vector<std::string> f = split(l.front(), '\t');
    if (f.size() != 2 || f[0] != "logZ") {
        o.problem = "first line is not logZ<TAB>V: " + l.front();
        return o;
    }
    o.logZ = std::strtod(f[1].c_str(), nullptr);
    f = split(l.back(), '\t');
    if (f.size() != 3 || f[0] != "converged" || (f[1] != "yes" && f[1] != "no")) {
        o.problem = "last line is not converged<TAB>yes|no<TAB>N: " + l.back();
        return o;
    }
    o.converged = f[1] == "yes";
    o.iterations = std::atoi(f[2].c_str());
    for (std::size_t i = 1; i + 1 < l.size(); ++i) {
        f = split(l[i], '\t');
        if (f.size() != 2) {
            o.problem = "line " + std::to_string(i + 1) + " is not LABEL<TAB>VALUES: " + l[i];
            return o;
        }
        if (f[0] == "map") {
            if (i + 2 != l.size()) {
                o.problem = "map is not the line before the last";
                return o;
            }
            o.hasMap = true;
            for (const std::string& s : split(f[1], ' ')) o.map.push_back(std::atoi(s.c_str()));
            continue;
        }
        o.labels.push_back(f[0]);
        o.marginals.push_back(numbers(f[1], ' '));
        o.byLabel[f[0]] = o.marginals.back();
    }
    o.ok = true;
    return o;
}

// A reference TSV (layout: tests/data/libdai/README.md).
struct Reference {
    bool exists = false;
    std::map<std::string, std::string> meta;
    bool hasLogZ = false;
    double logZ = 0.0;
    bool hasLogScore = false;
    double logScore = 0.0;
    std::vector<std::string> labels;
    std::map<std::string, std::vector<double>> marginals;
};

inline Reference readReference(const std::string& path) {
    Reference r;
    std::ifstream in(path);
    if (!in) return r;
    r.exists = true;
    std::string line;
    while (std::getline(in, line)) {
        const std::vector<std::string> f = split(line, '\t');
        if (f.size() >= 2 && f[0].size() > 2 && f[0].compare(0, 2, "# ") == 0) {
            r.meta[f[0].substr(2)] = f[1];
        } else if (f[0] == "logZ" && f.size() == 2 && f[1] != "NA") {
            r.hasLogZ = true;
            r.logZ = std::strtod(f[1].c_str(), nullptr);
        } else if (f[0] == "logScore" && f.size() == 2) {
            r.hasLogScore = true;
            r.logScore = std::strtod(f[1].c_str(), nullptr);
        } else if (f[0] == "var" && f.size() == 3) {
            r.labels.push_back(f[1]);
            r.marginals[f[1]] = numbers(f[2], ',');
        }
    }
    return r;
}

inline std::string readAll(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// A setup XML with its dataRevision attribute's value blanked: every save
// draws a new revision, everything else is deterministic.
inline std::string withoutSaveRevision(std::string xml) {
    const std::string key = "dataRevision=\"";
    const std::size_t at = xml.find(key);
    if (at == std::string::npos) return xml;
    const std::size_t end = xml.find('"', at + key.size());
    return xml.erase(at + key.size(), end - at - key.size());
}

// The same for a .data file (format version 2: the revision string follows
// the setup id in the header).
inline std::string dataWithoutSaveRevision(std::string data) {
    auto u32 = [&](std::size_t at) {
        return static_cast<std::size_t>(static_cast<unsigned char>(data[at])) |
               static_cast<std::size_t>(static_cast<unsigned char>(data[at + 1])) << 8 |
               static_cast<std::size_t>(static_cast<unsigned char>(data[at + 2])) << 16 |
               static_cast<std::size_t>(static_cast<unsigned char>(data[at + 3])) << 24;
    };
    if (data.size() < 16) return data;
    const std::size_t revisionAt = 16 + u32(12);
    if (data.size() < revisionAt + 4) return data;
    return data.erase(revisionAt, 4 + u32(revisionAt));
}

inline void writeAll(const std::string& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary);
    out << text;
}

// The shipped example NAME.xml and its .data copied into `dir` (tests never
// write into examples/); returns the copy's XML path.
inline std::string copyExample(const QString& dir, const std::string& name) {
    for (const char* suffix : {".xml", ".data"}) {
        const QString from = QStringLiteral(FGC_EXAMPLES "/") + q(name) + QLatin1String(suffix);
        const QString to = QDir(dir).filePath(q(name) + QLatin1String(suffix));
        if (QFileInfo::exists(from) && !QFile::copy(from, to)) return std::string();
    }
    return QDir(dir).filePath(q(name) + QStringLiteral(".xml")).toStdString();
}

}  // namespace CliTest
