#include "io/waveforms.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "common/input_error.h"
#include "common/test_helpers.h"
#include "common/simbody.h"

namespace kneewear {

using testing::expectInputError;
using testing::kTmp;
using testing::writeTestFile;
namespace {



const std::vector<WaveformChannel> kChannels = {{"flexion", "flexion_deg", "deg"}, {"axial", "axial_N", "N"}};

// Rows t = 0, 0.05, ..., `last` of (t, 20 sin(pi t), 100 + 300 t (1 - t)) joined by `sep`.
std::string makeRows(double last, const char* sep, bool close = true) {
    std::ostringstream rows;
    for (int i = 0; i * 0.05 <= last + 1e-9; ++i) {
        const double t = i * 0.05, u = close ? t : 0.3 * t;
        rows << t << sep << 20 * std::sin(SimTK::Pi * u) << sep << 100 + 300 * u * (1 - u) << '\n';
    }
    return rows.str();
}

}  // namespace

TEST(Waveforms, CsvAndStoGiveTheSameSplinesInSi) {
    // The CSV closes the cycle with a row at t = 1 s; the .sto stops at 0.95 s.
    const std::string csv = writeTestFile("w.csv", "# comment\ntime_s,flexion_deg,axial_N\n" + makeRows(1.0, ","));
    const std::string sto = writeTestFile("w.sto", "waveforms\nversion=1\ninDegrees=yes\nendheader\ntime_s\tflexion_deg\taxial_N\n" +
                                                   makeRows(0.95, "\t"));
    const Waveforms a(readWaveformTable(csv), WaveformTiming{"time_s", 1.0}, kChannels);
    const Waveforms b(readWaveformTable(sto), WaveformTiming{"time_s", 1.0}, kChannels);
    EXPECT_NEAR(a.get("flexion").calcValue(0.5), 20 * SimTK::Pi / 180, 1e-12);  // degrees to radians
    EXPECT_NEAR(a.get("axial").calcValue(0.3), 100 + 300 * 0.3 * 0.7, 1e-9);
    for (double t : {0.1, 0.6, 0.95})
        EXPECT_NEAR(a.get("flexion").calcValue(t), b.get("flexion").calcValue(t), 1e-15);
}

TEST(Waveforms, BadFilesAreClearErrors) {
    expectInputError([] { readWaveformTable(kTmp + "/missing.csv"); }, {"missing.csv", "cannot be opened"});
    const std::string nan = writeTestFile("nan.csv", "time_s,flexion_deg,axial_N\n0,0,1\n0.5,nan,2\n");
    expectInputError([&] { readWaveformTable(nan); }, {"nan.csv:3", "flexion_deg", "nan"});
    const std::string gap = writeTestFile("gap.csv", "time_s,flexion_deg,axial_N\n0,0,1\n0.5,,2\n");
    expectInputError([&] { readWaveformTable(gap); }, {"gap.csv:3", "flexion_deg", "not a number"});
    const std::string back = writeTestFile("back.csv", "time_s,flexion_deg,axial_N\n0,0,1\n0.05,1,2\n0.04,1,2\n0.1,3,3\n");
    expectInputError([&] { Waveforms(readWaveformTable(back), WaveformTiming{"time_s", 1.0}, kChannels); },
                     {"back.csv", "time does not increase"});
    const std::string sparse = writeTestFile("sparse.csv", "time_s,flexion_deg,axial_N\n0,0,1\n0.5,1,2\n0.6,1,2\n");
    expectInputError([&] { Waveforms(readWaveformTable(sparse), WaveformTiming{"time_s", 1.0}, kChannels); },
                     {"sparse.csv", "gap of"});
    // Found by fuzzing: rows covering only part of the cycle (here its first
    // tenth) reached the spline with too few samples.
    const std::string part = writeTestFile("part.csv", "time_s,flexion_deg,axial_N\n0,0,1\n0.05,1,2\n0.1,1,2\n");
    expectInputError([&] { Waveforms(readWaveformTable(part), WaveformTiming{"time_s", 1.0}, kChannels); },
                     {"part.csv", "from the last row (t = 0.1", "to the cycle's end"});
    const std::string late = writeTestFile("late.csv", "time_s,flexion_deg,axial_N\n2e57,0,1\n");
    expectInputError([&] { Waveforms(readWaveformTable(late), WaveformTiming{"time_s", 1.0}, kChannels); },
                     {"late.csv", "time starts at", "double precision"});
    const std::string cols = writeTestFile("cols.csv", "time_s,knee_angle,axial_N\n" + makeRows(0.95, ","));
    expectInputError([&] { Waveforms(readWaveformTable(cols), WaveformTiming{"time_s", 1.0}, kChannels); },
                     {"cols.csv", "no column 'flexion_deg'", "knee_angle"});
    const std::string open = writeTestFile("open.csv", "time_s,flexion_deg,axial_N\n" + makeRows(1.0, ",", false));
    expectInputError([&] { Waveforms(readWaveformTable(open), WaveformTiming{"time_s", 1.0}, kChannels); },
                     {"open.csv", "ends the cycle"});
}

}  // namespace kneewear
