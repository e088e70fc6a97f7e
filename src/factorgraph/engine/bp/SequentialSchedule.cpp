#include "factorgraph/engine/bp/BPCore.h"
#include "factorgraph/engine/bp/LoopySchedule.h"

namespace {

// libDAI's SEQFIX: factor after factor in model order. A factor's new
// messages depend only on its incoming messages, which its own updates do
// not change, so updating all of them at once equals SEQFIX's edge-by-edge
// order.
class SequentialSchedule : public SweepSchedule {
protected:
    void sweep(BPCore& core) override { core.sweepSequential(); }
    bool formsItsInputs() const override { return true; }
};

}  // namespace

std::unique_ptr<LoopySchedule> makeSequentialSchedule() { return std::make_unique<SequentialSchedule>(); }
