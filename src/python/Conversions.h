#pragma once

#include "framework/FWError.h"

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <QJsonObject>
#include <QString>

#include <memory>
#include <vector>

// Between Qt / std values and Python ones.
namespace Conversions {

inline QString qstr(const std::string& s) { return QString::fromStdString(s); }
inline std::string str(const QString& s) { return s.toStdString(); }

// QJsonObject -> dict (numbers become float, integral ones int).
pybind11::dict toDict(const QJsonObject& object);

// A fresh float64 array of `shape` holding `values` in the engine's order
// (first axis fastest), so that a[i, j, ...] is the entry for states (i, j, ...).
pybind11::array_t<double> copyArray(const std::vector<double>& values, const std::vector<int>& shape);

// A read-only view of `values` in the same order, without a copy: the array
// keeps `owner` (which must own `values` and never change them) alive.
pybind11::array viewArray(std::shared_ptr<const void> owner, const std::vector<double>& values,
                          const std::vector<int>& shape);

// A Python number sequence or array as float64 values in the engine's
// order, checked to have `shape`; throws FWError at `where` otherwise.
std::vector<double> valuesOfShape(const pybind11::handle& array, const std::vector<int>& shape,
                                  const FWErrorLocation& where);

// "(2, 3)"
std::string shapeText(const std::vector<int>& shape);

}  // namespace Conversions
