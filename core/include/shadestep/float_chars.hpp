// Floating-point from_chars / to_chars that work on every standard library the project builds with.
//
// libc++ 13 (emscripten 3.1.6, the browser build) has only the integer overloads of
// std::from_chars / std::to_chars. shadestep::chars::from_chars / to_chars call the standard ones
// where they exist (native libstdc++) and otherwise a portable fallback with the same results:
//   from_chars(double)  chars_format::general: [-] digits [. digits] [(e|E) [+|-] digits], or
//                       inf / infinity / nan / nan(chars) in any case; no leading '+' or space.
//                       A finite input whose value rounds to infinity or to zero (and is not
//                       zero) is result_out_of_range and leaves the value unchanged.
//   to_chars(double/float)  the shortest digits that read back as the same value (the closest to
//                       it among those), written as printf's %f or %e, whichever is shorter
//                       (%f on a tie); an integer written as %f is written exactly.
// The fallback (namespace portable) is compiled everywhere so it is tested against the standard
// library natively (tests/test_float_chars.cpp) and under node (tests/web).
#pragma once

#include <charconv>

namespace shadestep::chars {

namespace portable {
std::from_chars_result from_chars(const char* first, const char* last, double& value);
std::to_chars_result to_chars(char* first, char* last, double value);
std::to_chars_result to_chars(char* first, char* last, float value);
}  // namespace portable

#if defined(__cpp_lib_to_chars) && __cpp_lib_to_chars >= 201611L
inline constexpr bool kStandardFloatChars = true;
inline std::from_chars_result from_chars(const char* first, const char* last, double& value) {
    return std::from_chars(first, last, value);
}
inline std::to_chars_result to_chars(char* first, char* last, double value) { return std::to_chars(first, last, value); }
inline std::to_chars_result to_chars(char* first, char* last, float value) { return std::to_chars(first, last, value); }
#else
inline constexpr bool kStandardFloatChars = false;
inline std::from_chars_result from_chars(const char* first, const char* last, double& value) {
    return portable::from_chars(first, last, value);
}
inline std::to_chars_result to_chars(char* first, char* last, double value) {
    return portable::to_chars(first, last, value);
}
inline std::to_chars_result to_chars(char* first, char* last, float value) {
    return portable::to_chars(first, last, value);
}
#endif

}  // namespace shadestep::chars
