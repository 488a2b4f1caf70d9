#pragma once
// AB_ADDRESS_SANITIZER is defined when this translation unit is built with AddressSanitizer (GCC defines
// __SANITIZE_ADDRESS__, clang answers __has_feature), for the few places that must behave differently
// under it (resource limits that ASan's shadow memory defeats, libraries that must stay loaded so that
// LeakSanitizer can name their one-time allocations).
#if defined(__SANITIZE_ADDRESS__)
#define AB_ADDRESS_SANITIZER 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define AB_ADDRESS_SANITIZER 1
#endif
#endif
