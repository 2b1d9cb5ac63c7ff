#pragma once
// WBC_ADDRESS_SANITIZER is 1 in a build under AddressSanitizer, whichever the
// compiler: GCC defines __SANITIZE_ADDRESS__, Clang answers
// __has_feature(address_sanitizer) instead.
#if defined(__SANITIZE_ADDRESS__)
#define WBC_ADDRESS_SANITIZER 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define WBC_ADDRESS_SANITIZER 1
#endif
#endif
#ifndef WBC_ADDRESS_SANITIZER
#define WBC_ADDRESS_SANITIZER 0
#endif
