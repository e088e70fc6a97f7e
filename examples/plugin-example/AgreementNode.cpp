#include "AgreementNode.h"

#include "factorgraph/engine/FactorMessageRule.h"
#include "framework/FWSerializableFactory.h"

REGISTER_SERIALIZABLE(AgreementNode, FactorNode)

namespace {

class AgreementRule : public FactorMessageRule {
public:
    void messages(const double* /*table*/, const int* dims, int degree, const double* const* in,
                  double* const* out, int onlyAxis, bool /*maxProduct*/) const override {
        // Sum- and max-product agree here: every term but the diagonal is 0.
        for (int a = 0; a < degree; ++a) {
            if (onlyAxis >= 0 && a != onlyAxis) continue;
            double total = 0;
            for (int s = 0; s < dims[a]; ++s) {
                double product = 1;
                for (int b = 0; b < degree; ++b)
                    if (b != a) product *= s < dims[b] ? in[b][s] : 0.0;
                out[a][s] = product;
                total += product;
            }
            // The others exclude each other: say nothing rather than all zero.
            if (total <= 0)
                for (int s = 0; s < dims[a]; ++s) out[a][s] = 1;
        }
    }
};

}  // namespace

AgreementNode::AgreementNode(const QString& name, FWSerializable* parent) : FactorNode(name, parent) {}

std::shared_ptr<const FactorMessageRule> AgreementNode::messageRule() const {
    static const auto rule = std::make_shared<const AgreementRule>();
    return rule;
}
