// Builds the ISO 14243-1 force-controlled station from a study: the implant,
// the four load-control waveforms, and the [station] restraint parameters
// (default.toml beside this file documents every field).
#pragma once

#include <string>
#include <vector>

#include "io/study.h"
#include "io/waveforms.h"
#include "iso14243/iso14243_station.h"

namespace kneewear {

/// The waveforms the station reads ([waveforms.columns] keys), with their
/// default columns and factors to SI: flexion (deg), axial (N), ap_force (N),
/// ie_torque (N m).
std::vector<WaveformChannel> getIso14243Inputs();

/// Station spec of `study` (rig "iso14243-1"). Throws InputError naming the
/// file and field on bad input.
Iso14243StationSpec makeIso14243StationSpec(const Study& study, std::vector<std::string>* warnings = nullptr);

}  // namespace kneewear
