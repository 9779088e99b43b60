#include "amti/amti_study.h"

#include "common/input_error.h"
#include "io/study_inputs.h"
#include "machine/knee_study.h"
#include "io/study_section.h"

namespace kneewear {
namespace {

// Each tibial axis's waveform channel when motion- or load-controlled.
struct AxisChannels {
    WaveformChannel motion, load;
};
// Anatomical signs: ap anterior, ml medial, si superior, ie internal, vv
// varus positive (ml, ie and vv turn with the side).
const AxisChannels kAxisChannels[kNumAmtiAxes] = {
    {{"ap", "ap_mm", "mm"}, {"ap_force", "ap_force_N", "N"}},
    {{"ml", "ml_mm", "mm", 1, 0, true}, {"ml_force", "ml_force_N", "N", 1, 0, true}},
    {{"si", "si_mm", "mm"}, {"axial", "axial_N", "N"}},
    {{"ie", "ie_deg", "deg", 1, 0, true}, {"ie_torque", "ie_torque_Nm", "N m", 1, 0, true}},
    {{"vv", "vv_deg", "deg", 1, 0, true}, {"vv_torque", "vv_torque_Nm", "N m", 1, 0, true}},
};

// The AMTI station in displacement control (ISO 14243-3).
constexpr std::array<AxisControl, kNumAmtiAxes> kDisplacementControl = {
    AxisControl::Motion, AxisControl::Free, AxisControl::Load, AxisControl::Motion, AxisControl::Free};

const char* getName(AxisControl c) {
    return c == AxisControl::Motion ? "motion" : c == AxisControl::Load ? "load" : "free";
}

}  // namespace

std::vector<WaveformChannel> getAmtiInputs(const std::array<AxisControl, kNumAmtiAxes>& controls) {
    std::vector<WaveformChannel> inputs = {{"flexion", "flexion_deg", "deg"}};
    for (int k = 0; k < kNumAmtiAxes; ++k) {
        if (controls[k] == AxisControl::Motion) inputs.push_back(kAxisChannels[k].motion);
        if (controls[k] == AxisControl::Load) inputs.push_back(kAxisChannels[k].load);
    }
    return inputs;
}

std::vector<WaveformChannel> getAmtiInputs() { return getAmtiInputs(kDisplacementControl); }

AmtiStationSpec makeAmtiStationSpec(const Study& study, std::vector<std::string>* warnings) {
    AmtiStationSpec spec;
    StudySection station(study.station, "station", study.source);
    std::array<AxisControl, kNumAmtiAxes> controls = kDisplacementControl;
    const double deg = SimTK::Pi / 180;
    for (int k = 0; k < kNumAmtiAxes; ++k) {
        const AmtiAxis axis = AmtiAxis(k);
        const std::string name = kneewear::getName(axis);
        StudySection a(station.sub(name), station.path(name), study.source);
        const std::string control = a.text("control", getName(controls[k]), {"motion", "load", "free"});
        controls[k] = control == "motion" ? AxisControl::Motion : control == "load" ? AxisControl::Load : AxisControl::Free;
        AmtiAxisSpec& s = spec.axes[k];
        s.control = controls[k];
        s.mass = a.number("mass_kg", s.mass, 1e-3, 1e3);
        // The machine's units at the edge (N/mm, N m/deg), SI inside.
        if (isRotational(axis)) {
            s.damping = a.number("damping_N_m_s_per_rad", 0, 0, 1e6);
            s.spring.stiffness = a.number("stiffness_N_m_per_deg", 0, 0, 1e4) / deg;
            s.spring.freeZone = a.number("free_zone_deg", 0, 0, 90) * deg;
        } else {
            s.damping = a.number("damping_N_s_per_m", 0, 0, 1e7);
            s.spring.stiffness = a.number("stiffness_N_per_mm", 0, 0, 1e6) * 1e3;
            s.spring.freeZone = a.number("free_zone_mm", 0, 0, 50) * 1e-3;
        }
        a.rejectUnknown();
    }
    spec.femoralMass = station.number("femoral_mass_kg", spec.femoralMass, 1e-3, 1e3);
    spec.insertMass = station.number("insert_mass_kg", spec.insertMass, 1e-3, 1e3);
    const double offset = station.number("axial_force_medial_offset_mm", 0, -50, 50) * 1e-3;
    station.rejectUnknown();
    if (controls[static_cast<int>(AmtiAxis::Si)] != AxisControl::Load && offset != 0)
        throw InputError(study.source, "field 'station.axial_force_medial_offset_mm' needs station.si.control = \"load\"",
                         "Load-control si (the axial force), or drop the offset");

    static_cast<KneeImplant&>(spec) = loadKneeImplant(study, warnings);
    KneeWaveforms knee = readKneeWaveforms(study, spec, getAmtiInputs(controls), warnings);
    const Waveforms& w = knee.waveforms;
    if (controls[static_cast<int>(AmtiAxis::Si)] == AxisControl::Load) checkCompressive(w, "axial");
    spec.measuredKinematics = std::move(knee.measured);
    spec.flexion = w.get("flexion");
    for (int k = 0; k < kNumAmtiAxes; ++k) {
        if (controls[k] == AxisControl::Motion) spec.axes[k].waveform = w.get(kAxisChannels[k].motion.name);
        if (controls[k] == AxisControl::Load) spec.axes[k].waveform = w.get(kAxisChannels[k].load.name);
    }
    spec.axialForceMedialOffset = offset;
    spec.dynamic = study.dynamic;
    return spec;
}

}  // namespace kneewear
