// The heap bytes the process has in use, for memory-growth measurements (bench's heap per env, the render tests'
// growth checks): glibc's mallinfo2 (in-use blocks and large mapped blocks), or in a sanitizer build, where malloc
// is the sanitizer's and mallinfo2 sees none of it, the sanitizer allocator's own count. Memory a library maps by
// itself, outside malloc, is not seen.
#pragma once

#include <malloc.h>

#include <cstddef>

#include "common/sanitizer_build.h"

#ifdef SAFEGYM_SANITIZER_BUILD
// Declared in the sanitizers' allocator_interface.h, which gcc does not install.
extern "C" std::size_t __sanitizer_get_current_allocated_bytes();
#endif

namespace safegym {

#ifdef SAFEGYM_SANITIZER_BUILD
inline constexpr bool kSanitizerBuild = true;
#else
inline constexpr bool kSanitizerBuild = false;
#endif

inline std::size_t heap_in_use() {
#ifdef SAFEGYM_SANITIZER_BUILD
  return __sanitizer_get_current_allocated_bytes();
#else
  const struct mallinfo2 info = mallinfo2();
  return info.uordblks + info.hblkhd;
#endif
}

}  // namespace safegym
