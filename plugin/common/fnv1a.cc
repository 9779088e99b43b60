#include "common/fnv1a.h"

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "common/input_error.h"

namespace kneewear {

std::string formatHex64(std::uint64_t h) {
    char hex[17];
    std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
    return hex;
}

std::string calcFileFnv1aHex(const std::string& path) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec))  // a FIFO would block here
        throw InputError(path, "is not a regular file, so its contents cannot be fingerprinted", "Name a file");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path, "cannot be read to fingerprint its contents", "Check the path and permissions");
    std::uint64_t h = kFnv1aOffset;
    char buffer[1 << 16];
    while (in) {
        in.read(buffer, sizeof buffer);
        h = updateFnv1a(h, buffer, static_cast<std::size_t>(in.gcount()));
    }
    if (in.bad()) throw InputError(path, "read failed while fingerprinting its contents", "Check the file");
    return formatHex64(h);
}

}  // namespace kneewear
