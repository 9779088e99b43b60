// Bounds on what a message echoes: a value a user (or an attacker) gave can
// be megabytes long, and an error line must stay readable.
#pragma once

#include <cstddef>
#include <string>

namespace kneewear {

/// The longest value an error message echoes whole (characters).
constexpr std::size_t kMaxEchoedLength = 240;

/// `text` if it is at most `max` characters; else its start and end around
/// "... (N characters) ...", at most about `max` + 40 characters.
std::string shortenForMessage(const std::string& text, std::size_t max = kMaxEchoedLength);

/// A number for a message: six significant digits ("1e+300", not the 301
/// digits of std::to_string), "nan" and "inf" as such.
std::string formatForMessage(double x);

}  // namespace kneewear
