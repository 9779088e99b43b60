#include "common/message_text.h"

#include <cstdio>

namespace kneewear {

std::string formatForMessage(double x) {
    char text[32];
    std::snprintf(text, sizeof text, "%.6g", x);
    return text;
}

std::string shortenForMessage(const std::string& text, std::size_t max) {
    if (text.size() <= max) return text;
    const std::size_t head = max * 2 / 3, tail = max - head;
    return text.substr(0, head) + "... (" + std::to_string(text.size()) + " characters) ..." +
           text.substr(text.size() - tail);
}

}  // namespace kneewear
