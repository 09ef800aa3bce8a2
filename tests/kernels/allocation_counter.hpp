#pragma once
// Counts heap allocations (global operator new) made while counting is on. Linking
// allocation_counter.cpp into a test binary replaces the global operator new/delete there.

namespace privmap::test {

void startCountingAllocations() noexcept;
/// Stops counting; returns how many allocations happened since the start.
long stopCountingAllocations() noexcept;

}  // namespace privmap::test
