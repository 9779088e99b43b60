#include "common/message_text.h"

namespace kneewear {

std::string shortenForMessage(const std::string& text, std::size_t max) {
    if (text.size() <= max) return text;
    const std::size_t head = max * 2 / 3, tail = max - head;
    return text.substr(0, head) + "... (" + std::to_string(text.size()) + " characters) ..." +
           text.substr(text.size() - tail);
}

}  // namespace kneewear
