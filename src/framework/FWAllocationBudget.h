#pragma once

#include "framework/FWError.h"

#include <cstdint>

// A limit on what a setup being loaded may allocate, checked before each
// allocation: an object that is about to allocate N table entries because a
// file said so calls charge(N). While a budget is active on this thread (a
// load in progress), exceeding it throws FWError; outside a load, charge()
// does nothing (edits are limited per table, not per session).
class FWAllocationBudget {
public:
    // Activates a budget of `entries` for this thread until destroyed.
    explicit FWAllocationBudget(std::int64_t entries);
    ~FWAllocationBudget();
    FWAllocationBudget(const FWAllocationBudget&) = delete;
    FWAllocationBudget& operator=(const FWAllocationBudget&) = delete;

    // Throws FWError at `where` when the active budget cannot cover
    // `entries` more.
    static void charge(std::int64_t entries, const FWErrorLocation& where);

private:
    std::int64_t limit_;
    std::int64_t used_ = 0;
    FWAllocationBudget* outer_;
};
