#pragma once
// Counts heap allocations made through the global operator new, to test that hot paths
// (expression evaluation, signal sampling, trace rows) never allocate. Linking
// alloc_counter.cpp replaces the global operator new/delete of the whole test program.
#include <cstddef>

namespace hic::test {

std::size_t allocation_count();

// Allocations made while `f` runs.
template <class F>
std::size_t allocations_during(F&& f) {
  const std::size_t before = allocation_count();
  f();
  return allocation_count() - before;
}

}  // namespace hic::test
