// Counts the program's heap allocations, for tests that prove a per-frame path allocates nothing.
// Linking the target veer_allocation_counter replaces every global operator new and delete of the
// program (plain, array, aligned and nothrow forms) with counting ones over malloc / free; link it
// only into a test program of its own, so that no other test is affected.
#pragma once

#include <source_location>
#include <string>

namespace veer::test {

/// Calls of any global operator new (every form) in this program so far, all threads.
[[nodiscard]] long allocation_count();

/// Expects that nothing allocates during its lifetime: on destruction, adds a non-fatal GoogleTest
/// failure (at the place it was made, naming `what`) when allocation_count() has grown. Use as
///   { test::ExpectNoAllocation guard("the hot loop"); ...the code under test... }
class ExpectNoAllocation {
 public:
  explicit ExpectNoAllocation(std::string what = "the guarded code",
                              std::source_location where = std::source_location::current());
  ~ExpectNoAllocation();
  ExpectNoAllocation(const ExpectNoAllocation&) = delete;
  ExpectNoAllocation& operator=(const ExpectNoAllocation&) = delete;

  /// Allocations since construction.
  [[nodiscard]] long allocations() const { return allocation_count() - start_; }

 private:
  std::string what_;
  std::source_location where_;
  long start_;
};

}  // namespace veer::test
