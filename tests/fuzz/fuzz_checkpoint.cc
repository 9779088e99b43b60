// libFuzzer: the checkpoint reader on any bytes, against a run of 3
// elements and 2 measure records (one region and the total) over 1 Mc.
// A forged file needs the right checksum to reach the field checks, so the
// seeds are valid checkpoints and the fuzzer's mutations of them; the
// checksum is recomputed for half of the inputs (first byte odd) so field
// checks see forged values too.
#include <nlohmann/json.hpp>

#include "common/fnv1a.h"
#include "common/input_error.h"
#include "fuzz_input.h"
#include "driver/checkpoint.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::string path = kneewear::fuzz::writeInput(data, size, {".json", ".forged.json"});
    if (path.empty()) return 0;
    if (data[0] % 2 == 1) {  // forge: recompute the checksum of what parsed
        nlohmann::json j = nlohmann::json::parse(data + 1, data + size, nullptr, false);
        if (j.is_object()) {
            j.erase("checksum");
            j["checksum"] = kneewear::calcFnv1aHex(j.dump());
            std::ofstream(path) << j.dump();
        }
    }
    try {
        kneewear::readCheckpoint(path, {3, 2, 1e6});
    } catch (const kneewear::InputError&) {
    }
    return 0;
}
