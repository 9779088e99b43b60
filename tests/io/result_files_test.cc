#include "io/result_files.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "common/test_helpers.h"
#include "io/waveforms.h"
#include "mesh/mesh_generators.h"

namespace kneewear {

TEST(ResultFiles, VtpPvdAndStoAreWellFormed) {
    const std::string dir = testing::getTestDirectory();
    const SurfaceMesh m = makeRectangleMesh(0.02, 0.01, 4, 2);  // 16 triangles
    std::vector<double> depth(16);
    for (int e = 0; e < 16; ++e) depth[e] = 0.01 * e;
    // read_vtp.py (ctest vtp_reads_back_in_vtk) opens this file with VTK's
    // XML reader and checks 16 cells, 15 points and these values.
    writeVtp(dir + "/result_files_test.vtp", m, {{"damage_depth_mm", depth}});
    writePvd(dir + "/result_files_test.pvd", {{0.25, "result_files_test.vtp"}});
    std::stringstream pvd;
    pvd << std::ifstream(dir + "/result_files_test.pvd").rdbuf();
    EXPECT_NE(pvd.str().find("timestep=\"0.25\""), std::string::npos);
    // The .sto reads back through kneewear's own OpenSim reader.
    writeStoAndCsv(dir + "/result_files_test", "frames", {{"time", {0, 0.5}}, {"flexion_deg", {1, 2}}});
    const WaveformTable sto = readWaveformTable(dir + "/result_files_test.sto");
    const WaveformTable csv = readWaveformTable(dir + "/result_files_test.csv");
    ASSERT_EQ(sto.columns, csv.columns);
    EXPECT_EQ(sto.data[1], (std::vector<double>{1, 2}));
    EXPECT_EQ(csv.data[0], (std::vector<double>{0, 0.5}));
}

TEST(ResultFiles, AVtpsCellArraysReadBack) {
    const std::string path = testing::getTestDirectory() + "/arrays.vtp";
    const SurfaceMesh m = makeRectangleMesh(0.02, 0.01, 4, 2);
    std::vector<double> wear(16), creep(16);
    for (int e = 0; e < 16; ++e) wear[e] = 1e-3 * e + 1.0 / 3, creep[e] = -2.5e-7 * e;
    writeVtp(path, m, {{"wear_depth_mm", wear}, {"creep_depth_mm", creep}});
    const std::vector<double> w = readVtpCellArray(path, "wear_depth_mm", 16), c = readVtpCellArray(path, "creep_depth_mm", 16);
    for (int e = 0; e < 16; ++e) {
        EXPECT_NEAR(w[e], wear[e], 1e-9 * std::abs(wear[e]));  // written to 9 digits
        EXPECT_NEAR(c[e], creep[e], 1e-9 * std::abs(creep[e]) + 1e-300);
    }
    testing::expectInputError([&] { readVtpCellArray(path, "damage_depth_mm", 16); }, {"arrays.vtp", "no array 'damage_depth_mm'"});
    testing::expectInputError([&] { readVtpCellArray(path, "wear_depth_mm", 17); }, {"has 16 values, not 17"});
}

}  // namespace kneewear
