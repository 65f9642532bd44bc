// AllocationCap (fp/common/allocation_cap.h): one allocation above the scope's cap fails at
// once, smaller ones and those outside the scope do not, and nested scopes restore the outer cap.
#include "fp/common/allocation_cap.h"

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <thread>

namespace fp {
namespace {

constexpr std::size_t kMiB = std::size_t{1} << 20;

// A string of n bytes that is really allocated: an unused one may be elided by the compiler.
[[gnu::noinline]] std::size_t MakeString(std::size_t n) {
  std::string s(n, 'x');
  volatile char* data = s.data();
  data[n - 1] = 'y';
  return s.size() - (data[n - 1] == 'y' ? 0 : 1);
}

// The same through new[].
[[gnu::noinline]] std::size_t MakeArray(std::size_t n) {
  const auto a = std::make_unique<char[]>(n);
  volatile char* data = a.get();
  data[n - 1] = 'y';
  return data[n - 1] == 'y' ? n : 0;
}

TEST(AllocationCap, RefusesOneAllocationAboveTheCapAndNamesBothSizes) {
  const AllocationCap cap(1 * kMiB);
  try {
    MakeString(3 * kMiB);
    FAIL() << "a 3 MiB string was allocated under a 1 MiB cap";
  } catch (const AllocationCapExceeded& e) {
    EXPECT_STREQ(e.what(), "asks for 3 MiB in one allocation, more than the cap of 1 MiB");
  }
  EXPECT_THROW(MakeArray(2 * kMiB), AllocationCapExceeded);    // new[] as well
  EXPECT_EQ(MakeArray(kMiB / 2), kMiB / 2);                    // below the cap: allowed
  EXPECT_EQ(::operator new(2 * kMiB, std::nothrow), nullptr);  // nothrow: null, no throw
}

TEST(AllocationCap, HoldsOnlyInsideItsScopeAndOnItsThread) {
  {
    const AllocationCap outer(4 * kMiB);
    {
      const AllocationCap inner(1 * kMiB);
      EXPECT_THROW(MakeString(2 * kMiB), AllocationCapExceeded);
    }
    EXPECT_EQ(MakeString(2 * kMiB), 2 * kMiB);  // the outer cap is back
    EXPECT_THROW(MakeString(5 * kMiB), AllocationCapExceeded);
    bool other_thread_allocated = false;
    std::thread([&] { other_thread_allocated = MakeString(5 * kMiB) == 5 * kMiB; }).join();
    EXPECT_TRUE(other_thread_allocated);
  }
  EXPECT_EQ(MakeString(5 * kMiB), 5 * kMiB);
}

}  // namespace
}  // namespace fp
