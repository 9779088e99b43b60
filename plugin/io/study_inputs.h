// What a rig reads from a study besides its [station]: the implant (meshes,
// layer thickness, poses, material, medial/lateral regions) and its
// waveforms. Shared by every knee rig so each reports bad input alike.
#pragma once

#include <string>
#include <vector>

#include "io/study.h"
#include "io/waveforms.h"
#include "machine/knee_implant.h"

namespace kneewear {

/// The [implant] of a study in SI: loads the meshes (and the backing for
/// thickness); regions "medial" and "lateral" split by the insert's y = 0 plane. Mesh warnings are
/// appended to `warnings`. Throws InputError naming the file and field.
KneeImplant loadKneeImplant(const Study& study, std::vector<std::string>* warnings = nullptr);

/// The rig's waveforms: `inputs` are the channels it reads, each with its
/// default column and factor to SI; [waveforms.columns] may rename any of
/// them. Throws InputError for a column key the rig does not read (listing
/// the ones it does) and for every Waveforms check.
Waveforms readStudyWaveforms(const Study& study, std::vector<WaveformChannel> inputs);

/// Throws InputError when channel `name` (a compressive force, N) is <= 0
/// anywhere in the cycle, spline overshoot of a too-coarse table included:
/// the contact cannot pull.
void checkCompressive(const Waveforms& waveforms, const std::string& name);

}  // namespace kneewear
