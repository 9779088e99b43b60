// Errors for bad user input: each names where (file, field), what was found,
// and what was expected, so the user can fix it without reading the code.
#pragma once

#include <stdexcept>
#include <string>

namespace kneewear {

/// Thrown for invalid user input (files, fields, values). what() reads
/// "<where>: <problem>. <fix>".
class InputError : public std::runtime_error {
public:
    InputError(const std::string& where, const std::string& problem,
               const std::string& fix)
        : std::runtime_error(where + ": " + problem + (fix.empty() ? "" : ". " + fix)) {}
};

}  // namespace kneewear
