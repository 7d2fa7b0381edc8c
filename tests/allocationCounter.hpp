// Counting heap allocations in a test program: include this in exactly ONE file of the
// program; it replaces the global operator new and delete, and `allocationCount()` tells how
// many allocations have happened so far. For the "allocates nothing per frame" tests
// (STYLE.md, the Pinocchio habit).
#pragma once

#include <atomic>
#include <cstdlib>
#include <new>

namespace aqua::test
{

inline std::atomic<long> allocations{0};

inline long allocationCount() { return allocations.load(); }

} // namespace aqua::test

// The replacements pair malloc with free; GCC cannot see that they replace each other.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"

void* operator new(std::size_t size)
{
    ++aqua::test::allocations;
    if (void* p = std::malloc(size ? size : 1)) return p;
    throw std::bad_alloc();
}

void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

#pragma GCC diagnostic pop
