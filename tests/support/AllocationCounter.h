#pragma once
// Counts every global operator new of the test executable that includes this header,
// so a test can assert that a hot path allocates nothing. Replacing the global
// allocation functions is allowed once per program: include this header from exactly
// one source file of a test executable.

#include <atomic>
#include <cstdlib>
#include <new>

namespace sa::test {
inline std::atomic<long> allocationCounter{0};
/// Number of operator new calls so far in this process.
inline long allocationCount() {
    return allocationCounter.load();
}
}  // namespace sa::test

void* operator new(std::size_t n) {
    ++sa::test::allocationCounter;
    if (void* p = std::malloc(n ? n : 1)) return p;
    throw std::bad_alloc();
}
void operator delete(void* p) noexcept {
    std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
    std::free(p);
}
