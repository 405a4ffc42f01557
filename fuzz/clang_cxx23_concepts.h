// Forced-included by fuzz/clang-fuzz.cmake (and the clang-tidy run): lets clang 16 see libstdc++ 12's
// <expected>, which needs __cpp_concepts >= 202002L. clang 16 implements what the header relies on
// (conditionally trivial special members) but still announces 201907L. C++17 sources keep theirs.
#if defined(__clang__) && __cplusplus > 202002L && defined(__cpp_concepts) && __cpp_concepts < 202002L
#undef __cpp_concepts
#define __cpp_concepts 202002L
#endif
