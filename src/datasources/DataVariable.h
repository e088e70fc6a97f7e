#pragma once

#include "factorgraph/EvidenceSource.h"
#include "framework/FWConnectorClass.h"

#include <vector>

class DataModel;

// One observed quantity of a DataModel (Table 2.3), and the bridge between a
// continuous value and the discrete states of a VariableNode (§3.2.3, §3.2.7).
//
// The range [minimum, maximum] is split into `states` equal intervals; state
// i has its centre at minimum + (i + 0.5) * width. A circular variable
// (an angle) wraps: distances are taken around the circle.
//
// Encodings (value -> message):
//  - SingleState: 1 at the state whose centre is nearest, 0 elsewhere (§3.2.3);
//  - PopulationCode: exp(-decay * d_i / width), d_i the distance to centre i
//    (an exponential-decay population code, §3.2.7);
//  - Linear: weights 1 - t and t on the two nearest centres (t the fractional
//    position between them).
// Decoders (message -> value): Maximum (centre of the largest entry), Mean
// (probability-weighted centre) and CircularMean (the angle of the
// probability-weighted sum of unit vectors, Fig. 3.3 d).
//
// The value is the model's quantity `quantity`, `timeShift` data steps in
// the future (A+1 is the angle timeShift steps later, §3.2.4).
class DataVariable : public FWConnectorClass, public EvidenceSource {
public:
    enum class Encoding { SingleState, PopulationCode, Linear };
    enum class Decoder { Maximum, Mean, CircularMean };

    explicit DataVariable(const QString& name = QString(), FWSerializable* parent = nullptr);

    QString getType() const override { return QStringLiteral("DataVariable"); }
    void serializeParameters(FWParameterSynchronizationInterface& archive) override;

    DataModel* model() const;

    /// @name Configuration
    /// @{
    QString quantity;
    int timeShift = 0;
    double minimum = 0;
    double maximum = 1;
    int states = 10;
    bool circular = false;
    Encoding encoding = Encoding::SingleState;
    double decay = 1.0;
    Decoder decoder = Decoder::Mean;
    /// @}

    // Throws FWError naming the object when the range is empty, states < 1,
    // or decay <= 0.
    void validate() const;

    double width() const { return (maximum - minimum) / states; }
    double centre(int state) const { return minimum + (state + 0.5) * width(); }
    // The state whose interval holds x (clamped, or wrapped when circular).
    int stateOf(double x) const;
    std::vector<double> encode(double x) const;
    double decode(const std::vector<double>& message) const;

    /// @name The current value (set by the DataModel)
    /// @{
    bool hasValue() const { return hasValue_; }
    double value() const { return value_; }
    void setValue(double v);
    void clearValue();
    /// @}

    // EvidenceSource: encode(value()) when there is a value; checks that the
    // node has `states` states.
    std::vector<double> evidenceFor(const VariableNode& variable) const override;

private:
    double distance(double a, double b) const;

    double value_ = 0;
    bool hasValue_ = false;
};
