// Which kneewear this is, and where its shipped files are: the plotting scripts, the rigs'
// example studies and waveforms, the default implant meshes. The same
// layout (scripts/, rigs/, meshes/) in the source tree and, after
// `cmake --install`, in <prefix>/share/kneewear, so a study's relative paths
// resolve in both.
#pragma once

#include <string>

namespace kneewear {

/// The project version, e.g. "0.1.0" (CMake's project(VERSION)).
const char* getVersion();

/// The first of these that holds scripts/plot_knee.py: $KNEEWEAR_DATA_DIR;
/// ../share/kneewear beside the running executable (an installed, possibly
/// relocated command, or the build tree's); ../share/kneewear beside the
/// loaded libkneewear (a program of a user's own linking the installed
/// library); otherwise the install prefix's share/kneewear configured at
/// build time.
std::string getDataDirectory();

}  // namespace kneewear
