#include "fp/common/allocation_cap.h"

#include <cstdlib>
#include <limits>

namespace fp {
namespace {

// No cap unless a scope sets one. Constant-initialised: safe in operator new at any time,
// before main and during a thread's teardown.
thread_local std::size_t t_cap = std::numeric_limits<std::size_t>::max();

// What the standard's operator new does (retry through the new-handler, else bad_alloc), with
// the cap checked first.
void* Allocate(std::size_t n) {
  if (n > t_cap) throw AllocationCapExceeded(n, t_cap);
  if (n == 0) n = 1;
  while (true) {
    if (void* p = std::malloc(n)) return p;
    std::new_handler handler = std::get_new_handler();
    if (!handler) throw std::bad_alloc();
    handler();
  }
}

std::string MiB(std::size_t bytes) {
  return std::to_string(bytes / (1024 * 1024)) + " MiB";
}

}  // namespace

AllocationCapExceeded::AllocationCapExceeded(std::size_t requested, std::size_t cap)
    : message_("asks for " + MiB(requested) + " in one allocation, more than the cap of " +
               MiB(cap)) {}

AllocationCap::AllocationCap(std::size_t max_bytes) : previous_(t_cap) {
  t_cap = max_bytes;
}

AllocationCap::~AllocationCap() {
  t_cap = previous_;
}

}  // namespace fp

// The replaced global allocation functions: every plain and nothrow form, and the matching
// deletes (malloc/free), so that each new pairs with a delete of the same family (ASan checks
// the pairing). The aligned forms keep the library's own new and delete, which pair together.
void* operator new(std::size_t n) {
  return fp::Allocate(n);
}
void* operator new[](std::size_t n) {
  return fp::Allocate(n);
}
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  try {
    return fp::Allocate(n);
  } catch (...) {
    return nullptr;
  }
}
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept {
  try {
    return fp::Allocate(n);
  } catch (...) {
    return nullptr;
  }
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete[](void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete(void* p, const std::nothrow_t&) noexcept {
  std::free(p);
}
void operator delete[](void* p, const std::nothrow_t&) noexcept {
  std::free(p);
}
