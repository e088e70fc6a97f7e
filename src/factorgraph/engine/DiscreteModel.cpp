#include "factorgraph/engine/DiscreteModel.h"

#include "framework/FWError.h"

#include <cmath>
#include <limits>

namespace {

FWErrorLocation elementLocation(const char* type, std::size_t index) {
    FWError::Location where;
    where.objectType = type;
    where.objectId = static_cast<std::int64_t>(index);
    return where;
}

FWError modelError(const char* type, std::size_t index, const std::string& problem) {
    return FWError(problem, elementLocation(type, index));
}

}  // namespace

FWErrorLocation modelFactorLocation(std::size_t factor) { return elementLocation("factor", factor); }
FWErrorLocation modelVariableLocation(std::size_t variable) { return elementLocation("variable", variable); }

void DiscreteModel::validate() const {
    if (rules.size() > factors.size())
        throw FWError("the model has " + std::to_string(rules.size()) + " message rules but only " +
                      std::to_string(factors.size()) + " factors");
    for (std::size_t v = 0; v < variables.size(); ++v) {
        if (variables[v].states < 1)
            throw modelError("variable", v, "variable " + std::to_string(v) + " ('" + variables[v].label +
                                                "') has " + std::to_string(variables[v].states) +
                                                " states; at least 1 is needed");
    }
    std::vector<std::size_t> seenIn(variables.size(), static_cast<std::size_t>(-1));
    for (std::size_t f = 0; f < factors.size(); ++f) {
        const DiscreteFactor& fac = factors[f];
        const std::string name = "factor " + std::to_string(f);
        std::size_t expected = 1;
        for (int v : fac.variables) {
            if (v < 0 || static_cast<std::size_t>(v) >= variables.size())
                throw modelError("factor", f, name + " refers to unknown variable " + std::to_string(v) +
                                                  " (the model has " + std::to_string(variables.size()) +
                                                  " variables)");
            if (seenIn[static_cast<std::size_t>(v)] == f)
                throw modelError("factor", f, name + " lists variable " + std::to_string(v) + " twice");
            seenIn[static_cast<std::size_t>(v)] = f;
            const auto states = static_cast<std::size_t>(variables[static_cast<std::size_t>(v)].states);
            // Guard the product against overflow before it happens.
            if (expected > std::numeric_limits<std::size_t>::max() / 8 / states)
                throw modelError("factor", f, name + " has too many table entries");
            expected *= states;
        }
        if (fac.table.size() != expected)
            throw modelError("factor", f, name + " has " + std::to_string(fac.table.size()) +
                                              " table entries; the product of its variables' state counts is " +
                                              std::to_string(expected));
        for (std::size_t i = 0; i < fac.table.size(); ++i) {
            const double x = fac.table[i];
            if (!std::isfinite(x) || x < 0.0)
                throw modelError("factor", f, name + " entry " + std::to_string(i) + " is " + std::to_string(x) +
                                                  "; entries must be finite and >= 0");
        }
    }
}
