// A cap on the size of any one allocation, for the span of a scope, on the calling thread.
// Deserialisers that read a length from the data and allocate it before reading the content
// (MRPT's `archive >> std::string` and `>> std::vector`: a uint32 length, resize, then the bytes)
// turn four corrupt bytes into gigabytes of zeroed memory before they notice the data is short.
// Under an AllocationCap such a request fails at once with std::bad_alloc (AllocationCapExceeded)
// instead: the global operator new of every program that uses this header is replaced
// (allocation_cap.cpp) by one that checks the calling thread's cap, then calls malloc.
#pragma once

#include <cstddef>
#include <new>
#include <string>

namespace fp {

/// Thrown by operator new for a request above the calling thread's cap.
class AllocationCapExceeded : public std::bad_alloc {
 public:
  AllocationCapExceeded(std::size_t requested, std::size_t cap);
  const char* what() const noexcept override { return message_.c_str(); }

 private:
  std::string message_;
};

/// While alive, any one operator new on this thread above `max_bytes` throws
/// AllocationCapExceeded. Scopes nest: the innermost cap holds, the outer one comes back.
class AllocationCap {
 public:
  explicit AllocationCap(std::size_t max_bytes);
  ~AllocationCap();
  AllocationCap(const AllocationCap&) = delete;
  AllocationCap& operator=(const AllocationCap&) = delete;

 private:
  std::size_t previous_;
};

}  // namespace fp
