// FNV-1a 64-bit hash: a checksum of checkpoint text and a fingerprint of
// input files' contents. Detects accidental change, not a forger (a forged
// checkpoint is validated field by field on reading).
#pragma once

#include <cstdint>
#include <string>

namespace kneewear {

/// Continues hash `h` (start: kFnv1aOffset) over `size` bytes.
constexpr std::uint64_t kFnv1aOffset = 14695981039346656037ULL;
inline std::uint64_t updateFnv1a(std::uint64_t h, const char* data, std::size_t size) {
    for (std::size_t i = 0; i < size; ++i) {
        h ^= static_cast<unsigned char>(data[i]);
        h *= 1099511628211ULL;
    }
    return h;
}

/// 16 lowercase hex digits.
std::string formatHex64(std::uint64_t h);

/// FNV-1a of `text` as 16 hex digits.
inline std::string calcFnv1aHex(const std::string& text) {
    return formatHex64(updateFnv1a(kFnv1aOffset, text.data(), text.size()));
}

/// FNV-1a of a file's bytes as 16 hex digits. Throws InputError naming the
/// file if it cannot be read.
std::string calcFileFnv1aHex(const std::string& path);

}  // namespace kneewear
