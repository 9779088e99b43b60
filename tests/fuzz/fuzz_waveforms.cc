// libFuzzer: the waveform readers (CSV, .sto, .mot) and the checks and
// splines of Waveforms on any bytes.
#include "common/input_error.h"
#include "fuzz_input.h"
#include "io/waveforms.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string path = kneewear::fuzz::writeInput(data, size, {".csv", ".sto", ".mot"});
    if (path.empty()) return 0;
    try {
        const kneewear::WaveformTable table = kneewear::readWaveformTable(path);
        // Every column after the first as a channel over a 1 s cycle.
        std::vector<kneewear::WaveformChannel> channels;
        for (std::size_t c = 1; c < table.columns.size(); ++c) channels.push_back({table.columns[c], table.columns[c], "mm"});
        const kneewear::Waveforms w(table, {table.columns.front(), 1.0}, channels);
        for (const kneewear::WaveformChannel& c : channels) w.get(c.name).calcValue(0.37);
    } catch (const kneewear::InputError&) {
    }
    return 0;
}
