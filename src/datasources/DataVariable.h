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
// (probability-weighted centre), CircularMean (the angle of the
// probability-weighted sum of unit vectors, Fig. 3.3 d) and PeakMean (the
// weighted centre of the largest entry and its two neighbours: finer than
// Maximum, and unlike Mean it does not average two separate modes).
//
// The value is the model's quantity `quantity`, `timeShift` data steps in
// the future (A+1 is the angle timeShift steps later, §3.2.4).
class DataVariable : public FWConnectorClass, public EvidenceSource {
public:
    enum class Encoding { SingleState, PopulationCode, Linear };
    enum class Decoder { Maximum, Mean, CircularMean, PeakMean };

    explicit DataVariable(const QString& name = QString(), FWSerializable* parent = nullptr);

    QString getType() const override { return QStringLiteral("DataVariable"); }
    void serializeParameters(FWParameterSynchronizationInterface& archive) override;

    DataModel* model() const;

    /// @name Configuration
    /// Each setter throws FWError naming this object and the parameter for a
    /// value it cannot take, and the variable stays as it was. So the range
    /// is always finite and non-empty and there is at least one state:
    /// width() is always a positive number.
    /// @{
    // The name of the model's quantity this variable observes (the model
    // checks that it has it: DataModel::validate).
    const QString& quantity() const { return quantity_; }
    void setQuantity(const QString& quantity);
    // Data steps into the future, in [0, maximumTimeShift].
    int timeShift() const { return timeShift_; }
    void setTimeShift(int steps);
    double minimum() const { return minimum_; }
    double maximum() const { return maximum_; }
    // Both finite, minimum < maximum, and maximum - minimum finite.
    void setRange(double minimum, double maximum);
    // In [1, maximumStates].
    int states() const { return states_; }
    void setStates(int states);
    bool circular() const { return circular_; }
    void setCircular(bool circular);
    Encoding encoding() const { return encoding_; }
    void setEncoding(Encoding encoding);
    // The population code's decay, in [minimumDecay, maximumDecay].
    double decay() const { return decay_; }
    void setDecay(double decay);
    Decoder decoder() const { return decoder_; }
    void setDecoder(Decoder decoder);
    /// @}

    static constexpr int maximumStates = 1 << 16;
    static constexpr int maximumTimeShift = 1000;
    static constexpr double minimumDecay = 1e-9;
    static constexpr double maximumDecay = 1e9;

    double width() const { return (maximum_ - minimum_) / states_; }
    double centre(int state) const { return minimum_ + (state + 0.5) * width(); }
    // The state whose interval holds x (clamped, or wrapped when circular).
    int stateOf(double x) const;
    std::vector<double> encode(double x) const { return encode(x, encoding_, decay_); }
    // x in another encoding than the variable's own (a controller feeding a
    // population code to a variable trained on single states, §3.7.3).
    std::vector<double> encode(double x, Encoding encoding, double decay) const;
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

    QString quantity_;
    int timeShift_ = 0;
    double minimum_ = 0;
    double maximum_ = 1;
    int states_ = 10;
    bool circular_ = false;
    Encoding encoding_ = Encoding::SingleState;
    double decay_ = 1.0;
    Decoder decoder_ = Decoder::Mean;
    double value_ = 0;
    bool hasValue_ = false;
};
