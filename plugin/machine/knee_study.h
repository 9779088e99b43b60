// A knee study's [implant] as the knee stations use it: the meshes placed
// in their component frames, the layer thickness, the flexion axis, the
// material and the medial and lateral regions (machine/knee_implant.h).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "io/study.h"
#include "machine/knee_implant.h"
#include "mesh/flexion_axis.h"

namespace kneewear {

/// The [implant] of a study in SI: loads the meshes and places each in its
/// component frame (femoral_frame, insert_frame); measures the thickness
/// against the backing (open underside or closed insert solid, with the
/// study's fallback and minimum thickness); puts the femoral frame F on the
/// flexion axis when one is given or fitted (its fit is returned in
/// `fittedAxis`); regions "medial" and "lateral" split by the insert's y = 0
/// plane by the study's side. Mesh and thickness warnings are appended to
/// `warnings`. Throws InputError naming the file and field.
KneeImplant loadKneeImplant(const Study& study, std::vector<std::string>* warnings = nullptr,
                            std::optional<FlexionAxisFit>* fittedAxis = nullptr);

}  // namespace kneewear
