#include "datasources/DataVariable.h"

#include "datasources/DataModel.h"
#include "factorgraph/VariableNode.h"
#include "framework/FWError.h"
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
        archive.synchronize(QStringLiteral("quantity"), quantity);
        archive.synchronize(QStringLiteral("timeShift"), timeShift, FWParameterOptions::range(0, 1000));
        archive.synchronize(QStringLiteral("minimum"), minimum);
        archive.synchronize(QStringLiteral("maximum"), maximum);
        archive.synchronize(QStringLiteral("states"), states, FWParameterOptions::range(1, 1 << 16));
        archive.synchronize(QStringLiteral("circular"), circular);
        archive.synchronize(QStringLiteral("encoding"), encoding, {"singleState", "populationCode", "linear"});
        archive.synchronize(QStringLiteral("decay"), decay, FWParameterOptions::range(1e-9, 1e9));
        archive.synchronize(QStringLiteral("decoder"), decoder, {"maximum", "mean", "circularMean"});
        archive.closeSection();
    }
}

DataModel* DataVariable::model() const { return dynamic_cast<DataModel*>(parent()); }

void DataVariable::validate() const {
    FWError::Location where = errorLocation();
    if (!(maximum > minimum) || !std::isfinite(minimum) || !std::isfinite(maximum)) {
        where.parameter = "maximum";
        throw FWError("the range [" + std::to_string(minimum) + ", " + std::to_string(maximum) + "] is empty", where);
    }
    if (states < 1) {
        where.parameter = "states";
        throw FWError("needs at least one state", where);
    }
    if (!(decay > 0)) {
        where.parameter = "decay";
        throw FWError("decay must be positive", where);
    }
}

double DataVariable::distance(double a, double b) const {
    double d = std::abs(a - b);
    if (circular) {
        const double period = maximum - minimum;
        d = std::fmod(d, period);
        d = std::min(d, period - d);
    }
    return d;
}

int DataVariable::stateOf(double x) const {
    double position = (x - minimum) / width();
    if (circular) {
        position = std::fmod(position, static_cast<double>(states));
        if (position < 0) position += states;
    }
    const int s = static_cast<int>(std::floor(position));
    return std::clamp(s, 0, states - 1);
}

std::vector<double> DataVariable::encode(double x) const {
    validate();
    std::vector<double> message(static_cast<std::size_t>(states), 0.0);
    switch (encoding) {
    case Encoding::SingleState: message[static_cast<std::size_t>(stateOf(x))] = 1.0; break;
    case Encoding::PopulationCode:
        for (int i = 0; i < states; ++i)
            message[static_cast<std::size_t>(i)] = std::exp(-decay * distance(x, centre(i)) / width());
        break;
    case Encoding::Linear: {
        // Fractional position in units of centres: centre i sits at i.
        double position = (x - minimum) / width() - 0.5;
        if (circular) {
            position = std::fmod(position, static_cast<double>(states));
            if (position < 0) position += states;
            const int lower = static_cast<int>(std::floor(position));
            const double t = position - lower;
            message[static_cast<std::size_t>(lower % states)] += 1 - t;
            message[static_cast<std::size_t>((lower + 1) % states)] += t;
        } else {
            position = std::clamp(position, 0.0, static_cast<double>(states - 1));
            const int lower = std::min(static_cast<int>(std::floor(position)), states - 1);
            const double t = position - lower;
            message[static_cast<std::size_t>(lower)] += 1 - t;
            if (lower + 1 < states) message[static_cast<std::size_t>(lower + 1)] += t;
        }
        break;
    }
    }
    return message;
}

double DataVariable::decode(const std::vector<double>& message) const {
    validate();
    if (static_cast<int>(message.size()) != states) {
        FWError::Location where = errorLocation();
        throw FWError("cannot decode a message of " + std::to_string(message.size()) + " entries with " +
                          std::to_string(states) + " states",
                      where);
    }
    double sum = 0;
    for (double p : message) sum += p;
    if (!(sum > 0)) return centre(states / 2);
    switch (decoder) {
    case Decoder::Maximum:
        return centre(static_cast<int>(std::max_element(message.begin(), message.end()) - message.begin()));
    case Decoder::Mean: {
        double m = 0;
        for (int i = 0; i < states; ++i) m += message[static_cast<std::size_t>(i)] * centre(i);
        return m / sum;
    }
    case Decoder::CircularMean: {
        const double period = maximum - minimum;
        double c = 0, s = 0;
        for (int i = 0; i < states; ++i) {
            const double angle = 2 * pi * (centre(i) - minimum) / period;
            c += message[static_cast<std::size_t>(i)] * std::cos(angle);
            s += message[static_cast<std::size_t>(i)] * std::sin(angle);
        }
        if (c == 0 && s == 0) return centre(states / 2);
        double angle = std::atan2(s, c);
        if (angle < 0) angle += 2 * pi;
        return minimum + angle / (2 * pi) * period;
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
    if (variable.states() != states) {
        FWError::Location where = errorLocation("states");
        throw FWError("'" + name().toStdString() + "' encodes " + std::to_string(states) + " states, but variable '" +
                          variable.name().toStdString() + "' has " + std::to_string(variable.states()),
                      where);
    }
    return encode(value_);
}
