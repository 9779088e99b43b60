// The interface a simulator-machine model implements for the damage driver.
//
// A rig owns its Simbody system and the DamageField its contact element
// reads. The driver never touches Simbody directly: it asks the rig for the
// static pose (step 1), one cycle of frames (step 2), and reads the contact
// outputs at those frames (step 3) to compute and commit damage (steps 4-5).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "contact/elastic_foundation_contact.h"
#include "damage/damage_field.h"
#include "driver/cycle_poses.h"

namespace kneewear {

class Rig {
public:
    virtual ~Rig() = default;

    /// Short name, e.g. "cylinder-on-plate".
    virtual std::string getName() const = 0;
    /// The contact element whose layer wears.
    virtual const ElasticFoundationContact& getContact() const = 0;
    /// The damage field the contact reads; the driver commits to it.
    virtual DamageField& updDamageField() = 0;
    /// Duration of one load/motion cycle (s).
    virtual double getCycleDuration() const = 0;

    /// Static analysis: the pose of the free axes in equilibrium under the
    /// initial loads, with the current damage. Must not depend on earlier
    /// calls (a resumed run starts fresh), only on the committed damage.
    virtual SimTK::State findStaticPose() = 0;

    /// Forward analysis over exactly one cycle from `start`: the states
    /// realized to Velocity at t_i = t_start + i T / n, i = 0..n-1. (A copy
    /// of a State must be realized again before its cache is read.) A rig
    /// may start its solves from its last cycle's poses (getLastCyclePoses),
    /// and then depends on earlier calls only through them.
    virtual std::vector<SimTK::State> simulateCycle(const SimTK::State& start, int numFrames) = 0;

    /// The poses the last simulateCycle ended at, which the next one starts
    /// from (empty: the rig keeps none). The driver checkpoints them and, on
    /// resume, gives them back (setLastCyclePoses) so that a resumed run
    /// repeats an uninterrupted one to the bit.
    virtual CyclePoses getLastCyclePoses() const { return {}; }
    /// Sets what the next simulateCycle starts from; poses that do not fit
    /// the rig's cycle (another frame count) leave it to its own start.
    virtual void setLastCyclePoses(CyclePoses poses) { (void)poses; }

    /// What the rig reports at a frame besides the contact (kinematics,
    /// applied loads), in SI or the unit its name states; the same names in
    /// the same order at every frame. `s` is realized to Velocity.
    virtual std::vector<FrameOutput> calcFrameOutputs(const SimTK::State& s) const {
        (void)s;
        return {};
    }
};

/// A quasi-static rig's cycle, frame by frame: each frame a copy of `start`
/// at t_i = t_start + i T / n, i = 0..n-1, that `solveFrame` poses (sets the
/// prescribed motion at that time and solves the equilibrium). T (s) is the
/// cycle duration.
inline std::vector<SimTK::State> solveCycleFrames(const SimTK::State& start, int numFrames, double T,
                                                  const std::function<void(SimTK::State&)>& solveFrame) {
    std::vector<SimTK::State> frames;
    frames.reserve(numFrames);
    for (int i = 0; i < numFrames; ++i) {
        SimTK::State s = start;
        s.updTime() = start.getTime() + i * T / numFrames;
        solveFrame(s);
        frames.push_back(std::move(s));
    }
    return frames;
}

}  // namespace kneewear
