// Which sanitizer this translation unit is built with, the same for gcc (which defines __SANITIZE_ADDRESS__ and
// __SANITIZE_THREAD__) and clang (which answers __has_feature; clang 14 defines neither macro):
//   SAFEGYM_ASAN_BUILD       AddressSanitizer (scripts/test-sanitize.sh, scripts/fuzz.sh)
//   SAFEGYM_TSAN_BUILD       ThreadSanitizer (scripts/test-threads.sh)
//   SAFEGYM_SANITIZER_BUILD  either
#pragma once

#if defined(__SANITIZE_ADDRESS__)
#define SAFEGYM_ASAN_BUILD 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define SAFEGYM_ASAN_BUILD 1
#endif
#endif

#if defined(__SANITIZE_THREAD__)
#define SAFEGYM_TSAN_BUILD 1
#elif defined(__has_feature)
#if __has_feature(thread_sanitizer)
#define SAFEGYM_TSAN_BUILD 1
#endif
#endif

#if defined(SAFEGYM_ASAN_BUILD) || defined(SAFEGYM_TSAN_BUILD)
#define SAFEGYM_SANITIZER_BUILD 1
#endif
