#include "machine/knee_study.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "common/input_error.h"
#include "common/message_text.h"
#include "io/study_inputs.h"
#include "mesh/layer_thickness.h"
#include "mesh/placement.h"

namespace kneewear {

namespace {

// The femoral component's lowest band (its distal condyles, 2 mm deep in
// its component frame, z superior) faces the insert: its area-weighted
// normal points down. Up means the surface is wound inside out, which the
// contact would meet as surfaces that never touch.
void checkFemoralNormalsFaceTheInsert(const SurfaceMesh& femoralInC) {
    double lowest = SimTK::Infinity;
    for (const SimTK::Vec3& c : femoralInC.centroids) lowest = std::min(lowest, c[2]);
    double nz = 0, area = 0;
    for (int e = 0; e < femoralInC.getNumElements(); ++e)
        if (femoralInC.centroids[e][2] < lowest + 2e-3) nz += femoralInC.areas[e] * femoralInC.normals[e][2], area += femoralInC.areas[e];
    if (area > 0 && nz > 0.5 * area)
        throw InputError(femoralInC.source,
                         "normals point away from the insert: the femoral component's distal surface faces up (mean "
                         "normal z = " + formatForMessage(nz / area) + " in its component frame), so it is wound inside out",
                         "Re-export it with normals pointing out of the component, or reverse its triangles' winding "
                         "(if the frame is what is upside down, fix implant.femoral_frame)");
}

}  // namespace

ContactRegions makeCondyleRegions(const Study& study, const SurfaceMesh& insertInI) {
    // Ground y points to the patient's left: a left knee's medial side is -y.
    const bool medialNegative = getAnatomicalSign(study) < 0;
    return ContactRegions::splitByPlane(insertInI, SimTK::Vec3(0), SimTK::UnitVec3(0, 1, 0),
                                        medialNegative ? "medial" : "lateral", medialNegative ? "lateral" : "medial");
}

KneeImplant loadKneeImplant(const Study& study, std::vector<std::string>* warnings,
                            std::optional<FlexionAxisFit>* fittedAxis) {
    const std::string where = study.source.empty() ? "(study)" : study.source;
    KneeImplant implant;
    auto load = [&](const std::string& field, const std::string& path, const MeshPlacement& placement) {
        checkStudyInputFile(study, field, path);
        MeshBuildLog log;
        SurfaceMesh m = loadPlacedSurfaceMesh(path, placement, &log);
        if (warnings) warnings->insert(warnings->end(), log.warnings.begin(), log.warnings.end());
        return m;
    };
    SurfaceMesh femoralInC = load("implant.femoral", study.femoralMesh, study.femoralPlacement);
    checkFemoralNormalsFaceTheInsert(femoralInC);
    implant.insertInI = load("implant.insert", study.insertMesh, study.insertPlacement);
    if (study.backingMesh.empty() && !study.thickness)
        throw InputError(where, "neither 'implant.backing' nor 'implant.thickness_mm' is given",
                         "Name the insert's underside mesh (or the closed insert solid), or give a constant thickness");
    if (study.thickness) {
        implant.thickness = makeUniformThickness(implant.insertInI, *study.thickness);
    } else {
        BackingThicknessOptions options;
        options.fallbackThickness = study.fallbackThickness;
        options.minThickness = study.minThickness;
        options.maxThickness = study.maxThickness;
        implant.thickness = calcThicknessToBacking(
            implant.insertInI, load("implant.backing", study.backingMesh, study.insertPlacement), options, warnings);
    }
    implant.femoralInF = std::move(femoralInC);
    if (study.flexionAxis) {
        FlexionAxis axisInC;
        if (study.flexionAxis->fit) {
            const FlexionAxisFit fit =
                fitFlexionAxis(implant.femoralInF, study.flexionAxis->minFlexion, study.flexionAxis->maxFlexion);
            axisInC = fit.axis;
            if (warnings) warnings->insert(warnings->end(), fit.warnings.begin(), fit.warnings.end());
            if (fittedAxis) *fittedAxis = fit;
        } else {
            const FlexionAxis& m = study.flexionAxis->givenInM;
            const MeshPlacement& p = study.femoralPlacement;
            axisInC = {p.X_CM * m.point, p.X_CM.R() * m.direction};
        }
        SimTK::Transform X_CF;
        try {
            X_CF = calcX_CF(axisInC);
        } catch (const std::invalid_argument& e) {
            throw InputError(where, std::string("field 'implant.flexion_axis': ") + e.what(),
                             "Check the femoral placement (femoral_frame) and the axis");
        }
        implant.femoralInF = transformSurfaceMesh(implant.femoralInF, ~X_CF);
        implant.X_FC = ~X_CF;
    }
    implant.X_GF0 = study.femoralPose;
    implant.X_GI0 = study.insertPose;
    implant.material = study.material;
    if (warnings && !isPlausibleUhmwpeModulus(study.material.youngsModulus))
        warnings->push_back(where + ": field 'material.youngs_modulus_MPa' = " +
                            formatForMessage(study.material.youngsModulus * 1e-6) + " is outside UHMWPE's " +
                            formatForMessage(kMinUhmwpeModulus * 1e-6) + " to " + formatForMessage(kMaxUhmwpeModulus * 1e-6) +
                            " MPa (the method's linear law: 463): check its unit and source");
    implant.contactThreads = study.threads;
    implant.medialInI = SimTK::UnitVec3(0, getAnatomicalSign(study), 0);
    implant.regions = makeCondyleRegions(study, implant.insertInI);
    if (study.seatFemur) {
        try {
            implant.X_GF0.updP()[2] -= calcZeroPoseGap(implant).least;  // the surfaces just touch
        } catch (const std::invalid_argument& e) {
            throw InputError(where, std::string("field 'implant.femoral_pose.seat': ") + e.what(),
                             "Place the femoral component over the insert (femoral_pose.translation_mm x and y, "
                             "the frames) before seating it");
        }
    }
    return implant;
}

}  // namespace kneewear

namespace kneewear {
namespace {

// Samples of the converted motion a cycle: enough that the spline through
// them matches the relative waveforms' to well under the solver's tolerance.
constexpr int kRelativeSamples = 500;

// A sampled angle made continuous (no 2 pi jumps between neighbours).
void unwrapAngles(std::vector<double>& a) {
    for (size_t i = 1; i < a.size(); ++i) a[i] -= 2 * SimTK::Pi * std::round((a[i] - a[i - 1]) / (2 * SimTK::Pi));
}

bool isMotionChannel(const std::string& name) {
    for (const char* m : {"flexion", "ap", "ml", "si", "ie", "vv"})
        if (name == m) return true;
    return false;
}

}  // namespace

KneeWaveforms readKneeWaveforms(const Study& study, const KneeImplant& implant, std::vector<WaveformChannel> inputs,
                                std::vector<std::string>* warnings) {
    if (!study.femurInInsert) return {readStudyWaveforms(study, std::move(inputs), warnings), nullptr};
    std::vector<std::string> motions;
    std::vector<WaveformChannel> others;
    for (WaveformChannel& c : inputs) {
        if (!isMotionChannel(c.name)) {
            others.push_back(std::move(c));
            continue;
        }
        if (study.columns.count(c.name))
            throw InputError(study.source,
                             "field 'waveforms.columns." + c.name + "' gives the " + c.name +
                                 " motion that waveforms.femur_in_insert gives (converted to the station's axes)",
                             "Drop one: the machine's column, or the femur's pose in the insert");
        motions.push_back(c.name);
    }
    Waveforms waveforms = readStudyWaveforms(study, std::move(others), warnings);
    const Waveforms relative = readFemurInInsertWaveforms(study, warnings);
    const RelativePoseSequence sequence = parseRelativePoseSequence(study.femurInInsert->sequence);
    const double T = relative.getPeriod();
    const SimTK::Transform X_FI0 = implant.calcX_FI0();
    std::vector<double> times(kRelativeSamples), flexion(kRelativeSamples);
    std::array<std::vector<double>, kNumTibialAxes> tibial;
    std::vector<KneeKinematics> measured(kRelativeSamples);
    for (int i = 0; i < kRelativeSamples; ++i) {
        const double t = times[i] = T * i / kRelativeSamples;
        const auto at = [&](const char* name) { return relative.get(name).calcValue(t); };
        const SimTK::Transform X_IC =
            calcX_IC(sequence, {SimTK::Vec3(at("rx"), at("ry"), at("rz")), SimTK::Vec3(at("tx"), at("ty"), at("tz"))});
        const StationCoordinates q = calcStationCoordinates(implant, X_IC);
        flexion[i] = q.flexion;
        for (int k = 0; k < kNumTibialAxes; ++k) tibial[k].push_back(q.tibial[k]);
        measured[i] = calcKneeKinematics(X_IC * ~implant.X_FC, SimTK::Transform(), X_FI0);
    }
    unwrapAngles(flexion);
    for (int k = 0; k < kNumTibialAxes; ++k)
        if (isRotational(TibialAxis(k))) unwrapAngles(tibial[k]);
    Waveforms converted(T, "waveforms.femur_in_insert (converted to the station's axes)");
    for (const std::string& name : motions) {
        int k = 0;
        while (name != "flexion" && name != getName(TibialAxis(k))) ++k;
        converted.add(name, name + " from waveforms.femur_in_insert",
                      PeriodicSpline(times, name == "flexion" ? flexion : tibial[k], T));
    }
    checkPlausibleRanges(study, converted, warnings,
                         "the units, scales and signs of waveforms.femur_in_insert.columns: knee flexion is ry < 0 "
                         "about the femur's y, which points to the patient's left");
    waveforms.merge(converted);
    return {std::move(waveforms), std::make_shared<const MeasuredKinematics>(times, measured, T)};
}

}  // namespace kneewear
