// Whether the test runs in a sanitizer build (RONNY_SANITIZE, the debug
// preset). The code runs several times slower there, so a long test may do
// less of its work there, as long as that part still shows the behaviour it
// tests and the test command's release build (release-check) runs it whole.
#pragma once

namespace ronny::test {

#ifdef RONNY_SANITIZED_BUILD
constexpr bool kSanitizedBuild = true;
#else
constexpr bool kSanitizedBuild = false;
#endif

} // namespace ronny::test
