// Building blocks for simulator-machine rigs: drive one mobilizer axis from
// a periodic waveform.
//
//   WaveformMotion         motion-controlled axis: q(t) = w(t), with exact
//                          qdot and qddot from the spline (Motion::Custom)
//   WaveformMobilityForce  load-controlled axis: generalized force
//                          f(t) = w(t) on one mobility (Force::Custom)
//
// Waveforms are in SI (rad, m, N, N m) as the mobility's q or force is.
#pragma once

#include "common/simbody.h"
#include "io/periodic_spline.h"

namespace kneewear {

/// Prescribes the single q of a 1-dof mobilizer (Pin, Slider) as w(t).
class WaveformMotion : public SimTK::Motion::Custom {
public:
    WaveformMotion(SimTK::MobilizedBody& mobod, PeriodicSpline waveform);
};

/// Applies f(t) = w(t) to mobility `whichU` of `mobod` (N for a slider, N m for a pin).
class WaveformMobilityForce : public SimTK::Force::Custom {
public:
    WaveformMobilityForce(SimTK::GeneralForceSubsystem& forces, const SimTK::MobilizedBody& mobod,
                          int whichU, PeriodicSpline waveform);
};

}  // namespace kneewear
