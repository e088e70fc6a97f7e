#include "datasources/TraceCsv.h"

#include "datasources/DataModel.h"
#include "datasources/DataVariable.h"
#include "framework/FWError.h"
#include "storage/AtomicFile.h"

#include <QFile>
#include <QRegularExpression>

#include <algorithm>
#include <cmath>
#include <limits>

namespace TraceCsv {

namespace {

std::string s(const QString& q) { return q.toStdString(); }

std::string number(double v) { return QByteArray::number(v, 'g', 17).toStdString(); }

[[noreturn]] void refuse(const std::string& file, long line, long column, const std::string& problem) {
    FWError::Location where;
    where.file = file;
    where.line = line;
    where.column = column;
    throw FWError(problem, where);
}

// One comma-separated field: its text without surrounding blanks and the
// 1-based column of its first character (of the comma's successor when blank).
struct Field {
    QByteArray text;
    long column;
};

std::vector<Field> splitFields(const QByteArray& line) {
    std::vector<Field> fields;
    int start = 0;
    for (;;) {
        int end = line.indexOf(',', start);
        if (end < 0) end = line.size();
        int first = start, last = end;
        while (first < last && (line[first] == ' ' || line[first] == '\t')) ++first;
        while (last > first && (line[last - 1] == ' ' || line[last - 1] == '\t')) --last;
        fields.push_back({line.mid(first, last - first), static_cast<long>(first) + 1});
        if (end == line.size()) break;
        start = end + 1;
    }
    return fields;
}

QString quoted(const QStringList& names) { return names.join(QStringLiteral(", ")); }

// The range a column's values must lie in: that of every non-circular
// variable observing it (their intersection), with the variable that sets
// each bound for the message.
struct Bounds {
    double lo = -std::numeric_limits<double>::infinity();
    double hi = std::numeric_limits<double>::infinity();
    const DataVariable* loBy = nullptr;
    const DataVariable* hiBy = nullptr;
};

}  // namespace

std::string Imported::clampWarning() const {
    if (clamped == 0) return std::string();
    return "clamped " + std::to_string(clamped) + " value(s) into their variables' ranges (the first: " + firstClamped +
           ")";
}

Trace current(const DataModel& model) {
    Trace t;
    t.quantities = model.quantities();
    t.values = model.trace();
    return t;
}

QByteArray format(const DataModel& model) {
    const QStringList names = model.quantities();
    QByteArray out = names.join(QLatin1Char(',')).toUtf8() + '\n';
    const int columns = names.size();
    for (int step = 0; step < model.recordedSteps(); ++step) {
        for (int c = 0; c < columns; ++c) {
            if (c) out += ',';
            out += QByteArray::number(model.recorded(step, c), 'g', 17);
        }
        out += '\n';
    }
    return out;
}

void write(const DataModel& model, const QString& path) {
    const QByteArray text = format(model);
    writeFileAtomically(s(path), std::string_view(text.constData(), static_cast<std::size_t>(text.size())));
}

Imported parse(const QByteArray& text, const std::string& fileName, const DataModel& model, bool clamp) {
    const auto* recorded = dynamic_cast<const RecordedDataModel*>(&model);
    QList<QByteArray> lines = text.split('\n');
    if (!lines.isEmpty() && lines.back().isEmpty()) lines.removeLast();  // the last line's newline
    for (QByteArray& line : lines)
        if (line.endsWith('\r')) line.chop(1);
    if (!lines.isEmpty() && lines.front().startsWith("\xEF\xBB\xBF")) lines.front().remove(0, 3);
    const QStringList modelNames = model.quantities();
    if (lines.isEmpty() || lines.front().trimmed().isEmpty())
        refuse(fileName, 1, -1,
               "no header line (expected the quantities of '" + s(model.name()) + "': " + s(quoted(modelNames)) + ")");

    // The header: which column of the file holds which quantity.
    const std::vector<Field> header = splitFields(lines.front());
    QStringList names;
    for (const Field& f : header) {
        const QString name = QString::fromUtf8(f.text);
        if (name.isEmpty()) refuse(fileName, 1, f.column, "empty column name");
        if (names.contains(name)) refuse(fileName, 1, f.column, "column '" + s(name) + "' appears twice");
        if (!recorded && !modelNames.contains(name))
            refuse(fileName, 1, f.column,
                   "unknown column '" + s(name) + "' (the model '" + s(model.name()) +
                       "' has: " + s(quoted(modelNames)) + ")");
        names << name;
    }
    Imported imported;
    if (recorded) {
        for (const DataVariable* v : model.variables())
            if (!names.contains(v->quantity()))
                refuse(fileName, 1, -1,
                       "no column '" + s(v->quantity()) + "', which data variable '" + s(v->name()) + "' of '" +
                           s(model.name()) + "' observes");
        imported.trace.quantities = names;
    } else {
        for (const QString& q : modelNames)
            if (!names.contains(q))
                refuse(fileName, 1, -1,
                       "no column '" + s(q) + "' (the model '" + s(model.name()) + "' needs: " + s(quoted(modelNames)) +
                           ")");
        imported.trace.quantities = modelNames;
    }
    const QStringList& target = imported.trace.quantities;
    std::vector<int> slotOf(header.size());  // file column -> trace column
    for (std::size_t c = 0; c < header.size(); ++c) slotOf[c] = target.indexOf(names[static_cast<int>(c)]);

    std::vector<Bounds> bounds(static_cast<std::size_t>(target.size()));
    for (const DataVariable* v : model.variables()) {
        const int slot = target.indexOf(v->quantity());
        if (slot < 0 || v->circular()) continue;
        Bounds& b = bounds[static_cast<std::size_t>(slot)];
        if (v->minimum() > b.lo) b.lo = v->minimum(), b.loBy = v;
        if (v->maximum() < b.hi) b.hi = v->maximum(), b.hiBy = v;
    }

    std::vector<double>& values = imported.trace.values;
    values.reserve(static_cast<std::size_t>(lines.size() - 1) * header.size());
    std::vector<double> row(header.size());
    for (int i = 1; i < lines.size(); ++i) {
        const long lineNumber = i + 1;
        const std::vector<Field> fields = splitFields(lines[i]);
        if (fields.size() != header.size()) {
            const long column =
                fields.size() > header.size() ? fields[header.size()].column : static_cast<long>(lines[i].size()) + 1;
            refuse(fileName, lineNumber, column,
                   std::to_string(fields.size()) + " field(s), expected " + std::to_string(header.size()) +
                       " (one per column of the header)");
        }
        for (std::size_t c = 0; c < fields.size(); ++c) {
            const Field& f = fields[c];
            const std::string columnName = s(names[static_cast<int>(c)]);
            if (f.text.isEmpty()) refuse(fileName, lineNumber, f.column, "empty field (column '" + columnName + "')");
            bool ok = false;
            double x = f.text.toDouble(&ok);  // the C locale, whatever the user's
            if (!ok || !std::isfinite(x)) {
                // NaN, infinity and numbers too large for a double.
                static const QRegularExpression decimal(
                    QStringLiteral("^[+-]?(\\d+\\.?\\d*|\\.\\d+)([eE][+-]?\\d+)?$"));
                const QByteArray lower = f.text.toLower();
                const bool special = lower.contains("nan") || lower.contains("inf") ||
                                     decimal.match(QString::fromLatin1(f.text)).hasMatch();
                refuse(fileName, lineNumber, f.column,
                       "'" + f.text.toStdString() + "' is not " + (special || ok ? "a finite number" : "a number") +
                           " (column '" + columnName + "')");
            }
            const Bounds& b = bounds[static_cast<std::size_t>(slotOf[c])];
            if (x < b.lo || x > b.hi) {
                const DataVariable* by = x < b.lo ? b.loBy : b.hiBy;
                if (!clamp)
                    refuse(fileName, lineNumber, f.column,
                           columnName + " = " + f.text.toStdString() + " lies outside the range [" +
                               number(by->minimum()) + ", " + number(by->maximum()) + "] of data variable '" +
                               s(by->name()) + "' (clamping was not asked for)");
                const double edge = x < b.lo ? b.lo : b.hi;
                if (imported.clamped == 0)
                    imported.firstClamped = "line " + std::to_string(lineNumber) + ", column " +
                                            std::to_string(f.column) + ", " + columnName + " = " +
                                            f.text.toStdString() + " -> " + number(edge);
                ++imported.clamped;
                x = edge;
            }
            row[static_cast<std::size_t>(slotOf[c])] = x;
        }
        values.insert(values.end(), row.begin(), row.end());
    }
    return imported;
}

Imported read(const QString& path, const DataModel& model, bool clamp) {
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        throw FWError::inFile(s(path), -1, "cannot open the file for reading: " + s(file.errorString()));
    const QByteArray text = file.readAll();
    if (file.error() != QFileDevice::NoError)
        throw FWError::inFile(s(path), -1, "cannot read the file: " + s(file.errorString()));
    return parse(text, s(path), model, clamp);
}

namespace {
void replace(DataModel& model, const Trace& trace) {
    auto* recorded = dynamic_cast<RecordedDataModel*>(&model);
    if (!recorded && trace.quantities != model.quantities())
        throw FWError("the trace's columns (" + s(quoted(trace.quantities)) + ") are not the model's (" +
                          s(quoted(model.quantities())) + ")",
                      model.errorLocation("trace"));
    model.clearTrace();
    if (recorded && trace.quantities != recorded->quantities()) recorded->setQuantities(trace.quantities);
    const std::size_t columns = static_cast<std::size_t>(trace.quantities.size());
    std::vector<double> row(columns);
    for (std::size_t at = 0; columns > 0 && at + columns <= trace.values.size(); at += columns) {
        std::copy(trace.values.begin() + static_cast<std::ptrdiff_t>(at),
                  trace.values.begin() + static_cast<std::ptrdiff_t>(at + columns), row.begin());
        model.appendDataPoint(row);
    }
}
}  // namespace

void install(DataModel& model, const Trace& trace) {
    const Trace before = current(model);
    try {
        replace(model, trace);
    } catch (...) {
        replace(model, before);
        throw;
    }
    model.contentsChanged();
}

}  // namespace TraceCsv
