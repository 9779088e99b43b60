// Errors for bad user input: each names where (file, field), what was found,
// and what was expected, so the user can fix it without reading the code.
#pragma once

#include <stdexcept>
#include <string>

#include "common/message_text.h"

namespace kneewear {

/// Thrown for invalid user input (files, fields, values). what() reads
/// "<where>: <problem>. <fix>", each part shortened (shortenForMessage)
/// so that an echoed value megabytes long leaves the message readable.
class InputError : public std::runtime_error {
public:
    InputError(const std::string& where, const std::string& problem,
               const std::string& fix)
        : std::runtime_error(shortenForMessage(where, kMaxWhereLength) + ": " + shortenForMessage(problem, kMaxPartLength) +
                             (fix.empty() ? "" : ". " + shortenForMessage(fix, kMaxPartLength))) {}

    static constexpr std::size_t kMaxWhereLength = 4096;  ///< PATH_MAX: a legal path is echoed whole
    static constexpr std::size_t kMaxPartLength = 2000;
};

}  // namespace kneewear
