// The portable floating-point from_chars / to_chars (core/src/float_chars.cpp) against the
// standard library's over many values: random bit patterns, short decimals, powers of two and
// ten, subnormals, the extremes, and malformed or partial inputs. Natively the standard library
// has them (libstdc++); in the wasm build (libc++ 13) it does not, so these tests are skipped
// there and the node comparison (tests/web) checks the wasm fallback against native output.
#include "shadestep/float_chars.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace {

namespace portable = shadestep::chars::portable;

#if defined(__cpp_lib_to_chars) && __cpp_lib_to_chars >= 201611L

template <typename Float>
std::string standard_text(Float v) {
    char buffer[512];
    const auto r = std::to_chars(buffer, buffer + sizeof buffer, v);
    EXPECT_EQ(r.ec, std::errc());
    return std::string(buffer, r.ptr);
}

template <typename Float>
std::string portable_text(Float v) {
    char buffer[512];
    const auto r = portable::to_chars(buffer, buffer + sizeof buffer, v);
    EXPECT_EQ(r.ec, std::errc());
    return std::string(buffer, r.ptr);
}

template <typename Float, typename Bits>
Float from_bits(Bits b) {
    Float f;
    std::memcpy(&f, &b, sizeof f);
    return f;
}

// Edge values of a floating-point type, both signs.
template <typename Float>
std::vector<Float> edge_values() {
    using L = std::numeric_limits<Float>;
    std::vector<Float> v = {L::min(), L::max(), L::denorm_min(), L::epsilon(), Float(1), Float(0.1), Float(0.2),
                            Float(0.3), Float(1) / Float(3), Float(2) / Float(3), Float(0.5), Float(123456),
                            Float(1e7), Float(1e15), Float(1e16), Float(1e21), Float(1e22), Float(1e23),
                            std::nextafter(L::min(), Float(0)), std::nextafter(L::max(), Float(0)),
                            std::nextafter(Float(1), Float(2)), std::nextafter(Float(1), Float(0))};
    const int e_first = L::min_exponent - L::digits, e_last = L::max_exponent - 1;
    for (int e = e_first; e <= e_last; e += (e < e_first + 60 || e > e_last - 60) ? 1 : 5) {
        const Float p = std::ldexp(Float(1), e);  // powers of two: the lopsided intervals
        v.push_back(p);
        v.push_back(std::nextafter(p, Float(0)));
        v.push_back(std::nextafter(p, L::infinity()));
    }
    for (int e = L::min_exponent10 - 8; e <= L::max_exponent10; ++e) {
        const Float p = static_cast<Float>(std::pow(10.0L, static_cast<long double>(e)));  // powers of ten
        if (p != 0 && std::isfinite(p)) v.push_back(p);
    }
    const std::size_t n = v.size();
    for (std::size_t k = 0; k < n; ++k) v.push_back(-v[k]);
    return v;
}

TEST(FloatChars, DoubleToCharsMatchesStandardOnEdges) {
    for (const double v : edge_values<double>()) ASSERT_EQ(portable_text(v), standard_text(v)) << v;
    for (const double v : {0.0, -0.0, std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()}) {
        EXPECT_EQ(portable_text(v), standard_text(v));
    }
}

TEST(FloatChars, FloatToCharsMatchesStandardOnEdges) {
    for (const float v : edge_values<float>()) ASSERT_EQ(portable_text(v), standard_text(v)) << v;
    for (const float v : {0.0f, -0.0f, std::numeric_limits<float>::infinity()}) EXPECT_EQ(portable_text(v), standard_text(v));
}

TEST(FloatChars, NanPrintsLikeStandard) {
    EXPECT_EQ(portable_text(std::numeric_limits<double>::quiet_NaN()), standard_text(std::numeric_limits<double>::quiet_NaN()));
    EXPECT_EQ(portable_text(-std::numeric_limits<float>::quiet_NaN()), standard_text(-std::numeric_limits<float>::quiet_NaN()));
}

TEST(FloatChars, DoubleToCharsMatchesStandardOnRandomBits) {
    std::mt19937_64 rng(12);
    for (int k = 0; k < 6000; ++k) {
        const double v = from_bits<double>(rng());
        if (!std::isfinite(v)) continue;
        ASSERT_EQ(portable_text(v), standard_text(v)) << k;
    }
}

TEST(FloatChars, FloatToCharsMatchesStandardOnRandomBits) {
    std::mt19937 rng(12);
    for (int k = 0; k < 12000; ++k) {
        const float v = from_bits<float>(static_cast<std::uint32_t>(rng()));
        if (!std::isfinite(v)) continue;
        ASSERT_EQ(portable_text(v), standard_text(v)) << k;
    }
}

TEST(FloatChars, ToCharsMatchesStandardOnShortDecimalsAndColours) {
    // The numbers the project prints most: short decimals, k/255 colour channels, trace floats.
    for (int k = -3000; k <= 3000; ++k) {
        const double d = k / 1000.0;
        ASSERT_EQ(portable_text(d), standard_text(d));
        const float f = static_cast<float>(k) / 1000.0f;
        ASSERT_EQ(portable_text(f), standard_text(f));
    }
    for (int k = 0; k <= 255; ++k) {
        const float f = static_cast<float>(k) / 255.0f;
        ASSERT_EQ(portable_text(f), standard_text(f));
    }
}

TEST(FloatChars, ToCharsReportsTooSmallBuffer) {
    char buffer[4];
    const auto r = portable::to_chars(buffer, buffer + sizeof buffer, 0.123456);
    const auto s = std::to_chars(buffer, buffer + sizeof buffer, 0.123456);
    EXPECT_EQ(r.ec, s.ec);
    EXPECT_EQ(r.ptr, s.ptr);
}

// from_chars: same end, same error, same bits (NaN: both NaN with the same sign).
void expect_same_parse(const std::string& text) {
    double expected = 42.0, got = 42.0;
    const char* first = text.data();
    const char* last = text.data() + text.size();
    const auto s = std::from_chars(first, last, expected);
    const auto p = portable::from_chars(first, last, got);
    ASSERT_EQ(p.ec, s.ec) << "'" << text << "'";
    ASSERT_EQ(p.ptr - first, s.ptr - first) << "'" << text << "'";
    if (std::isnan(expected)) {
        ASSERT_TRUE(std::isnan(got)) << text;
        ASSERT_EQ(std::signbit(got), std::signbit(expected)) << text;
    } else {
        ASSERT_EQ(std::memcmp(&got, &expected, sizeof got), 0) << "'" << text << "': " << got << " vs " << expected;
    }
}

TEST(FloatChars, FromCharsMatchesStandardOnMalformedAndSpecialInputs) {
    for (const char* text :
         {"", "-", "+1", " 1", "1 ", ".", "-.", ".5", "5.", "-5.", "1e", "1e+", "1e-", "1E5", "1e+05", "1.5e3x", "0x10",
          "0x1p3", "00012", "-0", "0", "0.000", "0e999", "1e400", "-1e400", "1e-400", "1e-324", "2e-324",
          "2.4703282292062327e-324", "2.4703282292062328e-324", "4.9e-324", "1e-310", "1.7976931348623157e308",
          "1.7976931348623158e308", "1.7976931348623159e308", "1.797693134862315807e308", "inf", "-inf", "INF",
          "Infinity", "infinit", "infinityx", "nan", "-nan", "NaN", "nan(123)", "nan(abc_1)", "nan(", "nan()", "nan(1",
          "nan(-)", "in", "na", "e5", "--1", "1..2", "1.2.3", "1e5e5", "123456789012345678901234567890",
          "0.1000000000000000055511151231257827021181583404541015625", "9007199254740993", "1,5", "1e2147483648",
          "1e-2147483649", "0.0000000000000000000000000000000001e-300"}) {
        expect_same_parse(text);
    }
}

TEST(FloatChars, FromCharsMatchesStandardOnPrintedAndRandomText) {
    std::mt19937_64 rng(7);
    for (int k = 0; k < 8000; ++k) {
        const double v = from_bits<double>(rng());
        if (!std::isfinite(v)) continue;
        expect_same_parse(standard_text(v));
        char buffer[64];
        std::snprintf(buffer, sizeof buffer, "%.17g", v);
        expect_same_parse(buffer);
        std::snprintf(buffer, sizeof buffer, "%.25e", v);  // more digits than needed: rounding
        expect_same_parse(buffer);
    }
    // Random strings over the characters a number is made of.
    const std::string alphabet = "0123456789.eE+-";
    for (int k = 0; k < 40000; ++k) {
        std::string text;
        const auto length = 1 + rng() % 12;
        for (std::uint64_t c = 0; c < length; ++c) text += alphabet[rng() % alphabet.size()];
        expect_same_parse(text);
    }
}

#else

TEST(FloatChars, FallbackReadsBackWhatItPrints) {
    // No standard float charconv to compare with here: the fallback's own round trip; the
    // bit-for-bit comparison with native output is the node test's (tests/web).
    std::mt19937_64 rng(12);
    for (int k = 0; k < 1000; ++k) {
        std::uint64_t bits = rng();
        double v;
        std::memcpy(&v, &bits, sizeof v);
        if (!std::isfinite(v)) continue;
        char buffer[512];
        const auto r = portable::to_chars(buffer, buffer + sizeof buffer, v);
        ASSERT_EQ(r.ec, std::errc());
        double back = 0;
        const auto p = portable::from_chars(buffer, r.ptr, back);
        ASSERT_EQ(p.ec, std::errc());
        ASSERT_EQ(p.ptr, r.ptr);
        ASSERT_EQ(std::memcmp(&back, &v, sizeof v), 0);
    }
}

#endif

}  // namespace
