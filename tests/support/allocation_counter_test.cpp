// The allocation counter counts every form of operator new, and the guard fails exactly when the
// guarded code allocates.
#include "support/allocation_counter.hpp"

#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>

#include <memory>
#include <new>
#include <vector>

namespace veer::test {
namespace {

// Stores every probe allocation, so that the compiler cannot drop a new / delete pair.
void* volatile g_sink = nullptr;

struct alignas(64) OverAligned {
  double values[8];
};

template <class Allocate, class Free>
long allocations_of(Allocate allocate, Free free) {
  const long before = allocation_count();
  g_sink = allocate();
  const long after = allocation_count();
  free(g_sink);
  return after - before;
}

TEST(AllocationCounter, CountsEveryFormOfOperatorNew) {
  EXPECT_EQ(allocations_of([] { return new int(1); }, [](void* p) { delete static_cast<int*>(p); }), 1);
  EXPECT_EQ(allocations_of([] { return new int[4]; }, [](void* p) { delete[] static_cast<int*>(p); }), 1);
  EXPECT_EQ(allocations_of([] { return new (std::nothrow) int(1); }, [](void* p) { delete static_cast<int*>(p); }), 1);
  EXPECT_EQ(allocations_of([] { return new (std::nothrow) int[4]; }, [](void* p) { delete[] static_cast<int*>(p); }),
            1);
  EXPECT_EQ(allocations_of([] { return new OverAligned; }, [](void* p) { delete static_cast<OverAligned*>(p); }), 1);
  EXPECT_EQ(allocations_of([] { return new OverAligned[3]; }, [](void* p) { delete[] static_cast<OverAligned*>(p); }),
            1);
  EXPECT_EQ(allocations_of([] { return new (std::nothrow) OverAligned; },
                           [](void* p) { delete static_cast<OverAligned*>(p); }),
            1);
  EXPECT_EQ(allocations_of([] { return new (std::nothrow) OverAligned[3]; },
                           [](void* p) { delete[] static_cast<OverAligned*>(p); }),
            1);
  EXPECT_EQ(allocations_of([] { return ::operator new(0); }, [](void* p) { ::operator delete(p); }), 1);
}

TEST(AllocationCounter, AlignedAllocationsAreAligned) {
  auto* p = new OverAligned[3];
  g_sink = p;
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(p) % 64, 0u);
  delete[] p;
}

TEST(AllocationCounter, AVectorAllocatesOnceAndAReservedOneNotAgain) {
  std::vector<double> v;
  const long before = allocation_count();
  v.reserve(100);
  EXPECT_EQ(allocation_count() - before, 1);
  const long reserved = allocation_count();
  for (int i = 0; i < 100; ++i) v.push_back(i);
  EXPECT_EQ(allocation_count() - reserved, 0);
}

TEST(ExpectNoAllocation, PassesWhenNothingAllocates) {
  std::vector<double> v(100, 1.0);
  ExpectNoAllocation guard("a sum over a vector");
  double sum = 0.0;
  for (double x : v) sum += x;
  EXPECT_EQ(sum, 100.0);
  EXPECT_EQ(guard.allocations(), 0);
}

TEST(ExpectNoAllocation, FailsWhenTheGuardedCodeAllocates) {
  EXPECT_NONFATAL_FAILURE(
      {
        ExpectNoAllocation guard("the probe");
        g_sink = new int(1);
        delete static_cast<int*>(g_sink);
      },
      "1 allocations in the probe");
  EXPECT_NONFATAL_FAILURE(
      {
        ExpectNoAllocation guard("a growing vector");
        std::vector<int> v;
        for (int i = 0; i < 3; ++i) v.push_back(i);
      },
      "allocations in a growing vector");
}

}  // namespace
}  // namespace veer::test
