// Builds the AMTI station from a study: loads the implant meshes (and the
// backing for thickness), the waveforms, and the [station]: each tibial
// axis's control (displacement control by default: ap and ie motion, si
// load, ml and vv free), carriage mass, damping and spring, and the axial
// force line's medial offset (default.toml beside this file shows every
// field).
#pragma once

#include <string>
#include <vector>

#include "amti/amti_station.h"
#include "io/study.h"
#include "io/waveforms.h"

namespace kneewear {

/// The waveforms the AMTI station reads ([waveforms.columns] keys) for the
/// given axis controls, with their default columns and units: flexion
/// (deg); per motion axis ap, ml, si (mm), ie, vv (deg); per load axis
/// ap_force, ml_force, axial (N), ie_torque, vv_torque (N m).
std::vector<WaveformChannel> getAmtiInputs(const std::array<AxisControl, kNumAmtiAxes>& controls);
/// Those of displacement control: flexion, ap, ie, axial.
std::vector<WaveformChannel> getAmtiInputs();

/// Station spec of `study` (rig "amti"). Mesh warnings are appended to
/// `warnings`. Throws InputError naming the file and field on bad input.
AmtiStationSpec makeAmtiStationSpec(const Study& study, std::vector<std::string>* warnings = nullptr);

}  // namespace kneewear
