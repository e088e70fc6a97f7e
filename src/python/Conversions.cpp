#include "python/Conversions.h"

#include <QJsonArray>
#include <QJsonValue>

#include <cmath>
#include <cstring>

namespace py = pybind11;

namespace Conversions {

namespace {

py::object toPython(const QJsonValue& value) {
    switch (value.type()) {
    case QJsonValue::Bool:
        return py::bool_(value.toBool());
    case QJsonValue::Double: {
        const double d = value.toDouble();
        // JSON has one number type; counts (points, rounds) read back as int.
        if (std::isfinite(d) && d == std::floor(d) && std::fabs(d) < 9007199254740992.0)
            return py::int_(static_cast<long long>(d));
        return py::float_(d);
    }
    case QJsonValue::String:
        return py::str(str(value.toString()));
    case QJsonValue::Array: {
        py::list list;
        for (const QJsonValue& v : value.toArray()) list.append(toPython(v));
        return std::move(list);
    }
    case QJsonValue::Object:
        return toDict(value.toObject());
    case QJsonValue::Null:
    case QJsonValue::Undefined:
        break;
    }
    return py::none();
}

// Strides of a first-axis-fastest (Fortran order) array of doubles.
std::vector<py::ssize_t> engineStrides(const std::vector<int>& shape) {
    std::vector<py::ssize_t> strides;
    py::ssize_t step = sizeof(double);
    for (int d : shape) {
        strides.push_back(step);
        step *= d;
    }
    return strides;
}

std::size_t entries(const std::vector<int>& shape) {
    std::size_t n = 1;
    for (int d : shape) n *= static_cast<std::size_t>(d);
    return n;
}

}  // namespace

py::dict toDict(const QJsonObject& object) {
    py::dict dict;
    for (auto it = object.begin(); it != object.end(); ++it) dict[py::str(str(it.key()))] = toPython(it.value());
    return dict;
}

std::string shapeText(const std::vector<int>& shape) {
    std::string text = "(";
    for (std::size_t i = 0; i < shape.size(); ++i) text += (i ? ", " : "") + std::to_string(shape[i]);
    if (shape.size() == 1) text += ",";
    return text + ")";
}

py::array_t<double> copyArray(const std::vector<double>& values, const std::vector<int>& shape) {
    if (values.size() != entries(shape))
        throw FWError("internal: " + std::to_string(values.size()) + " values for shape " + shapeText(shape));
    const std::vector<py::ssize_t> dims(shape.begin(), shape.end());
    py::array_t<double> array(dims, engineStrides(shape));
    if (!values.empty()) std::memcpy(array.mutable_data(), values.data(), values.size() * sizeof(double));
    return array;
}

py::array viewArray(std::shared_ptr<const void> owner, const std::vector<double>& values,
                    const std::vector<int>& shape) {
    if (values.size() != entries(shape))
        throw FWError("internal: " + std::to_string(values.size()) + " values for shape " + shapeText(shape));
    if (values.empty()) return copyArray(values, shape);  // nothing to share
    auto* keep = new std::shared_ptr<const void>(std::move(owner));
    py::capsule base(keep, [](void* p) { delete static_cast<std::shared_ptr<const void>*>(p); });
    const std::vector<py::ssize_t> dims(shape.begin(), shape.end());
    py::array array(py::dtype::of<double>(), dims, engineStrides(shape), values.data(), base);
    // The owner's values are the result of a run: nobody writes into them.
    py::detail::array_proxy(array.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
    return array;
}

std::vector<double> valuesOfShape(const py::handle& object, const std::vector<int>& shape,
                                  const FWErrorLocation& where) {
    using EngineOrder = py::array_t<double, py::array::f_style | py::array::forcecast>;
    EngineOrder array;
    try {
        array = EngineOrder::ensure(object);
    } catch (const py::error_already_set&) {
    }
    if (!array) {
        PyErr_Clear();
        throw FWError(
            "expected an array of numbers, got a " + std::string(py::str(py::type::of(object).attr("__name__"))),
            where);
    }
    std::vector<int> given;
    for (py::ssize_t i = 0; i < array.ndim(); ++i) given.push_back(static_cast<int>(array.shape(i)));
    if (given != shape)
        throw FWError("an array of shape " + shapeText(given) + " does not fit; expected shape " + shapeText(shape),
                      where);
    return std::vector<double>(array.data(), array.data() + array.size());
}

}  // namespace Conversions
