// libFuzzer: the study parser (TOML via toml++, JSON via nlohmann) and its
// field checks on any bytes.
#include "common/input_error.h"
#include "fuzz_input.h"
#include "io/study.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string path = kneewear::fuzz::writeInput(data, size, {".toml", ".json"});
    if (path.empty()) return 0;
    try {
        kneewear::describeStudy(kneewear::readStudy(path));
    } catch (const kneewear::InputError&) {
    }
    return 0;
}
