// The tibial side of a knee-simulator station: five 1-dof axes in chain
// order from ground, each a Simbody mobilizer along or about a ground axis
// (x anterior, y medial-lateral, z superior):
//   ap  Slider along x     ml  Slider along y     si  Slider along z
//   ie  Pin about z        vv  Pin about x (at the insert origin)
// Shared by the AMTI and ISO 14243-1 stations so one implant study runs on both,
// with the femoral side's flexion axis.
//
// The machine's axes are ground's, whatever the components' poses: a pose
// with a rotation (a femoral component mounted in 3 deg of varus, an insert
// on a 5 deg posterior slope) turns the component on its fixture, never the
// actuators. Only the poses' origins place the axes: the flexion axis
// through X_GF0's origin, the tibial axes through X_GI0's.
#pragma once

#include "common/simbody.h"

namespace kneewear {

enum class TibialAxis { Ap = 0, Ml, Si, Ie, Vv };
constexpr int kNumTibialAxes = 5;

/// "ap", "ml", "si", "ie", "vv".
const char* getName(TibialAxis axis);
/// ie and vv are Pins (rad, N m); the others Sliders (m, N).
bool isRotational(TibialAxis axis);

/// Adds `axis` as the child of `parent` carrying `body`. The first axis (ap,
/// on ground) sits at X_GI0's origin, the others at their parent's origin,
/// all along or about ground axes; the last (vv) carries the insert, whose
/// frame I is at X_GI0 with every axis at zero.
SimTK::MobilizedBody addTibialAxis(SimTK::MobilizedBody& parent, TibialAxis axis, const SimTK::Transform& X_GI0,
                                   const SimTK::Body& body);

/// The femoral component on a Pin about ground's -y (knee flexion positive)
/// through X_GF0's origin; its frame F is at X_GF0 at zero flexion.
SimTK::MobilizedBody::Pin addFlexionAxis(SimTK::MobilizedBody& ground, const SimTK::Transform& X_GF0,
                                         const SimTK::Body& body);

}  // namespace kneewear
