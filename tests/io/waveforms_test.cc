#include "io/waveforms.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>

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

// A spreadsheet's CSV: a quoted header with a comma in it ("axial, N") and
// an escaped quote; the columns are read by their unquoted names.
TEST(Waveforms, QuotedCsvFieldsKeepTheirCommas) {
    const std::string rows = makeRows(1.0, ",");
    const std::string plain = writeTestFile("plain.csv", "time_s,flexion_deg,axial_N\n" + rows);
    const std::string quoted = writeTestFile("quoted.csv", "\"time_s\",\"flexion_deg\",\"axial, N \"\"load\"\"\"\n" + rows);
    const WaveformTable a = readWaveformTable(plain), b = readWaveformTable(quoted);
    ASSERT_EQ(b.columns.size(), 3u);
    EXPECT_EQ(b.columns[2], "axial, N \"load\"");
    EXPECT_EQ(b.data, a.data);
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
    // Issue 36.19 and 36.13: a column named twice is refused (a study names
    // the one it reads); a time of 1e300 is printed in six digits, not 301.
    const std::string twice = writeTestFile("twice.csv", "time_s,axial_N,axial_N\n0,1,2\n");
    expectInputError([&] { readWaveformTable(twice); }, {"twice.csv:1", "column 'axial_N' twice (columns 2 and 3)"});
    const std::string huge = writeTestFile("huge.csv", "time_s,flexion_deg,axial_N\n1e300,0,1\n");
    try {
        Waveforms(readWaveformTable(huge), WaveformTiming{"time_s", 1.0}, kChannels);
        ADD_FAILURE() << "a time of 1e300 s was taken";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("time starts at 1e+300 s"), std::string::npos) << e.what();
        EXPECT_LT(std::string(e.what()).size(), 400u) << e.what();
    }
    // Issue 36.14: a FIFO is refused, not read forever.
    const std::string fifo = kTmp + "/waves.fifo";
    std::filesystem::remove(fifo);
    ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
    expectInputError([&] { readWaveformTable(fifo); }, {"waves.fifo", "is not a regular file"});
}

}  // namespace kneewear

namespace kneewear {

// Issue 12: an in-vivo OpenSim file read as a new user has it.
TEST(Waveforms, UnitsScaleOffsetAndPercentTime) {
    // Time in percent 0..100, flexion in radians stored negative.
    std::ostringstream rows;
    rows << "pct\tknee\taxial_N\n";
    for (int i = 0; i <= 20; ++i) {
        const double u = i / 20.0;
        rows << 100 * u << '\t' << -0.3 * std::sin(SimTK::Pi * u) << '\t' << 500 + 100 * u * (1 - u) << '\n';
    }
    const std::string path = writeTestFile("invivo.sto", "in vivo\ninDegrees=no\nendheader\n" + rows.str());
    const WaveformTable table = readWaveformTable(path);
    ASSERT_TRUE(table.inDegrees.has_value());
    EXPECT_FALSE(*table.inDegrees);
    WaveformTiming timing{"pct", 1.2};
    timing.timeUnit = WaveformTimeUnit::PercentOfCycle;
    const std::vector<WaveformChannel> channels = {{"flexion", "knee", "rad", -1, 0.01}, {"axial", "axial_N", "N"}};
    const Waveforms w(table, timing, channels);
    // flexion(t) = -1 x (-0.3 sin(pi t / T)) + 0.01 rad at the run's t = 0.6 s (50 %).
    EXPECT_NEAR(w.get("flexion").calcValue(0.6), 0.31, 1e-12);
    EXPECT_NEAR(w.get("axial").calcValue(0.3), 500 + 100 * 0.25 * 0.75, 1e-9);
    // Seconds would read 100 "s" of a 1.2 s cycle: the gap names the time unit.
    expectInputError([&] { Waveforms(table, WaveformTiming{"pct", 1.2}, channels); }, {"gap of", "time_unit"});
    EXPECT_THROW(getWaveformUnitToSi("furlong"), std::invalid_argument);
    EXPECT_EQ(getWaveformQuantity("N m"), "torque");
}

TEST(Waveforms, PhaseShiftStartsTheCyclePartWayIn) {
    // w_shifted(t) = w(t + f T), at the knots and between them.
    const std::string csv = writeTestFile("w.csv", "time_s,flexion_deg,axial_N\n" + makeRows(1.0, ","));
    const WaveformTable table = readWaveformTable(csv);
    const Waveforms plain(table, WaveformTiming{"time_s", 1.0}, kChannels);
    WaveformTiming shifted{"time_s", 1.0};
    shifted.phaseShift = 0.35;
    const Waveforms w(table, shifted, kChannels);
    for (double t : {0.0, 0.05, 0.12, 0.5, 0.64, 0.65, 0.9})
        for (const char* name : {"flexion", "axial"})
            EXPECT_NEAR(w.get(name).calcValue(t), plain.get(name).calcValue(t + 0.35), 1e-9) << name << " " << t;
}

TEST(Waveforms, AnOpenCycleIsClosedOnlyWhenAskedAndReported) {
    // The in-vivo file ended its cycle at -0.093 but started at -0.0943.
    std::ostringstream rows;
    rows << "time_s,flexion_deg,axial_N\n";
    for (int i = 0; i <= 20; ++i) rows << i * 0.05 << ',' << (i == 20 ? -0.093 : -0.0943 + 0.001 * i * (20 - i)) << ",100\n";
    const WaveformTable table = readWaveformTable(writeTestFile("open.csv", rows.str()));
    expectInputError([&] { Waveforms(table, WaveformTiming{"time_s", 1.0}, kChannels); },
                     {"ends the cycle at -0.093", "starts at -0.0943", "close_cycle_percent"});
    WaveformTiming closing{"time_s", 1.0};
    closing.closingSpan = 0.1;
    std::vector<std::string> notes;
    const Waveforms w(table, closing, kChannels, &notes);
    ASSERT_EQ(notes.size(), 1u);
    EXPECT_NE(notes[0].find("flexion_deg' closed: a jump of -0.0013"), std::string::npos) << notes[0];
    // Rows before the last 10 % are untouched; the row at 0.95 s takes half the jump.
    const double deg = SimTK::Pi / 180;
    EXPECT_NEAR(w.get("flexion").calcValue(0.5), (-0.0943 + 0.001 * 10 * 10) * deg, 1e-12);
    EXPECT_NEAR(w.get("flexion").calcValue(0.95), (-0.0943 + 0.001 * 19 * 1 - 0.0013 / 2) * deg, 1e-12);
}

}  // namespace kneewear

namespace kneewear {

TEST(Waveforms, ACycleThatLooksOpenIsReported) {
    // No closing row and a last row far from the first: the spline's wrap
    // is a jump 12x the largest step between rows.
    std::ostringstream rows;
    rows << "time_s,flexion_deg,axial_N\n";
    for (int i = 0; i < 20; ++i) rows << i * 0.05 << ',' << 3 * i << ",100\n";
    std::vector<std::string> notes;
    Waveforms(readWaveformTable(writeTestFile("ramp.csv", rows.str())), WaveformTiming{"time_s", 1.0}, kChannels, &notes);
    ASSERT_EQ(notes.size(), 1u);
    EXPECT_NE(notes[0].find("'flexion_deg' jumps by 57"), std::string::npos) << notes[0];
    // A smooth periodic table says nothing.
    notes.clear();
    Waveforms(readWaveformTable(writeTestFile("w.csv", "time_s,flexion_deg,axial_N\n" + makeRows(0.95, ","))),
              WaveformTiming{"time_s", 1.0}, kChannels, &notes);
    EXPECT_TRUE(notes.empty());
}

}  // namespace kneewear
