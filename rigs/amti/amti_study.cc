#include "amti/amti_study.h"

#include "common/input_error.h"
#include "io/waveforms.h"
#include "mesh/layer_thickness.h"

namespace kneewear {

AmtiStationSpec makeAmtiStationSpec(const Study& study, std::vector<std::string>* warnings) {
    AmtiStationSpec spec;
    MeshBuildLog log;
    auto load = [&](const std::string& path) {
        SurfaceMesh m = loadSurfaceMesh(path, {study.meshUnit, {}}, &log);
        if (warnings) warnings->insert(warnings->end(), log.warnings.begin(), log.warnings.end());
        return m;
    };
    spec.femoralInF = load(study.femoralMesh);
    spec.insertInI = load(study.insertMesh);
    spec.thickness = study.thickness ? makeUniformThickness(spec.insertInI, *study.thickness)
                                     : calcThicknessToBacking(spec.insertInI, load(study.backingMesh));
    spec.X_GF0 = study.femoralPose;
    spec.X_GI0 = study.insertPose;
    spec.material = study.material;
    const bool medialNegative = study.medialSide == "-y";
    spec.regions = ContactRegions::splitByPlane(spec.insertInI, SimTK::Vec3(0), SimTK::UnitVec3(0, 1, 0),
                                                medialNegative ? "medial" : "lateral",
                                                medialNegative ? "lateral" : "medial");
    const double deg = SimTK::Pi / 180;
    const Waveforms w(readWaveformTable(study.waveformsFile), study.timeColumn,
                      {{"flexion", study.flexionColumn, deg},
                       {"ap", study.apColumn, 1e-3},
                       {"ie", study.ieColumn, deg},
                       {"axial", study.axialColumn, 1.0}},
                      study.cyclePeriod);
    // The contact cannot pull: an axial force that turns tensile anywhere in
    // the cycle (spline overshoot of a too-coarse table included) is an error.
    for (int i = 0; i < 2000; ++i) {
        const double t = study.cyclePeriod * i / 2000, f = w.get("axial").calcValue(t);
        if (f <= 0)
            throw InputError(study.waveformsFile,
                             "column '" + study.axialColumn + "' interpolates to " + std::to_string(f) + " N at t = " +
                                 std::to_string(t) + " s; the axial force must stay compressive (> 0)",
                             "Sample steep changes more densely (1 % steps) or raise the minimum force");
    }
    spec.flexion = w.get("flexion");
    spec.setDisplacementControl(w.get("ap"), w.get("ie"), w.get("axial"));
    spec.dynamic = study.dynamic;
    return spec;
}

}  // namespace kneewear
