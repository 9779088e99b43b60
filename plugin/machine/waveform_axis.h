// Building blocks for simulator-machine rigs: drive one mobilizer axis.
//
//   WaveformMotion         motion-controlled axis following a periodic
//                          input: q(t) = w(t), with exact qdot and qddot
//                          from the spline (Motion::Custom). For axes that
//                          return to their start every cycle (knee flexion,
//                          AP, IE).
//   RampMotion             motion-controlled axis moving one way at constant
//                          speed: q(t) = q0 + rate t, qdot = rate, qddot = 0
//                          (Motion::Custom). For a turning disc or a linear
//                          track whose position itself must be prescribed (a
//                          quasi-static frame at time t is then exact).
//                          Simbody's Motion::Steady prescribes only the speed
//                          (q integrates in a dynamic analysis): enough when
//                          the rig sets q per frame itself, as
//                          examples/out_of_tree_rig does.
//   WaveformMobilityForce  load-controlled axis: generalized force
//                          f(t) = s w(t) on one mobility (Force::Custom);
//                          s = 1, or e.g. a moment arm that turns a force
//                          waveform into the moment of an offset load line
//
// Waveforms are in SI (rad, m, N, N m) as the mobility's q or force is.
#pragma once

#include "common/simbody.h"
#include "numerics/periodic_spline.h"

namespace kneewear {

/// Prescribes the single q of a 1-dof mobilizer (Pin, Slider) as w(t).
class WaveformMotion : public SimTK::Motion::Custom {
public:
    WaveformMotion(SimTK::MobilizedBody& mobod, PeriodicSpline waveform);
};

/// Prescribes the single q of a 1-dof mobilizer as q0 + rate t (rad or m;
/// rate in rad/s or m/s).
class RampMotion : public SimTK::Motion::Custom {
public:
    RampMotion(SimTK::MobilizedBody& mobod, double q0, double rate);
};

/// Applies f(t) = scale w(t) to mobility `whichU` of `mobod` (N for a
/// slider, N m for a pin).
class WaveformMobilityForce : public SimTK::Force::Custom {
public:
    WaveformMobilityForce(SimTK::GeneralForceSubsystem& forces, const SimTK::MobilizedBody& mobod,
                          int whichU, PeriodicSpline waveform, double scale = 1);
};

}  // namespace kneewear
