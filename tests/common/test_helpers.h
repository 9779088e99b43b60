// Helpers shared by the test suites.
#pragma once

#include <gtest/gtest.h>

#include <fstream>
#include <initializer_list>
#include <string>

#include "common/input_error.h"

namespace kneewear::testing {

/// Folder for files the tests write.
inline const std::string kTmp = KNEEWEAR_TEST_TMP;

/// Writes `text` to kTmp/name and returns the path.
inline std::string writeTestFile(const std::string& name, const std::string& text) {
    const std::string path = kTmp + "/" + name;
    std::ofstream(path) << text;
    return path;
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
