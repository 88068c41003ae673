#pragma once

// Counts the heap allocations of a test executable, to check that a hot path allocates
// nothing once its buffers are warm. It replaces the global operator new and delete, which
// the language allows once per program: include it in exactly ONE source file of a test.

#include <atomic>
#include <cstddef>
#include <cstdlib>
#include <new>

namespace pnlidar::testing {
inline std::atomic<std::size_t> heap_allocations{0};
}  // namespace pnlidar::testing

void* operator new(std::size_t size) {
  ++pnlidar::testing::heap_allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
