#include "factorgraph/engine/bp/LoopySchedule.h"

#include "factorgraph/engine/bp/BPCore.h"

#include <limits>

const std::vector<LoopyScheduleInfo>& loopySchedules() {
    static const std::vector<LoopyScheduleInfo> schedules = {
        {"seq", {"sequential", "seqfix"}, "factors in model order, each factor's messages at once (libDAI SEQFIX)",
         &makeSequentialSchedule},
        {"parallel", {"parall", "flooding"}, "all messages from the previous sweep's (flooding; threaded)",
         &makeParallelSchedule},
        {"residual", {"rbp"}, "always the message that would change most (residual BP)", &makeResidualSchedule},
    };
    return schedules;
}

const LoopyScheduleInfo* findLoopySchedule(const std::string& name) {
    for (const LoopyScheduleInfo& s : loopySchedules()) {
        if (s.name == name) return &s;
        for (const std::string& a : s.aliases)
            if (a == name) return &s;
    }
    return nullptr;
}

void SweepSchedule::run(BPCore& core, InferenceResult& result) {
    const BPOptions& o = core.options();
    core.beliefsAll();  // beliefs of the initial messages, as libDAI
    start(core);
    result.converged = false;
    double diff = std::numeric_limits<double>::infinity();
    int it = 0;
    // Between sweeps only the beliefs are needed, unless the sweep reads the
    // variable->factor messages the belief pass also writes, or the factor
    // beliefs (which read them) are computed every sweep.
    const bool beliefsOnly = formsItsInputs() && !o.factorBeliefs;
    while (it < o.maxIterations) {
        core.setSweepsDone(it);
        sweep(core);
        ++it;
        diff = beliefsOnly ? core.variableBeliefsOnly() : core.beliefsAll();
        const bool goOn = !o.onSweep || o.onSweep(it, diff);
        if (diff <= o.tolerance) {
            result.converged = true;
            break;
        }
        if (!goOn && it < o.maxIterations) {
            result.stopped = true;
            break;
        }
    }
    // The final messages to the factors (factor beliefs, log Z, MAP and
    // display read them); the beliefs come out the same.
    if (beliefsOnly) core.beliefsAll();
    result.iterations = it;
    result.maxDiff = diff;
}
