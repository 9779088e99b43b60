#include "amti/amti_study.h"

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
    spec.flexion = w.get("flexion");
    spec.setDisplacementControl(w.get("ap"), w.get("ie"), w.get("axial"));
    spec.dynamic = study.dynamic;
    return spec;
}

}  // namespace kneewear
