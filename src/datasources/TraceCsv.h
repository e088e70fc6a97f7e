#pragma once

#include <QByteArray>
#include <QString>
#include <QStringList>

#include <string>
#include <vector>

class DataModel;

// A DataModel's recorded trace as CSV (docs/file-formats.md, "Trace CSV"):
// a header line naming the quantities, then one line per data step with one
// number per quantity, in the model's units. The one reader and writer of
// the format: the CLI (import-csv, export-csv) and the editor (File menu)
// both use it.
//
// Reading is strict and all-or-nothing: the whole file is checked against
// the model before anything changes, and every problem is one FWError
// naming the file, the line and the column (1-based, in characters).
namespace TraceCsv {

// A whole trace: its column names and its rows, row after row.
struct Trace {
    QStringList quantities;
    std::vector<double> values;
    int steps() const { return quantities.isEmpty() ? 0 : static_cast<int>(values.size()) / quantities.size(); }
};

// A trace read from a file, ready to be installed in the model it was read for.
struct Imported {
    Trace trace;
    int clamped = 0;           // values moved into a variable's range (only when clamping was asked for)
    std::string firstClamped;  // "line 4, column 9 ('speed'): 700 -> 600"
    // "clamped N value(s) into their variables' ranges (the first: ...)", or "" when none were.
    std::string clampWarning() const;
};

// The model's quantities and recorded trace.
Trace current(const DataModel& model);

// The CSV text of the model's trace: the header, then every step, numbers
// with 17 significant digits (so that reading them back gives the same doubles).
QByteArray format(const DataModel& model);
// Writes format(model) to `path` atomically; throws FWError naming the file.
void write(const DataModel& model, const QString& path);

// Checks `text` (the contents of `fileName`) against `model` and returns
// its trace in the model's column order. The header must name every
// quantity of the model exactly once (any order) and nothing else; a
// RecordedDataModel instead takes the header's names as its quantities, as
// long as every one of its variables finds its quantity there. Every row
// must have one finite number per column. A value outside the range of a
// non-circular DataVariable observing its column is refused, or, with
// `clamp`, moved to the nearest edge of the range and counted. Throws
// FWError with the file, line and column.
Imported parse(const QByteArray& text, const std::string& fileName, const DataModel& model, bool clamp);
// parse() of the file's contents.
Imported read(const QString& path, const DataModel& model, bool clamp);

// Replaces the model's trace (and a RecordedDataModel's quantities) by
// `trace`. Throws FWError if the model refuses it; the model is then as it was.
void install(DataModel& model, const Trace& trace);

}  // namespace TraceCsv
