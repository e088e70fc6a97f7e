#include "framework/FWAllocationBudget.h"

#include <string>

namespace {
thread_local FWAllocationBudget* active = nullptr;
}

FWAllocationBudget::FWAllocationBudget(std::int64_t entries) : limit_(entries), outer_(active) { active = this; }

FWAllocationBudget::~FWAllocationBudget() { active = outer_; }

void FWAllocationBudget::charge(std::int64_t entries, const FWErrorLocation& where) {
    FWAllocationBudget* budget = active;
    if (!budget) return;
    if (entries > budget->limit_ - budget->used_)
        throw FWError("the setup asks for more than " + std::to_string(budget->limit_) +
                          " table entries in all (the limit for one file; " + std::to_string(budget->used_) +
                          " so far, this object " + std::to_string(entries) + ")",
                      where);
    budget->used_ += entries;
}
