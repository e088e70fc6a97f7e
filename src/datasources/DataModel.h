#pragma once

#include "framework/FWConnectorClass.h"

#include <QStringList>

#include <vector>

class DataVariable;

// A data source that serves data points to factor graphs (Table 2.3): live
// (the current observation of a robot or simulation) or from a recorded
// trace. A data point holds one value per quantity (quantities()); the trace
// is a table of recorded data points, one row per data step, stored in the
// .data file and appendable while recording. The DataVariables (children,
// addVariable) turn a data point into evidence for VariableNodes.
class DataModel : public FWConnectorClass {
public:
    explicit DataModel(const QString& name = QString(), FWSerializable* parent = nullptr);

    void serializeParameters(FWParameterSynchronizationInterface& archive) override;
    void serializeData(FWParameterSynchronizationInterface& archive) override;

    // The names of the values a data point holds, in trace column order.
    virtual QStringList quantities() const = 0;
    int columnOf(const QString& quantity) const;  // -1 if unknown

    double stepSeconds() const { return stepSeconds_; }
    void setStepSeconds(double seconds);

    /// @name Variables
    /// @{
    // A new child variable; throws FWError (and adds nothing) for a quantity
    // this model does not have or a value the variable's setters refuse.
    DataVariable* addVariable(const QString& name, const QString& quantity, int states, double minimum,
                              double maximum, bool circular = false, int timeShift = 0);
    std::vector<DataVariable*> variables() const;
    DataVariable* variable(const QString& name) const;
    int maxTimeShift() const;
    /// @}

    /// @name The recorded trace
    /// @{
    int recordedSteps() const { return static_cast<int>(trace_.size() / columnCount()); }
    double recorded(int step, int column) const;
    // Appends one row (one value per quantity). Throws FWError for a wrong
    // length or a NaN / infinite value; the trace is then unchanged.
    void appendDataPoint(const std::vector<double>& values);
    void clearTrace();
    const std::vector<double>& trace() const { return trace_; }
    // Values per row of the trace (the number of quantities, at least 1).
    std::size_t columnCount() const;
    // Rows that can serve as training points: those whose time-shifted
    // values are recorded too.
    int dataPointCount() const;
    // Sets every variable's value from data point `index` (with its time
    // shift). Throws FWError for an index outside [0, dataPointCount()).
    void selectDataPoint(int index);
    // Sets the variables without time shift from a live observation (one
    // value per quantity) and clears the shifted ones.
    void setLiveValues(const std::vector<double>& values);
    /// @}

    // Checks the configuration: every variable's quantity exists (the
    // variables' own parameters are checked by their setters). Throws
    // FWError naming the object.
    void validate() const;
    // Data steps whose value of a non-circular variable lies outside its
    // range (these are clamped when encoded), as "step 12: speed = 130 > 100".
    QStringList outOfRangeReport(int maxLines = 10) const;

private:
    double stepSeconds_ = 0.05;
    std::vector<double> trace_;
    int declaredSteps_ = -1;  // the length the XML announced, until the trace changes
};

// A DataModel whose quantities are named by the user: for recorded or
// imported traces, and for tests.
class RecordedDataModel : public DataModel {
public:
    explicit RecordedDataModel(const QString& name = QString(), FWSerializable* parent = nullptr)
        : DataModel(name, parent) {}
    QString getType() const override { return QStringLiteral("RecordedDataModel"); }
    void serializeParameters(FWParameterSynchronizationInterface& archive) override;
    QStringList quantities() const override { return quantities_; }
    // Only while the trace is empty; throws FWError otherwise.
    void setQuantities(const QStringList& names);

private:
    QStringList quantities_{QStringLiteral("x")};
};
