#include "trainers/CpdConversion.h"

#include "factorgraph/FactorNode.h"
#include "framework/FWError.h"

void convertToCpd(FactorNode* factor, int outputAxis) {
    if (!factor) throw FWError("convert to CPD: no factor given");
    if (outputAxis < 0 || outputAxis >= factor->dimensionality()) {
        FWError::Location where;
        where.objectId = factor->id();
        where.objectType = factor->getType().toStdString();
        throw FWError("convert to CPD: axis " + std::to_string(outputAxis) + " is outside [0, " +
                          std::to_string(factor->dimensionality()) + ")",
                      where);
    }
    factor->normalizeAlong(outputAxis);
    if (factor->dimensionality() >= 2) factor->setCpdMode(true);
}
