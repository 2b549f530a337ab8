// Whether the tests run under AddressSanitizer (slower processes, meaningless peak
// memory); the scratch folders are in temp_dir.hpp.
#pragma once

#include "temp_dir.hpp"

namespace benchlog::test {

#if defined( __SANITIZE_ADDRESS__ )
inline constexpr bool under_address_sanitizer = true;
#elif defined( __has_feature )
#if __has_feature( address_sanitizer )
inline constexpr bool under_address_sanitizer = true;
#else
inline constexpr bool under_address_sanitizer = false;
#endif
#else
inline constexpr bool under_address_sanitizer = false;
#endif

}  // namespace benchlog::test
