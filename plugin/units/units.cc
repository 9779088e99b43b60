#include "units/units.h"

#include <algorithm>
#include <cctype>

#include "common/input_error.h"

namespace kneewear {

double getMetresPer(LengthUnit unit) {
    return unit == LengthUnit::Millimetre ? 1e-3 : 1.0;
}

const char* getName(LengthUnit unit) {
    return unit == LengthUnit::Millimetre ? "mm" : "m";
}

LengthUnit parseLengthUnit(const std::string& text, const std::string& where) {
    std::string lower(text);
    std::transform(lower.begin(), lower.end(), lower.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (lower == "mm") return LengthUnit::Millimetre;
    if (lower == "m") return LengthUnit::Metre;
    throw InputError(where, "length unit '" + text + "' is not known",
                     "Expected \"mm\" or \"m\"");
}

}  // namespace kneewear
