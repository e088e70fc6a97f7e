#include "datasources/DataVariable.h"

#include "datasources/DataModel.h"
#include "factorgraph/VariableNode.h"
#include "framework/FWError.h"
#include "framework/FWParameterCheck.h"
#include "framework/FWSerializableFactory.h"

#include <algorithm>
#include <cmath>

REGISTER_SERIALIZABLE(DataVariable, FWConnectorClass)

namespace {
constexpr double pi = 3.14159265358979323846;
}

DataVariable::DataVariable(const QString& name, FWSerializable* parent) : FWConnectorClass(name, parent) {}

void DataVariable::serializeParameters(FWParameterSynchronizationInterface& archive) {
    FWConnectorClass::serializeParameters(archive);
    if (archive.openSection(QStringLiteral("DataVariable")) == ARCHIVE_OK) {
        QString quantity = quantity_;
        int timeShift = timeShift_;
        double minimum = minimum_, maximum = maximum_;
        int states = states_;
        bool circular = circular_;
        Encoding encoding = encoding_;
        double decay = decay_;
        Decoder decoder = decoder_;
        archive.synchronize(QStringLiteral("quantity"), quantity);
        archive.synchronize(QStringLiteral("timeShift"), timeShift, FWParameterOptions::range(0, maximumTimeShift));
        archive.synchronize(QStringLiteral("minimum"), minimum);
        archive.synchronize(QStringLiteral("maximum"), maximum);
        archive.synchronize(QStringLiteral("states"), states, FWParameterOptions::range(1, maximumStates));
        archive.synchronize(QStringLiteral("circular"), circular);
        archive.synchronize(QStringLiteral("encoding"), encoding, {"singleState", "populationCode", "linear"});
        archive.synchronize(QStringLiteral("decay"), decay, FWParameterOptions::range(minimumDecay, maximumDecay));
        archive.synchronize(QStringLiteral("decoder"), decoder, {"maximum", "mean", "circularMean", "peakMean"});
        archive.closeSection();
        if (archive.isLoading()) {
            setQuantity(quantity);
            setTimeShift(timeShift);
            setRange(minimum, maximum);
            setStates(states);
            setCircular(circular);
            setEncoding(encoding);
            setDecay(decay);
            setDecoder(decoder);
        }
    }
}

DataModel* DataVariable::model() const { return dynamic_cast<DataModel*>(parent()); }

void DataVariable::setQuantity(const QString& quantity) {
    if (quantity == quantity_) return;
    quantity_ = quantity;
    contentsChanged();
}

void DataVariable::setTimeShift(int steps) {
    FWParameterCheck::inRange(*this, "timeShift", "the time shift", steps, 0, maximumTimeShift);
    if (steps == timeShift_) return;
    timeShift_ = steps;
    contentsChanged();
}

void DataVariable::setRange(double minimum, double maximum) {
    FWParameterCheck::finite(*this, "minimum", "the minimum", minimum);
    FWParameterCheck::finite(*this, "maximum", "the maximum", maximum);
    if (!(maximum > minimum))
        throw FWError("the range [" + FWParameterCheck::number(minimum) + ", " + FWParameterCheck::number(maximum) +
                          "] is empty (the maximum must be above the minimum)",
                      errorLocation("maximum"));
    if (!std::isfinite(maximum - minimum))
        throw FWError("the range [" + FWParameterCheck::number(minimum) + ", " + FWParameterCheck::number(maximum) +
                          "] is too wide",
                      errorLocation("maximum"));
    if (minimum == minimum_ && maximum == maximum_) return;
    minimum_ = minimum;
    maximum_ = maximum;
    contentsChanged();
}

void DataVariable::setStates(int states) {
    FWParameterCheck::inRange(*this, "states", "the number of states", states, 1, maximumStates);
    if (states == states_) return;
    states_ = states;
    contentsChanged();
}

void DataVariable::setCircular(bool circular) {
    if (circular == circular_) return;
    circular_ = circular;
    contentsChanged();
}

void DataVariable::setEncoding(Encoding encoding) {
    if (encoding == encoding_) return;
    encoding_ = encoding;
    contentsChanged();
}

void DataVariable::setDecay(double decay) {
    FWParameterCheck::inRange(*this, "decay", "the decay", decay, minimumDecay, maximumDecay);
    if (decay == decay_) return;
    decay_ = decay;
    contentsChanged();
}

void DataVariable::setDecoder(Decoder decoder) {
    if (decoder == decoder_) return;
    decoder_ = decoder;
    contentsChanged();
}

double DataVariable::distance(double a, double b) const {
    double d = std::abs(a - b);
    if (circular_) {
        const double period = maximum_ - minimum_;
        d = std::fmod(d, period);
        d = std::min(d, period - d);
    }
    return d;
}

int DataVariable::stateOf(double x) const {
    double position = (x - minimum_) / width();
    if (circular_) {
        position = std::fmod(position, static_cast<double>(states_));
        if (position < 0) position += states_;
    }
    const int s = static_cast<int>(std::floor(position));
    return std::clamp(s, 0, states_ - 1);
}

std::vector<double> DataVariable::encode(double x, Encoding encoding, double decay) const {
    std::vector<double> message(static_cast<std::size_t>(states_), 0.0);
    switch (encoding) {
    case Encoding::SingleState: message[static_cast<std::size_t>(stateOf(x))] = 1.0; break;
    case Encoding::PopulationCode:
        for (int i = 0; i < states_; ++i)
            message[static_cast<std::size_t>(i)] = std::exp(-decay * distance(x, centre(i)) / width());
        break;
    case Encoding::Linear: {
        // Fractional position in units of centres: centre i sits at i.
        double position = (x - minimum_) / width() - 0.5;
        if (circular_) {
            position = std::fmod(position, static_cast<double>(states_));
            if (position < 0) position += states_;
            const int lower = static_cast<int>(std::floor(position));
            const double t = position - lower;
            message[static_cast<std::size_t>(lower % states_)] += 1 - t;
            message[static_cast<std::size_t>((lower + 1) % states_)] += t;
        } else {
            position = std::clamp(position, 0.0, static_cast<double>(states_ - 1));
            const int lower = std::min(static_cast<int>(std::floor(position)), states_ - 1);
            const double t = position - lower;
            message[static_cast<std::size_t>(lower)] += 1 - t;
            if (lower + 1 < states_) message[static_cast<std::size_t>(lower + 1)] += t;
        }
        break;
    }
    }
    return message;
}

double DataVariable::decode(const std::vector<double>& message) const {
    if (static_cast<int>(message.size()) != states_) {
        FWError::Location where = errorLocation();
        throw FWError("cannot decode a message of " + std::to_string(message.size()) + " entries with " +
                          std::to_string(states_) + " states",
                      where);
    }
    double sum = 0;
    for (double p : message) sum += p;
    if (!(sum > 0)) return centre(states_ / 2);
    switch (decoder_) {
    case Decoder::Maximum:
        return centre(static_cast<int>(std::max_element(message.begin(), message.end()) - message.begin()));
    case Decoder::Mean: {
        double m = 0;
        for (int i = 0; i < states_; ++i) m += message[static_cast<std::size_t>(i)] * centre(i);
        return m / sum;
    }
    case Decoder::CircularMean: {
        const double period = maximum_ - minimum_;
        double c = 0, s = 0;
        for (int i = 0; i < states_; ++i) {
            const double angle = 2 * pi * (centre(i) - minimum_) / period;
            c += message[static_cast<std::size_t>(i)] * std::cos(angle);
            s += message[static_cast<std::size_t>(i)] * std::sin(angle);
        }
        if (c == 0 && s == 0) return centre(states_ / 2);
        double angle = std::atan2(s, c);
        if (angle < 0) angle += 2 * pi;
        return minimum_ + angle / (2 * pi) * period;
    }
    case Decoder::PeakMean: {
        const int peak = static_cast<int>(std::max_element(message.begin(), message.end()) - message.begin());
        // Offsets from the peak's centre, so that a circular variable's
        // neighbours across the wrap count as neighbours.
        double weight = 0, offset = 0;
        for (int step = -1; step <= 1; ++step) {
            int i = peak + step;
            if (circular_) i = (i + states_) % states_;
            else if (i < 0 || i >= states_) continue;
            const double p = message[static_cast<std::size_t>(i)];
            weight += p;
            offset += p * step * width();
        }
        double value = centre(peak) + offset / weight;
        if (circular_) {
            const double period = maximum_ - minimum_;
            value = minimum_ + std::fmod(value - minimum_ + period, period);
        }
        return value;
    }
    }
    return centre(0);
}

void DataVariable::setValue(double v) {
    value_ = v;
    hasValue_ = std::isfinite(v);
}

void DataVariable::clearValue() { hasValue_ = false; }

std::vector<double> DataVariable::evidenceFor(const VariableNode& variable) const {
    if (!hasValue_) return {};
    if (variable.states() != states_) {
        FWError::Location where = errorLocation("states");
        throw FWError("'" + name().toStdString() + "' encodes " + std::to_string(states_) + " states, but variable '" +
                          variable.name().toStdString() + "' has " + std::to_string(variable.states()),
                      where);
    }
    return encode(value_);
}
