// The portable floating-point from_chars / to_chars: see float_chars.hpp.
// Both lean on the C library's correctly rounded strtod/strtof and printf (glibc natively, musl
// in emscripten): the shortest digits are found by printing with 1, 2, ... significant digits and
// reading each back.
#include "shadestep/float_chars.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <string>
#include <system_error>
#include <type_traits>

namespace shadestep::chars::portable {

namespace {

bool is_digit(char c) { return c >= '0' && c <= '9'; }
char lower(char c) { return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c; }

// Whether [p, last) starts with `word` in any case.
bool starts_with_word(const char* p, const char* last, const char* word) {
    const std::size_t n = std::strlen(word);
    if (static_cast<std::size_t>(last - p) < n) return false;
    for (std::size_t k = 0; k < n; ++k) {
        if (lower(p[k]) != word[k]) return false;
    }
    return true;
}

// --- from_chars --------------------------------------------------------------------------------

// inf / infinity / nan / nan(n-char-sequence) after the optional '-' at `p`; nullptr if none.
const char* scan_special(const char* p, const char* last, bool negative, double* value) {
    if (starts_with_word(p, last, "inf")) {
        p += starts_with_word(p, last, "infinity") ? 8 : 3;
        *value = negative ? -std::numeric_limits<double>::infinity() : std::numeric_limits<double>::infinity();
        return p;
    }
    if (starts_with_word(p, last, "nan")) {
        p += 3;
        if (p < last && *p == '(') {
            const char* q = p + 1;
            while (q < last && (is_digit(*q) || (lower(*q) >= 'a' && lower(*q) <= 'z') || *q == '_')) ++q;
            if (q < last && *q == ')') p = q + 1;
        }
        const double nan = std::numeric_limits<double>::quiet_NaN();
        *value = negative ? -nan : nan;
        return p;
    }
    return nullptr;
}

}  // namespace

std::from_chars_result from_chars(const char* first, const char* last, double& value) {
    const char* p = first;
    const bool negative = p < last && *p == '-';
    if (negative) ++p;
    double special = 0.0;
    if (const char* end = scan_special(p, last, negative, &special)) {
        value = special;
        return {end, std::errc()};
    }
    // [digits] [. digits], at least one digit; an exponent counts only with digits after it.
    bool nonzero = false;
    std::size_t digits = 0;
    while (p < last && is_digit(*p)) { nonzero |= *p != '0'; ++digits; ++p; }
    if (p < last && *p == '.') {
        ++p;
        while (p < last && is_digit(*p)) { nonzero |= *p != '0'; ++digits; ++p; }
    }
    if (digits == 0) return {first, std::errc::invalid_argument};
    if (p < last && (*p == 'e' || *p == 'E')) {
        const char* q = p + 1;
        if (q < last && (*q == '+' || *q == '-')) ++q;
        if (q < last && is_digit(*q)) {
            while (q < last && is_digit(*q)) ++q;
            p = q;
        }
    }
    const std::string text(first, p);  // strtod needs a terminated string
    const double parsed = std::strtod(text.c_str(), nullptr);
    if (std::isinf(parsed) || (parsed == 0.0 && nonzero)) return {p, std::errc::result_out_of_range};
    value = parsed;
    return {p, std::errc()};
}

// --- to_chars ----------------------------------------------------------------------------------

namespace {

// A finite, positive value's shortest decimal: its digits (no trailing zeros) and the exponent
// of the first digit (value = 0.d1d2... * 10^(exponent + 1)).
struct Decimal {
    std::string digits;
    int exponent = 0;
};

// `d` printed with `precision` significant digits, split into digits and exponent.
Decimal scientific(double d, int precision) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.*e", precision - 1, d);
    Decimal out;
    const char* p = buffer;
    for (; *p != 'e'; ++p) {
        if (is_digit(*p)) out.digits += *p;
    }
    out.exponent = std::atoi(p + 1);
    return out;
}

// The decimal's text in %e form, for reading back.
// Appended piece by piece: gcc 12 at -O3 reports a false -Wrestrict inside the inlined
// `const char* + std::string&&` (under -Werror it stops a Release build).
std::string scientific_text(const Decimal& dec) {
    std::string s(1, dec.digits[0]);
    if (dec.digits.size() > 1) {
        s += '.';
        s.append(dec.digits, 1, std::string::npos);
    }
    s += 'e';
    s += std::to_string(dec.exponent);
    return s;
}

// The decimal one unit higher or lower in its last digit (same digit count, carries into the
// exponent: 1.0e5 - 1 = 9.9e4).
Decimal neighbour(Decimal dec, int direction) {
    std::string& s = dec.digits;
    if (direction > 0) {
        std::size_t k = s.size();
        while (k > 0 && s[k - 1] == '9') s[--k] = '0';
        if (k == 0) {
            s.insert(s.begin(), '1');
            s.pop_back();
            ++dec.exponent;
        } else {
            ++s[k - 1];
        }
    } else {
        std::size_t k = s.size();
        while (k > 0 && s[k - 1] == '0') s[--k] = '9';
        if (k == 0) return Decimal{};
        --s[k - 1];
        if (s[0] == '0') {  // 10..0 - 1 = 9..9 one digit shorter: keep the count
            s.erase(s.begin());
            s.push_back('9');
            --dec.exponent;
        }
    }
    return dec;
}

template <typename Float>
Float read_back(const std::string& text) {
    if constexpr (std::is_same_v<Float, float>) return std::strtof(text.c_str(), nullptr);
    else return std::strtod(text.c_str(), nullptr);
}

// The shortest decimal that reads back as `v` (finite, > 0), the closest to it among those.
template <typename Float>
Decimal shortest(Float v) {
    const int max_digits = std::numeric_limits<Float>::max_digits10;
    for (int precision = 1; precision < max_digits; ++precision) {
        const Decimal nearest = scientific(static_cast<double>(v), precision);
        if (read_back<Float>(scientific_text(nearest)) == v) return nearest;
        // Next to a power of two the interval that reads back is lopsided: a neighbour of the
        // nearest decimal may read back when the nearest does not.
        for (const int direction : {-1, 1}) {
            const Decimal other = neighbour(nearest, direction);
            if (!other.digits.empty() && read_back<Float>(scientific_text(other)) == v) return other;
        }
    }
    return scientific(static_cast<double>(v), max_digits);
}

std::to_chars_result put(char* first, char* last, const std::string& text) {
    if (static_cast<std::size_t>(last - first) < text.size()) return {last, std::errc::value_too_large};
    std::memcpy(first, text.data(), text.size());
    return {first + text.size(), std::errc()};
}

template <typename Float>
std::to_chars_result shortest_chars(char* first, char* last, Float v) {
    std::string sign = std::signbit(v) ? "-" : "";
    if (std::isnan(v)) return put(first, last, sign + "nan");
    if (std::isinf(v)) return put(first, last, sign + "inf");
    if (v == 0) return put(first, last, sign + "0");
    Decimal dec = shortest(std::fabs(v));
    while (dec.digits.size() > 1 && dec.digits.back() == '0') dec.digits.pop_back();
    const int n = static_cast<int>(dec.digits.size());
    const int e = dec.exponent;

    std::string sci(1, dec.digits[0]);
    if (n > 1) {  // appended, not "." + substr: as in scientific_text
        sci += '.';
        sci.append(dec.digits, 1, std::string::npos);
    }
    const int magnitude = e < 0 ? -e : e;
    sci += e < 0 ? "e-" : "e+";
    if (magnitude < 10) sci += "0";
    sci += std::to_string(magnitude);

    std::string fixed;
    if (e >= n - 1) {  // an integer: written exactly, as %f does
        char buffer[400];
        std::snprintf(buffer, sizeof buffer, "%.0f", static_cast<double>(std::fabs(v)));
        fixed = buffer;
    } else if (e >= 0) {
        const auto whole = static_cast<std::size_t>(e + 1);
        fixed = dec.digits.substr(0, whole) + "." + dec.digits.substr(whole);
    } else {
        fixed = "0." + std::string(static_cast<std::size_t>(-e - 1), '0') + dec.digits;
    }
    return put(first, last, sign + (fixed.size() <= sci.size() ? fixed : sci));
}

}  // namespace

std::to_chars_result to_chars(char* first, char* last, double value) { return shortest_chars(first, last, value); }
std::to_chars_result to_chars(char* first, char* last, float value) { return shortest_chars(first, last, value); }

}  // namespace shadestep::chars::portable
