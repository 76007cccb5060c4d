// The numbers a text shows, as its language writes them ("0,794", "−0,5", "1.387"): for the
// tests that look for a value on a screen, in a figure or in an exported file (ask before tell).
// Header-only and portable (no CLI, no UI).
#pragma once

#include "shadestep/lesson.hpp"

#include <algorithm>
#include <regex>
#include <string>
#include <vector>

namespace shadestep::testing_text {

enum class Numbers { all, with_decimals };  // with_decimals: whole numbers (coordinates, steps) left out

inline std::vector<double> numbers_in(const std::string& text, Language lang, Numbers which = Numbers::all) {
    static const std::regex pt_all(R"((−|-)?\d+(,\d+)?)"), en_all(R"((−|-)?\d+(\.\d+)?)");
    static const std::regex pt_dec(R"((−|-)?\d+,\d+)"), en_dec(R"((−|-)?\d+\.\d+)");
    const bool pt = lang == Language::pt;
    const std::regex& number = which == Numbers::all ? (pt ? pt_all : en_all) : (pt ? pt_dec : en_dec);
    std::vector<double> out;
    for (auto it = std::sregex_iterator(text.begin(), text.end(), number); it != std::sregex_iterator(); ++it) {
        std::string t = it->str();
        double sign = 1;
        if (t.rfind("−", 0) == 0) sign = -1, t.erase(0, std::string("−").size());
        else if (t[0] == '-') sign = -1, t.erase(0, 1);
        std::replace(t.begin(), t.end(), ',', '.');
        out.push_back(sign * std::stod(t));
    }
    return out;
}

}  // namespace shadestep::testing_text
