#pragma once

#include "framework/FWError.h"
#include "framework/FWSerializable.h"

#include <cmath>
#include <sstream>
#include <string>

// The checks of validated setters. A model class keeps its state private and
// its setters refuse a bad value at once, so that the object is never in a
// state that fails later (in a division, an allocation, a loop bound). Each
// check throws a one-line FWError at object.errorLocation(parameter), e.g.
//   object 1000004 (DataVariable), parameter 'states': the number of states
//   must lie in [1, 65536], not 0
// A setter and the FWParameterOptions of the same parameter in
// serializeParameters use the same bounds, so that whatever a setter accepts
// is saved and loads again.
namespace FWParameterCheck {

// A number as a message shows it: 0.05, 1e-09, 65536.
inline std::string number(double value) {
    std::ostringstream s;
    s.precision(10);
    s << value;
    return s.str();
}

// lo <= value <= hi (a NaN never is).
inline void inRange(const FWSerializable& object, const char* parameter, const std::string& what, double value,
                    double lo, double hi) {
    if (!(value >= lo && value <= hi))
        throw FWError(what + " must lie in [" + number(lo) + ", " + number(hi) + "], not " + number(value),
                      object.errorLocation(parameter));
}

// value is a finite number.
inline void finite(const FWSerializable& object, const char* parameter, const std::string& what, double value) {
    if (!std::isfinite(value))
        throw FWError(what + " must be a finite number, not " + number(value), object.errorLocation(parameter));
}

// The text is not empty.
inline void notEmpty(const FWSerializable& object, const char* parameter, const std::string& what,
                     const QString& value) {
    if (value.isEmpty()) throw FWError(what + " must not be empty", object.errorLocation(parameter));
}

// Stores a checked value and reports the change (contentsChanged) only when
// the value is new: the common tail of every validated setter.
template <class T>
void assign(FWSerializable& object, T& field, const T& value) {
    if (field == value) return;
    field = value;
    object.contentsChanged();
}

}  // namespace FWParameterCheck
