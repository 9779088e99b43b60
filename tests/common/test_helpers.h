// Helpers shared by the test suites.
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <string>
#include <utility>
#include <vector>

#include "common/input_error.h"
#include "damage/damage_analysis.h"

namespace kneewear::testing {

/// Folder for files the tests write.
inline const std::string kTmp = KNEEWEAR_TEST_TMP;

/// A folder of the running test's own, ROOT/Suite.Test (created), so tests
/// run in parallel (ctest -j) never share a file. ROOT is kTmp, or
/// $KNEEWEAR_TEST_ROOT for a ctest that reruns a test beside its own run.
inline std::string getTestDirectory() {
    const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
    const char* root = std::getenv("KNEEWEAR_TEST_ROOT");
    const std::string base = root && *root ? std::string(root) : kTmp;
    const std::string dir =
        info ? base + "/" + info->test_suite_name() + "." + info->name() : base + "/no_test";
    std::filesystem::create_directories(dir);
    return dir;
}

/// Writes `text` to getTestDirectory()/name and returns the path.
inline std::string writeTestFile(const std::string& name, const std::string& text) {
    const std::string path = getTestDirectory() + "/" + name;
    std::ofstream(path) << text;
    return path;
}

/// One cycle's loading with only the Archard integrals W_e (Pa m) and mean
/// pressures (Pa) set: no cross-shear or sliding terms. T in s.
inline CycleLoading makeCycleLoading(std::vector<double> archardIntegral, std::vector<double> meanPressure,
                                     double cycleDuration = 1.0) {
    CycleLoading loading;
    loading.cycleDuration = cycleDuration;
    loading.archardIntegral = std::move(archardIntegral);
    loading.meanPressure = std::move(meanPressure);
    return loading;
}

/// Expects `f` to throw InputError whose message contains every one of `parts`.
template <class F>
void expectInputError(F f, std::initializer_list<std::string> parts) {
    try {
        f();
        FAIL() << "expected InputError";
    } catch (const InputError& e) {
        const std::string what = e.what();
        for (const std::string& p : parts)
            EXPECT_NE(what.find(p), std::string::npos) << "missing '" << p << "' in: " << what;
    }
}

}  // namespace kneewear::testing
