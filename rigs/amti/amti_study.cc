#include "amti/amti_study.h"

#include "io/study_inputs.h"
#include "io/study_section.h"

namespace kneewear {

std::vector<WaveformChannel> getAmtiInputs() {
    const double deg = SimTK::Pi / 180;
    return {{"flexion", "flexion_deg", deg}, {"ap", "ap_mm", 1e-3}, {"ie", "ie_deg", deg}, {"axial", "axial_N", 1.0}};
}

AmtiStationSpec makeAmtiStationSpec(const Study& study, std::vector<std::string>* warnings) {
    StudySection(study.station, "station", study.source).rejectUnknown();  // no station parameters yet
    const Waveforms w = readStudyWaveforms(study, getAmtiInputs(), warnings);
    checkCompressive(w, "axial");
    AmtiStationSpec spec;
    static_cast<KneeImplant&>(spec) = loadKneeImplant(study, warnings);
    spec.flexion = w.get("flexion");
    spec.setDisplacementControl(w.get("ap"), w.get("ie"), w.get("axial"));
    spec.dynamic = study.dynamic;
    return spec;
}

}  // namespace kneewear
