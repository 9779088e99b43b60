// A knee study's [implant] as the knee stations use it: the meshes placed
// in their component frames, the layer thickness, the flexion axis, the
// material and the medial and lateral regions (machine/knee_implant.h).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "io/study.h"
#include "io/study_inputs.h"
#include "machine/knee_implant.h"
#include "machine/relative_kinematics.h"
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

/// The insert's "medial" and "lateral" regions: split by its y = 0 plane,
/// medial at -y for a left knee and at +y for a right.
ContactRegions makeCondyleRegions(const Study& study, const SurfaceMesh& insertInI);

/// A knee rig's waveforms and, when the study gives the femur's pose in the
/// insert, that measured motion.
struct KneeWaveforms {
    Waveforms waveforms;
    std::shared_ptr<const MeasuredKinematics> measured;  ///< null unless waveforms.femur_in_insert
};

/// The rig's `inputs` (readStudyWaveforms). With waveforms.femur_in_insert,
/// its motion channels (flexion, ap, ml, si, ie, vv: those among `inputs`)
/// come instead from the femur's measured pose in the insert, converted to
/// the station's axes of `implant` (machine/relative_kinematics.h; in the
/// machine's signs and SI, checked for plausible ranges), and the measured
/// motion is returned for comparison. Throws InputError for a motion given
/// both ways, and as readStudyWaveforms and readFemurInInsertWaveforms do.
KneeWaveforms readKneeWaveforms(const Study& study, const KneeImplant& implant, std::vector<WaveformChannel> inputs,
                                std::vector<std::string>* warnings = nullptr);

}  // namespace kneewear
