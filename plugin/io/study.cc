#include "io/study.h"

#include <climits>
#include <cmath>
#include <filesystem>
#include <functional>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <toml++/toml.h>

#include "common/fnv1a.h"
#include "common/input_error.h"
#include "common/message_text.h"
#include "io/law_registry.h"
#include "io/study_section.h"

namespace kneewear {
namespace {

using nlohmann::json;

// Bounds of the study's geometry: positions within a metre of the machine's
// origin (an implant is under 0.1 m across; 1e300 mm is an input error, not
// a pose the solver should discover), angles within a turn, layers at least
// a tenth of a millimetre.
constexpr double kMaxPlacementMm = 1000, kMaxAngleDeg = 360, kMinLayerMm = 0.1;

json toJson(const toml::node& node) {
    if (const auto* t = node.as_table()) {
        json j = json::object();
        for (const auto& [k, v] : *t) j[std::string(k.str())] = toJson(v);
        return j;
    }
    if (const auto* a = node.as_array()) {
        json j = json::array();
        for (const auto& v : *a) j.push_back(toJson(v));
        return j;
    }
    if (const auto* v = node.as_string()) return v->get();
    if (const auto* v = node.as_integer()) return v->get();
    if (const auto* v = node.as_floating_point()) return v->get();
    if (const auto* v = node.as_boolean()) return v->get();
    return nullptr;
}

// A pose table; `seat` (when not null) reads its `seat` flag.
SimTK::Transform readPose(StudySection& parent, const std::string& key, const SimTK::Transform& fallback,
                          bool* seat = nullptr) {
    const json j = parent.sub(key);
    if (j.is_null()) return fallback;
    StudySection s(j, parent.path(key), parent.getFile());
    if (seat) *seat = s.flag("seat", false);
    const SimTK::Vec3 p = s.vec3("translation_mm", fallback.p() * 1e3, kMaxPlacementMm) * 1e-3;
    const SimTK::Vec3 a = s.vec3("rotation_deg", SimTK::Vec3(0), kMaxAngleDeg) * (SimTK::Pi / 180);
    s.rejectUnknown();
    const SimTK::Rotation R(SimTK::BodyRotationSequence, a[0], SimTK::XAxis, a[1], SimTK::YAxis, a[2], SimTK::ZAxis);
    return SimTK::Transform(R, p);
}

[[noreturn]] void failField(const StudySection& s, const std::string& key, const std::string& what,
                            const std::string& expected) {
    throw InputError(s.getFile(), "field '" + s.path(key) + "' " + what, expected);
}

MeshPlacement readPlacement(StudySection& implant, const std::string& key, LengthUnit defaultUnit) {
    MeshPlacement m;
    m.unit = defaultUnit;
    const json j = implant.sub(key);
    if (j.is_null()) return m;
    StudySection s(j, implant.path(key), implant.getFile());
    m.unit = parseLengthUnit(s.text("unit", getName(defaultUnit), {"mm", "m"}), s.getFile() + ": " + s.path("unit"));
    if (j.contains("axes") && j.contains("rotation_deg"))
        failField(s, "axes", "and 'rotation_deg' are both given", "Give the file's axes or a rotation, not both");
    SimTK::Rotation R_CM;
    if (j.contains("axes")) {
        const std::vector<std::string> axes = s.texts("axes");
        if (axes.size() != 3) failField(s, "axes", "has " + std::to_string(axes.size()) + " entries", "Expected 3");
        try {
            R_CM = calcRotationFromAxisNames({axes[0], axes[1], axes[2]});
        } catch (const std::invalid_argument& e) {
            failField(s, "axes", std::string("is not a frame: ") + e.what(),
                      "Name the file axes that point anterior, to the left and superior, e.g. [\"-x\", \"-z\", \"y\"]");
        }
    } else {
        const SimTK::Vec3 a = s.vec3("rotation_deg", SimTK::Vec3(0), kMaxAngleDeg) * (SimTK::Pi / 180);
        R_CM = SimTK::Rotation(SimTK::BodyRotationSequence, a[0], SimTK::XAxis, a[1], SimTK::YAxis, a[2], SimTK::ZAxis);
    }
    // The file's point that becomes the component frame's origin.
    const SimTK::Vec3 origin = s.vec3("origin_mm", SimTK::Vec3(0), kMaxPlacementMm) * 1e-3;
    m.X_CM = SimTK::Transform(R_CM, -(R_CM * origin));
    s.rejectUnknown();
    return m;
}

Study::FlexionAxisInput readFlexionAxis(StudySection& implant) {
    const json j = implant.sub("flexion_axis");
    StudySection s(j, implant.path("flexion_axis"), implant.getFile());
    Study::FlexionAxisInput in;
    in.fit = s.text("fit", "", {"", "posterior_condyles"}) == "posterior_condyles";
    if (in.fit) {
        const double deg = SimTK::Pi / 180;
        in.minFlexion = s.number("min_flexion_deg", 10, -90, 180) * deg;
        in.maxFlexion = s.number("max_flexion_deg", 90, -90, 180) * deg;
        if (!(in.maxFlexion > in.minFlexion + 10 * deg))
            failField(s, "max_flexion_deg", "is not at least 10 deg above min_flexion_deg",
                      "Fit over a range of flexion, e.g. 10 to 90 deg");
    } else {
        if (!j.contains("point_mm") || !j.contains("direction"))
            failField(s, "point_mm", "and 'direction' are required unless fit = \"posterior_condyles\"",
                      "Give the axis in the femoral file's axes (mm), or fit it");
        const SimTK::Vec3 d = s.vec3("direction", SimTK::Vec3(0), 1e6);
        if (!(d.norm() > 0)) failField(s, "direction", "is the zero vector", "Give the axis direction, e.g. [0, 1, 0]");
        in.givenInM = {s.vec3("point_mm", SimTK::Vec3(0), kMaxPlacementMm) * 1e-3, SimTK::UnitVec3(d)};
    }
    s.rejectUnknown();
    return in;
}

Study::Column readColumn(StudySection& cols, const std::string& key, const json& value,
                         const std::function<std::string(const std::string&)>& resolve) {
    Study::Column c;
    if (!value.is_object()) {
        c.column = cols.text(key, "");
        return c;
    }
    StudySection s(value, cols.path(key), cols.getFile());
    c.column = s.text("column", "");
    if (c.column.empty()) failField(s, "column", "is required", "Name the file's column");
    c.unit = s.text("unit", "", {"", "deg", "rad", "mm", "m", "N", "N m"});
    c.scale = s.number("scale", 1, -1e6, 1e6);
    c.offset = s.number("offset", 0, -1e9, 1e9);
    c.file = resolve(s.text("file", ""));
    s.rejectUnknown();
    return c;
}

// Applies one "a.b.c=VALUE" to the study's tree.
void applyOverride(json& root, const std::string& file, const std::string& override) {
    const size_t eq = override.find('=');
    const std::string key = override.substr(0, eq);
    auto fail = [&](const std::string& what) {
        throw InputError(file, "--set " + override + ": " + what,
                         "Give SECTION.FIELD=VALUE, e.g. --set run.cycles_Mc=0.5 (fields as in rigs/amti/default.toml)");
    };
    if (eq == std::string::npos || key.empty()) fail("no '=' after a field name");
    std::vector<std::string> path;
    for (size_t start = 0;;) {
        const size_t dot = key.find('.', start);
        path.push_back(key.substr(start, dot - start));
        if (path.back().empty()) fail("an empty field name");
        if (dot == std::string::npos) break;
        start = dot + 1;
    }
    json value;
    try {
        value = toJson(toml::parse("v = " + override.substr(eq + 1)))["v"];
    } catch (const toml::parse_error&) {
        value = override.substr(eq + 1);  // not a TOML value: a bare string such as a path
    }
    if (!root.is_object()) root = json::object();
    json* node = &root;
    for (size_t i = 0; i + 1 < path.size(); ++i) {
        json& next = (*node)[path[i]];
        if (next.is_null()) next = json::object();
        if (!next.is_object()) fail("'" + path[i] + "' is a value, not a table");
        node = &next;
    }
    json& target = (*node)[path.back()];
    // A study section given as a table merges into the file's (--set
    // 'evolution={interval_Mc=0.05}' keeps its method): its absent fields
    // would otherwise fall back to defaults unseen. A table inside a section
    // is one value and replaces the file's (a rig's `station.path` of
    // another shape).
    if (path.size() == 1 && value.is_object() && target.is_object()) target.merge_patch(value);
    else target = value;
}

}  // namespace

json readTableFile(const std::string& file, const std::string& what, const std::string& example) {
    namespace fs = std::filesystem;
    std::error_code ec;
    if (!fs::exists(file, ec)) throw InputError(file, what + " file does not exist", "Check the path");
    if (!fs::is_regular_file(file, ec))
        throw InputError(file, "is not a regular file (a directory or a device?)", "Name a .toml or .json " + what + " file");
    // Studies, sweeps and calibrations are a few kilobytes; bounding them
    // bounds every string in them before any is read.
    constexpr std::uintmax_t kMaxTableFileBytes = 16u << 20;
    if (const std::uintmax_t size = fs::file_size(file, ec); !ec && size > kMaxTableFileBytes)
        throw InputError(file, "is " + std::to_string(size) + " bytes, more than a " + what + " file can need",
                         "Expected at most " + std::to_string(kMaxTableFileBytes) + " bytes");
    try {
        if (fs::path(file).extension() == ".json") {
            std::ifstream in(file);
            return json::parse(in);
        }
        return toJson(toml::parse_file(file));
    } catch (const toml::parse_error& e) {
        throw InputError(file + ":" + std::to_string(e.source().begin.line),
                         std::string("is not valid TOML: ") + std::string(e.description()),
                         "Fix the syntax (see " + example + ")");
    } catch (const json::exception& e) {
        throw InputError(file, std::string("is not valid JSON: ") + e.what(), "Fix the syntax");
    }
}

namespace {

// A path of the study, resolved against the study's folder (empty stays empty).
using Resolver = std::function<std::string(const std::string&)>;

// [implant]: the meshes, their frames and poses, the layer thickness, the side.
void readImplantSection(StudySection& top, const std::string& file, const Resolver& resolve, Study& s) {
    const json implantJ = top.sub("implant");
    StudySection implant(implantJ, "implant", file);
    s.femoralMesh = resolve(implant.text("femoral", ""));
    s.insertMesh = resolve(implant.text("insert", ""));
    s.backingMesh = resolve(implant.text("backing", ""));
    const LengthUnit unit = parseLengthUnit(implant.text("unit", "mm", {"mm", "m"}), file + ": implant.unit");
    s.femoralPlacement = readPlacement(implant, "femoral_frame", unit);
    s.insertPlacement = readPlacement(implant, "insert_frame", unit);
    if (!implant.sub("flexion_axis").is_null()) s.flexionAxis = readFlexionAxis(implant);
    // 0: not given; else a layer an insert can have (kMinLayerMm to 100 mm).
    const auto layerThickness = [&](const char* key) {
        const double t = implant.number(key, 0, 0, 100);
        if (t > 0 && t < kMinLayerMm)
            failField(implant, key, "= " + formatForMessage(t) + " mm is thinner than any insert",
                      "Give the layer's thickness in mm (at least " + formatForMessage(kMinLayerMm) + "), or 0 for none");
        return t;
    };
    if (const double t = layerThickness("thickness_mm"); t > 0) s.thickness = t * 1e-3;
    if (const double t = layerThickness("fallback_thickness_mm"); t > 0) s.fallbackThickness = t * 1e-3;
    s.minThickness = implant.number("min_thickness_mm", 0, 0, 1e3) * 1e-3;
    if (const double t = implant.number("max_thickness_mm", 0, 0, 1e3); t > 0) s.maxThickness = t * 1e-3;
    if (!(s.maxThickness > s.minThickness))
        throw InputError(file, "field 'implant.max_thickness_mm' is not above implant.min_thickness_mm",
                         "Give a ceiling above the floor");
    s.femoralPose = readPose(implant, "femoral_pose", SimTK::Transform(SimTK::Vec3(0, 0, 0.045)), &s.seatFemur);
    s.insertPose = readPose(implant, "insert_pose", SimTK::Transform());
    s.side = implant.text("side", s.side, {"left", "right"});
    implant.rejectUnknown();
}

// [waveforms]: the file, its timing and columns.
void readWaveformsSection(StudySection& top, const std::string& file, const Resolver& resolve, Study& s) {
    const json wavesJ = top.sub("waveforms");
    StudySection waves(wavesJ, "waveforms", file);
    s.waveformsFile = resolve(waves.text("file", ""));
    s.timing.period = waves.number("cycle_s", s.timing.period, 1e-3, 1e3);
    const std::string timeUnit = waves.text("time_unit", "s", {"s", "ms", "percent"});
    s.timing.timeUnit = timeUnit == "ms"        ? WaveformTimeUnit::Millisecond
                        : timeUnit == "percent" ? WaveformTimeUnit::PercentOfCycle
                                                : WaveformTimeUnit::Second;
    s.timing.phaseShift = waves.number("phase_shift_percent", 0, 0, 99.999999) / 100;
    s.timing.closingSpan = waves.number("close_cycle_percent", 0, 0, 50) / 100;
    const json colsJ = waves.sub("columns");
    StudySection cols(colsJ, "waveforms.columns", file);
    s.timing.timeColumn = cols.text("time", s.timing.timeColumn);
    if (colsJ.is_object())
        for (const auto& [key, value] : colsJ.items())
            if (key != "time") s.columns[key] = readColumn(cols, key, value, resolve);
    if (const json relJ = waves.sub("femur_in_insert"); !relJ.is_null()) {
        StudySection rel(relJ, "waveforms.femur_in_insert", file);
        Study::FemurInInsert f;
        f.sequence = rel.text("sequence", f.sequence, {"grood_suntay", "xyz"});
        const json relColsJ = rel.sub("columns");
        StudySection relCols(relColsJ, "waveforms.femur_in_insert.columns", file);
        if (relColsJ.is_object())
            for (const auto& [key, value] : relColsJ.items()) f.columns[key] = readColumn(relCols, key, value, resolve);
        rel.rejectUnknown();
        s.femurInInsert = std::move(f);
    }
    waves.rejectUnknown();
}

// [material]: the pressure law and its constants.
void readMaterialSection(StudySection& top, const std::string& file, Study& s) {
    const json matJ = top.sub("material");
    StudySection mat(matJ, "material", file);
    const std::string model = mat.text("model", "nonlinear", {"linear", "nonlinear"});
    s.material = model == "linear" ? FoundationMaterial::linearUhmwpe() : FoundationMaterial::nonlinearUhmwpe();
    s.material.youngsModulus = pascalsFromMegapascals(mat.number("youngs_modulus_MPa", 463, 1e-3, 1e6));
    s.material.poissonsRatio = mat.number("poissons_ratio", 0.46, 0, 0.499);
    mat.rejectUnknown();
}

// [wear] and [creep]: the laws (io/law_registry.h), the density.
void readLawSections(StudySection& top, const std::string& file, Study& s) {
    const json wearJ = top.sub("wear");
    StudySection wear(wearJ, "wear", file);
    s.wearLawFields = readWearLaw(wear, s.laws);
    const std::string law = s.wearLawFields["law"];
    if (law == "archard")
        s.wearFactorSd = wearFactorSiFromMm3PerNm(wear.number("factor_sd_mm3_per_Nm", 0.63e-7, 0, 1));
    else
        for (const char* archardOnly : {"factor_mm3_per_Nm", "factor_sd_mm3_per_Nm"})
            if (wearJ.contains(archardOnly))
                throw InputError(file, "field '" + wear.path(archardOnly) + "' belongs to law 'archard', not '" + law + "'",
                                 "Give law '" + law + "' its own constants (docs/damage.md, wear laws)");
    s.laws.creepEnabled = wear.flag("creep", true);
    s.density = kilogramsPerCubicMetreFromGramsPerCubicCentimetre(wear.number("density_g_per_cm3", 0.943, 0.1, 10));
    wear.rejectUnknown();

    const json creepJ = top.sub("creep");
    StudySection creep(creepJ, "creep", file);
    if (!creepJ.is_null() && !s.laws.creepEnabled)
        throw InputError(file, "table 'creep' is given but field 'wear.creep' is false",
                         "Remove one: wear.creep = false runs without creep");
    const json creepFields = readCreepLaw(creep, s.laws);
    if (!creepJ.is_null()) s.creepLawFields = creepFields;
    creep.rejectUnknown();
}

// [evolution] and [run]: the evolution rule, the cycles and frames.
void readRunSections(StudySection& top, const std::string& file, Study& s) {
    const json evoJ = top.sub("evolution");
    StudySection evo(evoJ, "evolution", file);
    s.evolution.method = parseEvolutionMethod(evo.text("method", "variable", {"none", "fixed", "variable"}));
    s.evolution.threshold = evo.number("threshold_percent", 0.5, 1e-6, 99) / 100;
    s.evolution.interval = evo.number("interval_Mc", 0.25, 1e-9, 1e6) * 1e6;
    evo.rejectUnknown();

    const json runJ = top.sub("run");
    StudySection run(runJ, "run", file);
    s.totalCycles = run.number("cycles_Mc", 5, 1e-9, 1e6) * 1e6;
    s.framesPerCycle = run.integer("frames_per_cycle", 50, 1, 100000);
    s.dynamic = run.text("forward", "quasi-static", {"quasi-static", "dynamic"}) == "dynamic";
    if (runJ.is_object() && runJ.contains("equilibrium_jacobian"))
        throw InputError(file, "field 'run.equilibrium_jacobian' is no longer read",
                         "Remove it: the exact-stiffness solver is the only one (docs/decisions.md)");
    s.detectionThreshold = run.number("detection_threshold_mm", 0.01, 0, 100) * 1e-3;
    run.rejectUnknown();
    if (s.evolution.method == EvolutionRule::Method::Fixed && s.totalCycles / s.evolution.interval > kMaxSimulations)
        throw InputError(file, "field 'evolution.interval_Mc' = " + formatForMessage(s.evolution.interval / 1e6) + " makes " +
                                   formatForMessage(std::ceil(s.totalCycles / s.evolution.interval)) + " simulations of run.cycles_Mc = " +
                                   formatForMessage(s.totalCycles / 1e6),
                         "A run takes at most " + std::to_string(kMaxSimulations) + " simulations: give a longer interval");
}

}  // namespace

Study readStudy(const std::string& file, const std::vector<std::string>& overrides) {
    namespace fs = std::filesystem;
    json root = readTableFile(file, "study", "rigs/amti/default.toml");
    for (const std::string& o : overrides) applyOverride(root, file, o);
    const fs::path dir = fs::absolute(file).parent_path();
    const Resolver resolve = [&](const std::string& p) { return p.empty() ? p : (dir / p).lexically_normal().string(); };

    Study s;
    s.source = file;
    s.overrides = overrides;
    StudySection top(root, "", file);
    s.rig = top.text("rig", s.rig);
    s.plugins = top.texts("plugins");
    s.station = top.sub("station");
    if (!s.station.is_null() && !s.station.is_object())
        throw InputError(file, "field 'station' is not a table", "Write the rig's parameters as [station]");
    top.declare({"implant", "waveforms", "material", "wear", "creep", "evolution", "run"});
    if (root.is_object())
        for (const auto& [key, value] : root.items())
            if (value.is_object()) s.sectionsGiven.push_back(key);
    readImplantSection(top, file, resolve, s);
    readWaveformsSection(top, file, resolve, s);
    readMaterialSection(top, file, s);
    readLawSections(top, file, s);
    readRunSections(top, file, s);
    top.rejectUnknown();
    return s;
}

namespace {

json describeTransform(const SimTK::Transform& X) {
    const SimTK::Vec3 p = X.p() * 1e3, a = X.R().convertRotationToBodyFixedXYZ() * (180 / SimTK::Pi);
    return {{"translation_mm", {p[0], p[1], p[2]}}, {"rotation_deg", {a[0], a[1], a[2]}}};
}

// A placement as the run uses it: the unit and the transform (origin_mm and
// axes become translation_mm and rotation_deg of X_CM).
json describePlacement(const MeshPlacement& m) {
    json j = describeTransform(m.X_CM);
    j["unit"] = getName(m.unit);
    return j;
}

json describeVec3(const SimTK::Vec3& v) { return {v[0], v[1], v[2]}; }

// Each column as written: its name, or a table when it has a unit, a scale,
// an offset or a file of its own.
void describeColumns(const std::map<std::string, Study::Column>& columns, json& out) {
    for (const auto& [key, c] : columns) {
        json& j = out[key];
        j = c.unit.empty() && c.scale == 1 && c.offset == 0
                ? json(c.column)
                : json{{"column", c.column}, {"unit", c.unit}, {"scale", c.scale}, {"offset", c.offset}};
        if (c.file.empty()) continue;
        if (j.is_string()) j = json{{"column", c.column}};
        j["file"] = c.file;
    }
}

}  // namespace

std::string describeStudy(const Study& s) {
    json femoralPose = describeTransform(s.femoralPose);
    if (s.seatFemur) femoralPose["seat"] = true;  // only when set: unseated studies describe as they always did
    json j = {{"rig", s.rig},
              {"plugins", s.plugins},
              {"implant",
               {{"femoral", s.femoralMesh},
                {"insert", s.insertMesh},
                {"femoral_frame", describePlacement(s.femoralPlacement)},
                {"insert_frame", describePlacement(s.insertPlacement)},
                {"femoral_pose", femoralPose},
                {"insert_pose", describeTransform(s.insertPose)},
                {"side", s.side}}},
              {"waveforms",
               {{"file", s.waveformsFile},
                {"cycle_s", s.timing.period},
                {"time_unit", s.timing.timeUnit == WaveformTimeUnit::Millisecond      ? "ms"
                              : s.timing.timeUnit == WaveformTimeUnit::PercentOfCycle ? "percent"
                                                                                      : "s"},
                {"phase_shift_percent", s.timing.phaseShift * 100},
                {"close_cycle_percent", s.timing.closingSpan * 100},
                {"columns",
                 {{"time", s.timing.timeColumn}}}}},
              {"material",
               {{"model", s.material.law == FoundationMaterial::Law::Linear ? "linear" : "nonlinear"},
                {"youngs_modulus_MPa", megapascalsFromPascals(s.material.youngsModulus)},
                {"poissons_ratio", s.material.poissonsRatio}}},
              {"wear",
               {{"creep", s.laws.creepEnabled},
                {"density_g_per_cm3", gramsPerCubicCentimetreFromKilogramsPerCubicMetre(s.density)}}},
              {"evolution",
               {{"method", getName(s.evolution.method)},
                {"threshold_percent", s.evolution.threshold * 100},
                {"interval_Mc", s.evolution.interval / 1e6}}},
              {"run",
               {{"cycles_Mc", s.totalCycles / 1e6},
                {"frames_per_cycle", s.framesPerCycle},
                {"forward", s.dynamic ? "dynamic" : "quasi-static"},
                {"detection_threshold_mm", s.detectionThreshold * 1e3}}}};
    // The constant-k law as it always read (so earlier runs' fingerprints
    // still match); another law with its own fields.
    if (s.wearLawFields.is_object() && s.wearLawFields.value("law", "archard") != "archard")
        j["wear"].update(s.wearLawFields);
    else
        j["wear"]["factor_mm3_per_Nm"] = wearFactorMm3PerNmFromSi(s.laws.wearFactor),
        j["wear"]["factor_sd_mm3_per_Nm"] = wearFactorMm3PerNmFromSi(s.wearFactorSd);
    if (!s.creepLawFields.is_null()) j["creep"] = s.creepLawFields;
    // Only what the run uses: a thickness or a backing, never a dummy of both.
    if (s.thickness) j["implant"]["thickness_mm"] = *s.thickness * 1e3;
    else j["implant"]["backing"] = s.backingMesh, j["implant"]["min_thickness_mm"] = s.minThickness * 1e3;
    if (!s.thickness && std::isfinite(s.maxThickness)) j["implant"]["max_thickness_mm"] = s.maxThickness * 1e3;
    if (s.fallbackThickness && !s.thickness) j["implant"]["fallback_thickness_mm"] = *s.fallbackThickness * 1e3;
    if (const auto& a = s.flexionAxis) {
        j["implant"]["flexion_axis"] =
            a->fit ? json{{"fit", "posterior_condyles"},
                          {"min_flexion_deg", a->minFlexion * 180 / SimTK::Pi},
                          {"max_flexion_deg", a->maxFlexion * 180 / SimTK::Pi}}
                   : json{{"point_mm", describeVec3(a->givenInM.point * 1e3)},
                          {"direction", describeVec3(SimTK::Vec3(a->givenInM.direction))}};
    }
    describeColumns(s.columns, j["waveforms"]["columns"]);
    if (s.femurInInsert) {
        json& f = j["waveforms"]["femur_in_insert"];
        f["sequence"] = s.femurInInsert->sequence;
        describeColumns(s.femurInInsert->columns, f["columns"]);
    }
    if (!s.station.is_null()) j["station"] = s.station;
    if (!s.overrides.empty()) j["overrides"] = s.overrides;
    return j.dump();
}

void checkStudyInputFile(const Study& study, const std::string& field, const std::string& path) {
    namespace fs = std::filesystem;
    const std::string source = study.source.empty() ? "(study)" : study.source;
    if (path.empty())
        throw InputError(source, "field '" + field + "' is required by rig '" + study.rig + "'",
                         "Name the file (see the rig's example study: kneewear rigs)");
    if (path.size() > PATH_MAX)
        throw InputError(source, "field '" + field + "' is a path of " + std::to_string(path.size()) + " characters",
                         "A path has at most " + std::to_string(PATH_MAX));
    std::error_code ec;
    const fs::file_status status = fs::status(path, ec);
    if (ec && ec != std::errc::no_such_file_or_directory)
        throw InputError(source, "field '" + field + "' names " + path + ", which cannot be resolved: " + ec.message(),
                         "Check the path (a loop of symbolic links?)");
    if (fs::is_regular_file(status)) return;
    if (fs::exists(status))  // a FIFO would block the run, a device or folder read forever or fail
        throw InputError(source, "field '" + field + "' names " + path + ", which is not a regular file (a folder, a FIFO or a device)",
                         "Name a file");
    const std::string folder =
        study.source.empty() ? std::string("the working directory") : fs::absolute(study.source).parent_path().string();
    throw InputError(source, "field '" + field + "' names " + path + ", which does not exist",
                     "Paths in a study resolve against the study's own folder (" + folder + ")");
}

std::string describeRunFingerprint(const Study& s, const std::map<std::string, std::string>& otherInputs) {
    json contents = json::object();
    for (const auto& [field, path] : std::initializer_list<std::pair<const char*, const std::string*>>{
             {"implant.femoral", &s.femoralMesh}, {"implant.insert", &s.insertMesh},
             {"implant.backing", &s.backingMesh}, {"waveforms.file", &s.waveformsFile}})
        if (!path->empty() && !(field == std::string("implant.backing") && s.thickness))
            contents[field] = calcFileFnv1aHex(*path);
    for (const auto& [key, c] : s.columns)
        if (!c.file.empty()) contents["waveforms.columns." + key + ".file"] = calcFileFnv1aHex(c.file);
    if (s.femurInInsert)
        for (const auto& [key, c] : s.femurInInsert->columns)
            if (!c.file.empty()) contents["waveforms.femur_in_insert.columns." + key + ".file"] = calcFileFnv1aHex(c.file);
    for (const auto& [key, path] : otherInputs) contents[key] = calcFileFnv1aHex(path);
    return json{{"study", json::parse(describeStudy(s))}, {"input_contents_fnv1a", contents}}.dump();
}

}  // namespace kneewear
