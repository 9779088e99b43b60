#include "io/study_inputs.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "common/input_error.h"
#include "common/message_text.h"
#include "mesh/layer_thickness.h"
#include "mesh/placement.h"

namespace kneewear {

double getAnatomicalSign(const Study& study) { return study.side == "right" ? 1.0 : -1.0; }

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
    // Ground y points to the patient's left: a left knee's medial side is -y.
    const bool medialNegative = getAnatomicalSign(study) < 0;
    implant.medialInI = SimTK::UnitVec3(0, getAnatomicalSign(study), 0);
    implant.regions = ContactRegions::splitByPlane(implant.insertInI, SimTK::Vec3(0), SimTK::UnitVec3(0, 1, 0),
                                                   medialNegative ? "medial" : "lateral",
                                                   medialNegative ? "lateral" : "medial");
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

Waveforms readStudyWaveforms(const Study& study, std::vector<WaveformChannel> inputs,
                             std::vector<std::string>* warnings) {
    checkStudyInputFile(study, "waveforms.file", study.waveformsFile);
    const WaveformTable table = readWaveformTable(study.waveformsFile);
    for (WaveformChannel& c : inputs)
        if (table.inDegrees && getWaveformQuantity(c.unit) == "angle") c.unit = *table.inDegrees ? "deg" : "rad";
    for (const auto& entry : study.columns) {
        const std::string& key = entry.first;  // C++17 lambdas cannot capture structured bindings
        const Study::Column& given = entry.second;
        auto it = std::find_if(inputs.begin(), inputs.end(), [&](const WaveformChannel& c) { return c.name == key; });
        if (it == inputs.end()) {
            std::string known = "time";
            for (const WaveformChannel& c : inputs) known += ", " + c.name;
            throw InputError(study.source, "unknown field 'waveforms.columns." + key + "' for rig '" + study.rig + "'",
                             "This rig reads: " + known);
        }
        if (!given.unit.empty() && getWaveformQuantity(given.unit) != getWaveformQuantity(it->unit))
            throw InputError(study.source,
                             "field 'waveforms.columns." + key + ".unit' = \"" + given.unit + "\" is a " +
                                 getWaveformQuantity(given.unit) + " unit; the rig reads '" + key + "' in " +
                                 getWaveformQuantity(it->unit) + " units (default " + it->unit + ")",
                             "Give a unit of " + getWaveformQuantity(it->unit));
        it->column = given.column;
        if (!given.unit.empty()) it->unit = given.unit;
        it->scale = given.scale;
        it->offset = given.offset;
    }
    for (WaveformChannel& c : inputs)
        if (c.sided) c.scale *= getAnatomicalSign(study), c.offset *= getAnatomicalSign(study);
    Waveforms waveforms(table, study.timing, inputs, warnings);
    checkFrameSampling(study, waveforms, warnings);
    checkPlausibleRanges(study, waveforms, warnings);
    return waveforms;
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

namespace {

// A periodic waveform sampled at n equally spaced times of one cycle: mean,
// total variation (sum of |changes| around the closed cycle) and range.
struct SampledWaveform {
    double mean = 0, variation = 0, lo = SimTK::Infinity, hi = -SimTK::Infinity;
};

SampledWaveform sampleWaveform(const PeriodicSpline& w, double period, int n) {
    SampledWaveform out;
    double v = w.calcValue(0);
    for (int i = 0; i < n; ++i) {
        const double next = w.calcValue(period * (i + 1) / n);
        out.mean += v / n;
        out.variation += std::abs(next - v);
        out.lo = std::min(out.lo, v);
        out.hi = std::max(out.hi, v);
        v = next;
    }
    return out;
}

}  // namespace

// What a knee simulator's channels plausibly span, in SI: beyond it a unit
// or a scale was mixed up (a .sto whose inDegrees lies, N given as kN).
struct PlausibleRange {
    const char* name;
    double lo, hi;  // SI (rad, m, N, N m)
    const char* unit;
    double toUnit;  // SI -> the unit the message names
};
constexpr double kDeg = 3.14159265358979323846 / 180;  // SimTK::Pi is not constexpr
constexpr PlausibleRange kPlausibleRanges[] = {
    {"flexion", -30 * kDeg, 150 * kDeg, "deg", 1 / kDeg},   {"ie", -45 * kDeg, 45 * kDeg, "deg", 1 / kDeg},
    {"vv", -45 * kDeg, 45 * kDeg, "deg", 1 / kDeg},         {"ap", -0.05, 0.05, "mm", 1e3},
    {"ml", -0.05, 0.05, "mm", 1e3},                         {"si", -0.05, 0.05, "mm", 1e3},
    {"axial", 0, 1e4, "N", 1},                              {"ap_force", -1e4, 1e4, "N", 1},
    {"ml_force", -1e4, 1e4, "N", 1},                        {"ie_torque", -100, 100, "N m", 1},
    {"vv_torque", -100, 100, "N m", 1},
};

void checkPlausibleRanges(const Study& study, const Waveforms& waveforms, std::vector<std::string>* warnings) {
    if (!warnings) return;
    const std::string where = study.source.empty() ? "(study)" : study.source;
    for (const std::string& name : waveforms.getNames())
        for (const PlausibleRange& r : kPlausibleRanges) {
            if (name != r.name) continue;
            const SampledWaveform w = sampleWaveform(waveforms.get(name), waveforms.getPeriod(), 2000);
            std::ostringstream msg;
            msg << where << ": column '" << waveforms.getColumn(name) << "' of " << waveforms.getSource() << " (the rig's '"
                << name << "') spans " << formatForMessage(w.lo * r.toUnit) << " to " << formatForMessage(w.hi * r.toUnit)
                << ' ' << r.unit;
            if (w.lo < r.lo || w.hi > r.hi)
                warnings->push_back(msg.str() + ", beyond the plausible " + formatForMessage(r.lo * r.toUnit) + " to " +
                                    formatForMessage(r.hi * r.toUnit) + ' ' + r.unit +
                                    " of a knee simulator: check its unit and scale (waveforms.columns." + name + ")");
            else if (name == "flexion" && w.hi - w.lo < kDeg)
                warnings->push_back(msg.str() + ", less than 1 deg over a cycle: radians read as degrees? (waveforms.columns." +
                                    name + ".unit)");
        }
}

void checkFrameSampling(const Study& study, const Waveforms& waveforms, std::vector<std::string>* warnings) {
    const int n = study.framesPerCycle, fine = 2000;
    const double period = waveforms.getPeriod();
    const std::string where = study.source.empty() ? "(study)" : study.source;
    for (const std::string& name : waveforms.getNames()) {
        const PeriodicSpline& w = waveforms.get(name);
        const SampledWaveform cycle = sampleWaveform(w, period, fine), frames = sampleWaveform(w, period, n);
        const double mean = cycle.mean;
        const double range = cycle.hi - cycle.lo;
        if (!(range > 1e-9 * std::max(std::abs(mean), 1e-300))) continue;  // constant: nothing to miss
        const double meanOff = std::abs(frames.mean - mean) / range, seen = frames.variation / cycle.variation;
        if (meanOff <= 0.02 && seen >= 0.95) continue;
        std::ostringstream msg;
        msg << "field 'run.frames_per_cycle' = " << n << " samples column '" << waveforms.getColumn(name) << "' of "
            << waveforms.getSource() << " to a mean " << std::setprecision(3) << 100 * meanOff
            << " % of its range off the cycle's and " << 100 * seen
            << " % of its variation (rule: required within 10 % and at least 70 %; expected within 2 % and at "
               "least 95 %)";
        if (meanOff > 0.1 || seen < 0.7) throw InputError(where, msg.str(), "Use more frames per cycle (the default is 50)");
        if (warnings) warnings->push_back(where + ": " + msg.str());
    }
}

}  // namespace kneewear
