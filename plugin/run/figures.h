// Figures of a run, by the plotting scripts shipped in the data directory.
#pragma once

#include <string>

namespace kneewear {

/// Runs /usr/bin/python3 on scripts/`script` (in getDataDirectory()) with
/// `outDir` as its argument, without a shell. Throws std::runtime_error with
/// the script's exit status and the end of its output if it fails.
void makeFigures(const std::string& script, const std::string& outDir);

}  // namespace kneewear
