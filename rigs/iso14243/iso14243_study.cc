#include "iso14243/iso14243_study.h"

#include "common/input_error.h"
#include "io/study_inputs.h"
#include "io/study_section.h"

namespace kneewear {

std::vector<WaveformChannel> getIso14243Inputs() {
    return {{"flexion", "flexion_deg", SimTK::Pi / 180},
            {"axial", "axial_N", 1.0},
            {"ap_force", "ap_force_N", 1.0},
            {"ie_torque", "ie_torque_Nm", 1.0}};
}

Iso14243StationSpec makeIso14243StationSpec(const Study& study, std::vector<std::string>* warnings) {
    if (study.dynamic)
        throw InputError(study.source, "field 'run.forward' = \"dynamic\" is not available on rig 'iso14243-1'",
                         "Use \"quasi-static\" (the station has no carriage masses or dampers)");
    StudySection station(study.station, "station", study.source);
    const int edition = std::stoi(station.text("restraint_edition", "2009", {"2002", "2009"}));
    const Iso14243Restraints preset = getIso14243Restraints(edition);
    const double deg = SimTK::Pi / 180;
    Iso14243StationSpec spec;
    // The standard's units (N/mm, N m/deg) at the edge, SI inside.
    spec.restraints.ap.stiffness = 1e3 * station.number("ap_stiffness_N_per_mm", preset.ap.stiffness / 1e3, 0, 1e6);
    spec.restraints.ap.freeZone = 1e-3 * station.number("ap_free_zone_mm", preset.ap.freeZone * 1e3, 0, 50);
    spec.restraints.ie.stiffness = station.number("ie_stiffness_Nm_per_deg", preset.ie.stiffness * deg, 0, 1e4) / deg;
    spec.restraints.ie.freeZone = deg * station.number("ie_free_zone_deg", preset.ie.freeZone / deg, 0, 90);
    station.rejectUnknown();

    const Waveforms w = readStudyWaveforms(study, getIso14243Inputs(), warnings);
    checkCompressive(w, "axial");
    static_cast<KneeImplant&>(spec) = loadKneeImplant(study, warnings);
    spec.flexion = w.get("flexion");
    spec.axialForce = w.get("axial");
    spec.apForce = w.get("ap_force");
    spec.ieTorque = w.get("ie_torque");
    return spec;
}

}  // namespace kneewear
