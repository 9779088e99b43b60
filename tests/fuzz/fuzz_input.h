// Shared by the fuzz targets: the input as a file, the first byte choosing
// which format (extension) it is read as.
#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <initializer_list>
#include <set>
#include <string>

namespace kneewear::fuzz {

/// The files this process wrote, removed when it exits (libFuzzer ends a
/// -max_total_time run with exit()): each run used to leave one per
/// extension in /tmp. A crash keeps them; libFuzzer saves its input anyway.
class InputFiles {
public:
    static InputFiles& get() {
        static InputFiles files;
        return files;
    }
    void add(const std::string& path) { m_paths.insert(path); }
    ~InputFiles() {
        for (const std::string& path : m_paths) std::remove(path.c_str());
    }

private:
    InputFiles() = default;
    std::set<std::string> m_paths;
};

/// Writes data[1..] to a per-process file named with one of `extensions`
/// (picked by data[0]) and returns its path; "" for an empty input.
inline std::string writeInput(const std::uint8_t* data, std::size_t size,
                              std::initializer_list<const char*> extensions) {
    if (size == 0) return "";
    const char* ext = *(extensions.begin() + data[0] % extensions.size());
    const std::string path = "/tmp/kneewear_fuzz_" + std::to_string(getpid()) + ext;
    InputFiles::get().add(path);
    std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(data + 1), size - 1);
    return path;
}

}  // namespace kneewear::fuzz
