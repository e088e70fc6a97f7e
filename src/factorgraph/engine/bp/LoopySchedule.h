#pragma once

#include "factorgraph/engine/InferenceResult.h"
#include "factorgraph/engine/bp/BPOptions.h"

#include <memory>
#include <string>
#include <vector>

class BPCore;

// The order in which loopy BP updates its messages. A schedule iterates
// from the reset messages (and the beliefs of those) until the beliefs
// change by at most BPOptions::tolerance, until BPOptions::maxIterations
// sweeps, or until BPOptions::onSweep asks it to stop, and fills
// converged / iterations / maxDiff / stopped of the result. Everything
// else (messages, beliefs, log Z, MAP) is the core's and the caller's.
class LoopySchedule {
public:
    virtual ~LoopySchedule() = default;
    // Worker threads it can use (1: the calling thread only).
    virtual int threads(const BPOptions&) const { return 1; }
    // Whether it needs BPCore's second factor->variable buffer.
    virtual bool needsParallelBuffers() const { return false; }
    virtual void run(BPCore& core, InferenceResult& result) = 0;
};

// A schedule made of sweeps under the common stopping rule: start() once,
// then sweep() until the beliefs settle.
class SweepSchedule : public LoopySchedule {
public:
    void run(BPCore& core, InferenceResult& result) override;

protected:
    virtual void start(BPCore&) {}
    virtual void sweep(BPCore& core) = 0;
    // Whether sweep() forms every variable->factor message it reads itself
    // (SEQFIX, residual): then the beliefs between sweeps need not
    // recompute them, and they are recomputed once after the last sweep.
    virtual bool formsItsInputs() const { return false; }
};

// The schedules that BPOptions::schedule may name. A new schedule is one
// class in its own file and one entry in the table of LoopySchedule.cpp.
struct LoopyScheduleInfo {
    std::string name;                  // canonical, as written in settings ("seq")
    std::vector<std::string> aliases;  // also accepted on input ("sequential")
    std::string summary;               // one line for help texts and the dialog
    std::unique_ptr<LoopySchedule> (*create)();
};
const std::vector<LoopyScheduleInfo>& loopySchedules();
// By canonical name or alias; nullptr when unknown.
const LoopyScheduleInfo* findLoopySchedule(const std::string& name);

// The built-in schedules' factories (one file each).
std::unique_ptr<LoopySchedule> makeSequentialSchedule();
std::unique_ptr<LoopySchedule> makeParallelSchedule();
std::unique_ptr<LoopySchedule> makeResidualSchedule();
