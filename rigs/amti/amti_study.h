// Builds the AMTI station from a study: loads the implant meshes (and the
// backing for thickness), the waveforms, and sets displacement control.
#pragma once

#include <string>
#include <vector>

#include "amti/amti_station.h"
#include "io/study.h"
#include "io/waveforms.h"

namespace kneewear {

/// The waveforms the AMTI station reads ([waveforms.columns] keys), with
/// their default columns and factors to SI: flexion (deg), ap (mm), ie (deg),
/// axial (N).
std::vector<WaveformChannel> getAmtiInputs();

/// Station spec of `study` (rig "amti"). Mesh warnings are appended to
/// `warnings`. Throws InputError naming the file and field on bad input.
AmtiStationSpec makeAmtiStationSpec(const Study& study, std::vector<std::string>* warnings = nullptr);

}  // namespace kneewear
