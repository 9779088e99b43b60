// The tibial side of a knee-simulator station: five 1-dof axes in chain
// order from ground, each a Simbody mobilizer along or about a ground axis
// (x anterior, y medial-lateral, z superior):
//   ap  Slider along x     ml  Slider along y     si  Slider along z
//   ie  Pin about z        vv  Pin about x (at the insert origin)
// Shared by the AMTI and ISO 14243-1 stations so one implant study runs on both.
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
/// on ground) sits at X_GI0, the insert frame's pose with every axis at zero;
/// the others sit at their parent's origin.
SimTK::MobilizedBody addTibialAxis(SimTK::MobilizedBody& parent, TibialAxis axis, const SimTK::Transform& X_GI0,
                                   const SimTK::Body& body);

}  // namespace kneewear
