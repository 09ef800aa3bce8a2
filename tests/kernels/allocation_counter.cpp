#include "allocation_counter.hpp"

#include <atomic>
#include <cstdlib>
#include <new>

// Kept in its own file: a replacement operator new must not be inlined next to the frees of
// the code under test (GCC would flag malloc/free pairs as mismatched new/delete).
namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t size) {
  if (g_counting.load(std::memory_order_relaxed))
    g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace privmap::test {

void startCountingAllocations() noexcept {
  g_allocations = 0;
  g_counting = true;
}

long stopCountingAllocations() noexcept {
  g_counting = false;
  return g_allocations.load();
}

}  // namespace privmap::test
