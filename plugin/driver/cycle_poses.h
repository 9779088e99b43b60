// Small value types a rig hands the driver and the machine's solver hands a
// rig: a frame's named outputs and a cycle's equilibrium poses.
#pragma once

#include <string>
#include <vector>

namespace kneewear {

/// One per-frame output of a rig; the name carries the unit ("ap_mm").
struct FrameOutput {
    std::string name;
    double value = 0;
};

/// A quasi-static rig's unknown axes (those its solver finds) in equilibrium
/// at each frame of a cycle and one period on (m or rad):
/// q[i * numUnknowns + k] is axis k at frame i, i = 0..numFrames. The next
/// simulation's cycle starts from them.
struct CyclePoses {
    int numFrames = 0;
    int numUnknowns = 0;
    std::vector<double> q;
};

}  // namespace kneewear
