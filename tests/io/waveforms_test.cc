#include "io/waveforms.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "common/input_error.h"

namespace kneewear {
namespace {

const std::string kTmp = KNEEWEAR_TEST_TMP;

std::string writeFile(const std::string& name, const std::string& text) {
    const std::string path = kTmp + "/" + name;
    std::ofstream(path) << text;
    return path;
}

template <class F>
void expectInputError(F f, std::initializer_list<std::string> parts) {
    try {
        f();
        FAIL() << "expected InputError";
    } catch (const InputError& e) {
        for (const std::string& p : parts)
            EXPECT_NE(std::string(e.what()).find(p), std::string::npos) << "missing '" << p << "' in " << e.what();
    }
}

const std::vector<WaveformChannel> kChannels = {{"flexion", "flexion_deg", SimTK::Pi / 180}, {"axial", "axial_N", 1}};

}  // namespace

TEST(Waveforms, CsvAndStoGiveTheSameSplinesInSi) {
    const std::string csv = writeFile("w.csv",
                                      "# comment\ntime_s,flexion_deg,axial_N\n0,0,100\n0.25,10,400\n0.5,20,100\n"
                                      "0.75,10,50\n1.0,0,100\n");
    const std::string sto = writeFile("w.sto",
                                      "waveforms\nversion=1\ninDegrees=yes\nendheader\ntime_s\tflexion_deg\taxial_N\n"
                                      "0\t0\t100\n0.25\t10\t400\n0.5\t20\t100\n0.75\t10\t50\n");
    const Waveforms a(readWaveformTable(csv), "time_s", kChannels, 1.0);
    const Waveforms b(readWaveformTable(sto), "time_s", kChannels, 1.0);
    EXPECT_NEAR(a.get("flexion").calcValue(0.5), 20 * SimTK::Pi / 180, 1e-15);
    EXPECT_NEAR(a.get("axial").calcValue(0.25), 400, 1e-12);
    for (double t : {0.1, 0.6, 0.95})
        EXPECT_NEAR(a.get("flexion").calcValue(t), b.get("flexion").calcValue(t), 1e-15);
}

TEST(Waveforms, BadFilesAreClearErrors) {
    expectInputError([] { readWaveformTable(kTmp + "/missing.csv"); }, {"missing.csv", "cannot be opened"});
    const std::string nan = writeFile("nan.csv", "time_s,flexion_deg,axial_N\n0,0,1\n0.5,nan,2\n");
    expectInputError([&] { readWaveformTable(nan); }, {"nan.csv:3", "flexion_deg", "nan"});
    const std::string gap = writeFile("gap.csv", "time_s,flexion_deg,axial_N\n0,0,1\n0.5,,2\n");
    expectInputError([&] { readWaveformTable(gap); }, {"gap.csv:3", "flexion_deg", "not a number"});
    const std::string back = writeFile("back.csv", "time_s,flexion_deg,axial_N\n0,0,1\n0.05,1,2\n0.04,1,2\n0.1,3,3\n");
    expectInputError([&] { Waveforms(readWaveformTable(back), "time_s", kChannels, 1.0); },
                     {"back.csv", "time does not increase"});
    const std::string sparse = writeFile("sparse.csv", "time_s,flexion_deg,axial_N\n0,0,1\n0.5,1,2\n0.6,1,2\n");
    expectInputError([&] { Waveforms(readWaveformTable(sparse), "time_s", kChannels, 1.0); },
                     {"sparse.csv", "gap of"});
    const std::string cols = writeFile("cols.csv", "time_s,knee_angle,axial_N\n0,0,1\n0.05,1,2\n0.1,1,2\n");
    expectInputError([&] { Waveforms(readWaveformTable(cols), "time_s", kChannels, 0.15); },
                     {"cols.csv", "no column 'flexion_deg'", "knee_angle"});
    const std::string open = writeFile("open.csv", "time_s,flexion_deg,axial_N\n0,0,1\n0.05,1,2\n0.1,1,2\n0.15,5,3\n");
    expectInputError([&] { Waveforms(readWaveformTable(open), "time_s", kChannels, 0.15); },
                     {"open.csv", "ends the cycle"});
}

}  // namespace kneewear
