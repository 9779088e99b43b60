#include "io/study_inputs.h"

#include <algorithm>

#include "common/input_error.h"
#include "mesh/layer_thickness.h"

namespace kneewear {

KneeImplant loadKneeImplant(const Study& study, std::vector<std::string>* warnings) {
    KneeImplant implant;
    MeshBuildLog log;
    auto load = [&](const std::string& field, const std::string& path) {
        checkStudyInputFile(study, field, path);
        SurfaceMesh m = loadSurfaceMesh(path, {study.meshUnit, {}}, &log);
        if (warnings) warnings->insert(warnings->end(), log.warnings.begin(), log.warnings.end());
        return m;
    };
    implant.femoralInF = load("implant.femoral", study.femoralMesh);
    implant.insertInI = load("implant.insert", study.insertMesh);
    implant.thickness = study.thickness ? makeUniformThickness(implant.insertInI, *study.thickness)
                                        : calcThicknessToBacking(implant.insertInI, load("implant.backing", study.backingMesh));
    implant.X_GF0 = study.femoralPose;
    implant.X_GI0 = study.insertPose;
    implant.material = study.material;
    implant.contactThreads = study.threads;
    const bool medialNegative = study.medialSide == "-y";
    implant.regions = ContactRegions::splitByPlane(implant.insertInI, SimTK::Vec3(0), SimTK::UnitVec3(0, 1, 0),
                                                   medialNegative ? "medial" : "lateral",
                                                   medialNegative ? "lateral" : "medial");
    return implant;
}

Waveforms readStudyWaveforms(const Study& study, std::vector<WaveformChannel> inputs) {
    for (const auto& entry : study.columns) {
        const std::string& key = entry.first;  // C++17 lambdas cannot capture structured bindings
        auto it = std::find_if(inputs.begin(), inputs.end(), [&](const WaveformChannel& c) { return c.name == key; });
        if (it == inputs.end()) {
            std::string known = "time";
            for (const WaveformChannel& c : inputs) known += ", " + c.name;
            throw InputError(study.source, "unknown field 'waveforms.columns." + key + "' for rig '" + study.rig + "'",
                             "This rig reads: " + known);
        }
        it->column = entry.second;
    }
    checkStudyInputFile(study, "waveforms.file", study.waveformsFile);
    return Waveforms(readWaveformTable(study.waveformsFile), study.timeColumn, inputs, study.cyclePeriod);
}

void checkCompressive(const Waveforms& waveforms, const std::string& name) {
    const PeriodicSpline& w = waveforms.get(name);
    for (int i = 0; i < 2000; ++i) {
        const double t = waveforms.getPeriod() * i / 2000, f = w.calcValue(t);
        if (f <= 0)
            throw InputError(waveforms.getSource(),
                             "column '" + waveforms.getColumn(name) + "' interpolates to " + std::to_string(f) + " N at t = " +
                                 std::to_string(t) + " s; the axial force must stay compressive (> 0)",
                             "Sample steep changes more densely (1 % steps) or raise the minimum force");
    }
}

}  // namespace kneewear
