#include "datasources/DataModel.h"

#include "datasources/DataVariable.h"
#include "framework/FWError.h"
#include "framework/FWParameterSynchronizationInterface.h"
#include "framework/FWSerializableFactory.h"

#include <algorithm>
#include <cmath>

REGISTER_ABSTRACT_SERIALIZABLE(DataModel, FWConnectorClass)
REGISTER_SERIALIZABLE(RecordedDataModel, DataModel)

DataModel::DataModel(const QString& name, FWSerializable* parent) : FWConnectorClass(name, parent) {}

void DataModel::serializeParameters(FWParameterSynchronizationInterface& archive) {
    FWConnectorClass::serializeParameters(archive);
    if (archive.openSection(QStringLiteral("DataModel")) == ARCHIVE_OK) {
        archive.synchronize(QStringLiteral("stepSeconds"), stepSeconds_, FWParameterOptions::range(1e-6, 3600));
        int steps = recordedSteps();
        archive.synchronize(QStringLiteral("recordedSteps"), steps, FWParameterOptions::readOnlyValue());
        archive.closeSection();
        // The XML states the trace's length; the .data file must match it.
        if (archive.isLoading() && steps != recordedSteps()) declaredSteps_ = steps;
    }
}

void DataModel::serializeData(FWParameterSynchronizationInterface& archive) {
    if (archive.openSection(QStringLiteral("DataModel")) == ARCHIVE_OK) {
        std::vector<double> t = trace_;
        const std::size_t expected =
            declaredSteps_ >= 0 ? static_cast<std::size_t>(declaredSteps_) * columnCount() : trace_.size();
        archive.synchronizeArray(QStringLiteral("trace"), t, expected);
        archive.closeSection();
        if (archive.isLoading()) {
            for (std::size_t i = 0; i < t.size(); ++i)
                if (!std::isfinite(t[i]))
                    throw FWError("recorded value at step " + std::to_string(i / columnCount()) + ", column " +
                                      std::to_string(i % columnCount()) + " is not a finite number",
                                  errorLocation("trace"));
            // declaredSteps_ stays: it now equals the trace's length, and a
            // restore of the earlier (empty) trace after a failed load must
            // leave the declaration as the XML made it.
            trace_ = std::move(t);
        }
    }
}

std::size_t DataModel::columnCount() const {
    return std::max<std::size_t>(1, static_cast<std::size_t>(quantities().size()));
}

int DataModel::columnOf(const QString& quantity) const { return quantities().indexOf(quantity); }

void DataModel::setStepSeconds(double seconds) {
    if (!(seconds > 0)) throw FWError("the data step must be positive", errorLocation("stepSeconds"));
    stepSeconds_ = seconds;
    contentsChanged();
}

DataVariable* DataModel::addVariable(const QString& name, const QString& quantity, int states, double minimum,
                                     double maximum, bool circular, int timeShift) {
    if (columnOf(quantity) < 0)
        throw FWError("has no quantity '" + quantity.toStdString() + "' (it has: " +
                          quantities().join(QStringLiteral(", ")).toStdString() + ")",
                      errorLocation());
    auto* v = new DataVariable(name, this);
    try {
        v->setQuantity(quantity);
        v->setStates(states);
        v->setRange(minimum, maximum);
        v->setCircular(circular);
        v->setTimeShift(timeShift);
    } catch (...) {
        delete v;
        throw;
    }
    return v;
}

std::vector<DataVariable*> DataModel::variables() const { return childrenOfType<DataVariable>(); }

DataVariable* DataModel::variable(const QString& name) const {
    for (DataVariable* v : variables())
        if (v->name() == name) return v;
    return nullptr;
}

int DataModel::maxTimeShift() const {
    int shift = 0;
    for (DataVariable* v : variables()) shift = std::max(shift, v->timeShift());
    return shift;
}

double DataModel::recorded(int step, int column) const {
    return trace_[static_cast<std::size_t>(step) * columnCount() + static_cast<std::size_t>(column)];
}

void DataModel::appendDataPoint(const std::vector<double>& values) {
    if (values.size() != columnCount())
        throw FWError("a data point needs " + std::to_string(columnCount()) + " values, got " +
                          std::to_string(values.size()),
                      errorLocation("trace"));
    for (std::size_t i = 0; i < values.size(); ++i)
        if (!std::isfinite(values[i]))
            throw FWError("value of '" + quantities().value(static_cast<int>(i)).toStdString() +
                              "' is not a finite number; the data point was not recorded",
                          errorLocation("trace"));
    trace_.insert(trace_.end(), values.begin(), values.end());
    declaredSteps_ = -1;
}

void DataModel::clearTrace() {
    trace_.clear();
    declaredSteps_ = -1;
    contentsChanged();
}

int DataModel::dataPointCount() const { return std::max(0, recordedSteps() - maxTimeShift()); }

void DataModel::selectDataPoint(int index) {
    if (index < 0 || index >= dataPointCount())
        throw FWError("data point " + std::to_string(index) + " is outside [0, " + std::to_string(dataPointCount()) +
                          ")",
                      errorLocation("trace"));
    // The quantities once per call, not twice per variable: training selects
    // every data point of the trace in every round.
    const QStringList names = quantities();
    const std::size_t columns = std::max<std::size_t>(1, static_cast<std::size_t>(names.size()));
    for (DataVariable* v : variables()) {
        const int column = names.indexOf(v->quantity());
        if (column < 0) {
            v->clearValue();
            continue;
        }
        const std::size_t step = static_cast<std::size_t>(index + v->timeShift());
        v->setValue(trace_[step * columns + static_cast<std::size_t>(column)]);
    }
}

void DataModel::setLiveValues(const std::vector<double>& values) {
    for (DataVariable* v : variables()) {
        const int column = columnOf(v->quantity());
        if (v->timeShift() != 0 || column < 0 || static_cast<std::size_t>(column) >= values.size())
            v->clearValue();
        else
            v->setValue(values[static_cast<std::size_t>(column)]);
    }
}

void DataModel::validate() const {
    // A variable's own parameters are valid by construction (its setters);
    // only its quantity depends on the model.
    for (DataVariable* v : variables()) {
        if (columnOf(v->quantity()) < 0)
            throw FWError("data variable '" + v->name().toStdString() + "' refers to quantity '" +
                              v->quantity().toStdString() + "', which this model does not have",
                          errorLocation());
    }
}

QStringList DataModel::outOfRangeReport(int maxLines) const {
    QStringList lines;
    for (DataVariable* v : variables()) {
        const int column = columnOf(v->quantity());
        if (column < 0 || v->circular()) continue;
        for (int step = 0; step < recordedSteps() && lines.size() < maxLines; ++step) {
            const double x = recorded(step, column);
            if (x < v->minimum() || x > v->maximum())
                lines << QStringLiteral("step %1: %2 = %3 outside [%4, %5]")
                             .arg(step)
                             .arg(v->quantity())
                             .arg(x)
                             .arg(v->minimum())
                             .arg(v->maximum());
        }
    }
    return lines;
}

void RecordedDataModel::serializeParameters(FWParameterSynchronizationInterface& archive) {
    DataModel::serializeParameters(archive);
    if (archive.openSection(QStringLiteral("RecordedDataModel")) == ARCHIVE_OK) {
        QStringList names = quantities_;
        archive.synchronize(QStringLiteral("quantities"), names);
        archive.closeSection();
        if (archive.isLoading() && names != quantities_) setQuantities(names);
    }
}

void RecordedDataModel::setQuantities(const QStringList& names) {
    if (recordedSteps() > 0) throw FWError("the quantities cannot change while a trace is recorded", errorLocation());
    if (names.isEmpty()) throw FWError("a data model needs at least one quantity", errorLocation("quantities"));
    quantities_ = names;
    contentsChanged();
}
