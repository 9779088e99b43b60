#include "iso14243/iso14243_study.h"

#include "common/input_error.h"
#include "io/study_inputs.h"
#include "machine/knee_study.h"
#include "io/study_section.h"

namespace kneewear {

std::vector<WaveformChannel> getIso14243Inputs() {
    return {{"flexion", "flexion_deg", "deg"},
            {"axial", "axial_N", "N"},
            {"ap_force", "ap_force_N", "N"},
            {"ie_torque", "ie_torque_Nm", "N m", 1, 0, true}};  // internal torque on the tibia positive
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
    // ISO 14243-1:2009 applies the axial force 0.07 w medial of the tibial
    // component's centre (w: its width), as cited by the standard's users;
    // an explicit offset in mm replaces it.
    const double offsetFraction = station.number("axial_force_medial_offset_percent_of_width", 7, -50, 50) / 100;
    // A flag and a value, not a std::optional: GCC 12 warns (falsely) that
    // the optional's value may be used uninitialized.
    const bool offsetInMm = study.station.is_object() && study.station.contains("axial_force_medial_offset_mm");
    const double offsetMm = offsetInMm ? station.number("axial_force_medial_offset_mm", 0, -50, 50) : 0;
    if (offsetInMm && study.station.contains("axial_force_medial_offset_percent_of_width"))
        throw InputError(study.source,
                         "fields 'station.axial_force_medial_offset_mm' and "
                         "'station.axial_force_medial_offset_percent_of_width' are both given",
                         "Give the offset in mm or as a percent of the insert width, not both");
    station.rejectUnknown();

    static_cast<KneeImplant&>(spec) = loadKneeImplant(study, warnings);
    KneeWaveforms knee = readKneeWaveforms(study, spec, getIso14243Inputs(), warnings);
    const Waveforms& w = knee.waveforms;
    checkCompressive(w, "axial");
    spec.measuredKinematics = std::move(knee.measured);
    spec.axialForceMedialOffset = offsetInMm ? offsetMm * 1e-3 : offsetFraction * spec.calcInsertWidth();
    spec.flexion = w.get("flexion");
    spec.axialForce = w.get("axial");
    spec.apForce = w.get("ap_force");
    spec.ieTorque = w.get("ie_torque");
    return spec;
}

}  // namespace kneewear
