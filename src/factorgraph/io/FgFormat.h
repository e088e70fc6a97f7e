#pragma once

#include <cstdint>
#include <iosfwd>
#include <string>

#include "factorgraph/engine/DiscreteModel.h"
#include "framework/FWError.h"  // thrown by everything here
#include "framework/FWMemoryLimits.h"

// libDAI's factor-graph file format (.fg), see docs/file-formats.md
// ("Interchange formats").
//
// Reading: variables are ordered by ascending numeric label (the order in
// which `infer` prints them); factors keep the file order and each factor's
// variables keep the file order (first fastest), so a table is copied as it
// is. Labels become their canonical decimal string ("007" -> "7").
// Every problem is an FWError naming the file and the line.

// Size limits checked before anything is allocated (docs/file-formats.md,
// "Limits"): by default what one file may ask for, FWMemoryLimits::
// maxEntriesPerFile() (2^27 entries, less on a small machine); the fuzzers
// use smaller ones.
struct ReadLimits {
    std::int64_t maxFactorEntries = FWMemoryLimits::maxEntriesPerFile();  // one table
    std::int64_t maxTotalEntries = FWMemoryLimits::maxEntriesPerFile();   // all tables and variable states together
    std::int64_t maxVariableStates = std::int64_t(1) << 20;                // one variable, as in a setup's VariableNode
};

DiscreteModel readFg(std::istream& in, const std::string& fileName, const ReadLimits& limits = {});
DiscreteModel readFgFile(const std::string& path, const ReadLimits& limits = {});

struct FgWriteOptions {
    // false: every entry is written, so the file shows the whole table;
    // true: zeros are left out (libDAI's habit; unlisted entries are 0).
    bool onlyNonZeros = false;
    // Written as '#' lines at the very top, the only place libDAI skips them.
    std::string comment;
};

// True if every label is a canonical non-negative decimal integer (fits in
// int64) and no two are the same, i.e. writeFg can keep the labels.
bool fgLabelsUsable(const DiscreteModel& model);

// Writes `model` (validated first) with full precision (17 significant
// digits) and each factor's variables in its axis order. If fgLabelsUsable()
// is false, every variable is written under its index in model.variables
// instead of its label. Not representable in .fg and therefore lost:
// variables that no factor uses, and the factors' cpd flag.
// Throws FWError if the stream fails.
void writeFg(std::ostream& out, const DiscreteModel& model, const FgWriteOptions& options = {});
void writeFgFile(const std::string& path, const DiscreteModel& model, const FgWriteOptions& options = {});

// Exact comparison (labels, state counts, factor variables, tables, cpd
// flags) for round-trip checks. On a difference, `difference` (if given)
// says where.
bool sameModel(const DiscreteModel& a, const DiscreteModel& b, std::string* difference = nullptr);
