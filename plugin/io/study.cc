#include "io/study.h"

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <toml++/toml.h>

#include "common/fnv1a.h"
#include "common/input_error.h"
#include "io/study_section.h"

namespace kneewear {
namespace {

using nlohmann::json;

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

SimTK::Transform readPose(StudySection& parent, const std::string& key, const SimTK::Transform& fallback) {
    const json j = parent.sub(key);
    if (j.is_null()) return fallback;
    StudySection s(j, parent.path(key), parent.getFile());
    const SimTK::Vec3 p = s.vec3("translation_mm", fallback.p() * 1e3) * 1e-3;
    const SimTK::Vec3 a = s.vec3("rotation_deg", SimTK::Vec3(0)) * (SimTK::Pi / 180);
    s.rejectUnknown();
    const SimTK::Rotation R(SimTK::BodyRotationSequence, a[0], SimTK::XAxis, a[1], SimTK::YAxis, a[2], SimTK::ZAxis);
    return SimTK::Transform(R, p);
}

}  // namespace

Study readStudy(const std::string& file) {
    namespace fs = std::filesystem;
    std::error_code ec;
    if (!fs::exists(file, ec)) throw InputError(file, "study file does not exist", "Check the path");
    if (!fs::is_regular_file(file, ec))
        throw InputError(file, "is not a regular file (a directory or a device?)", "Name a .toml or .json study file");
    json root;
    const bool isJson = fs::path(file).extension() == ".json";
    try {
        if (isJson) {
            std::ifstream in(file);
            root = json::parse(in);
        } else {
            root = toJson(toml::parse_file(file));
        }
    } catch (const toml::parse_error& e) {
        throw InputError(file + ":" + std::to_string(e.source().begin.line),
                         std::string("is not valid TOML: ") + std::string(e.description()),
                         "Fix the syntax (see rigs/amti/default.toml)");
    } catch (const json::exception& e) {
        throw InputError(file, std::string("is not valid JSON: ") + e.what(), "Fix the syntax");
    }
    const fs::path dir = fs::absolute(file).parent_path();
    auto resolve = [&](const std::string& p) { return p.empty() ? p : (dir / p).lexically_normal().string(); };

    Study s;
    s.source = file;
    StudySection top(root, "", file);
    s.rig = top.text("rig", s.rig);
    s.plugins = top.texts("plugins");
    s.station = top.sub("station");
    if (!s.station.is_null() && !s.station.is_object())
        throw InputError(file, "field 'station' is not a table", "Write the rig's parameters as [station]");
    top.declare({"implant", "waveforms", "material", "wear", "evolution", "run"});
    if (root.is_object())
        for (const auto& [key, value] : root.items())
            if (value.is_object()) s.sectionsGiven.push_back(key);

    const json implantJ = top.sub("implant");
    StudySection implant(implantJ, "implant", file);
    s.femoralMesh = resolve(implant.text("femoral", ""));
    s.insertMesh = resolve(implant.text("insert", ""));
    s.backingMesh = resolve(implant.text("backing", ""));
    s.meshUnit = parseLengthUnit(implant.text("unit", "mm", {"mm", "m"}), file + ": implant.unit");
    if (const double t = implant.number("thickness_mm", 0, 0, 1e3); t > 0) s.thickness = t * 1e-3;
    s.femoralPose = readPose(implant, "femoral_pose", SimTK::Transform(SimTK::Vec3(0, 0, 0.045)));
    s.insertPose = readPose(implant, "insert_pose", SimTK::Transform());
    s.medialSide = implant.text("medial_side", s.medialSide, {"-y", "+y"});
    implant.rejectUnknown();

    const json wavesJ = top.sub("waveforms");
    StudySection waves(wavesJ, "waveforms", file);
    s.waveformsFile = resolve(waves.text("file", ""));
    s.cyclePeriod = waves.number("cycle_s", s.cyclePeriod, 1e-3, 1e3);
    const json colsJ = waves.sub("columns");
    StudySection cols(colsJ, "waveforms.columns", file);
    s.timeColumn = cols.text("time", s.timeColumn);
    if (colsJ.is_object())
        for (const auto& [key, value] : colsJ.items())
            if (key != "time") s.columns[key] = cols.text(key, "");
    waves.rejectUnknown();

    const json matJ = top.sub("material");
    StudySection mat(matJ, "material", file);
    const std::string model = mat.text("model", "nonlinear", {"linear", "nonlinear"});
    s.material = model == "linear" ? FoundationMaterial::linearUhmwpe() : FoundationMaterial::nonlinearUhmwpe();
    s.material.youngsModulus = pascalsFromMegapascals(mat.number("youngs_modulus_MPa", 463, 1e-3, 1e6));
    s.material.poissonsRatio = mat.number("poissons_ratio", 0.46, 0, 0.499);
    mat.rejectUnknown();

    const json wearJ = top.sub("wear");
    StudySection wear(wearJ, "wear", file);
    s.laws.wearFactor = wearFactorSiFromMm3PerNm(wear.number("factor_mm3_per_Nm", 2.59e-7, 0, 1));
    s.wearFactorSd = wearFactorSiFromMm3PerNm(wear.number("factor_sd_mm3_per_Nm", 0.63e-7, 0, 1));
    s.laws.creepEnabled = wear.flag("creep", true);
    s.density = kilogramsPerCubicMetreFromGramsPerCubicCentimetre(wear.number("density_g_per_cm3", 0.943, 0.1, 10));
    wear.rejectUnknown();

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
    s.detectionThreshold = run.number("detection_threshold_mm", 0.01, 0, 100) * 1e-3;
    run.rejectUnknown();
    top.rejectUnknown();

    return s;
}

std::string describeStudy(const Study& s) {
    const SimTK::Vec3 fp = s.femoralPose.p() * 1e3, ip = s.insertPose.p() * 1e3;
    const SimTK::Vec3 fa = s.femoralPose.R().convertRotationToBodyFixedXYZ() * (180 / SimTK::Pi);
    const SimTK::Vec3 ia = s.insertPose.R().convertRotationToBodyFixedXYZ() * (180 / SimTK::Pi);
    json j = {{"rig", s.rig},
              {"plugins", s.plugins},
              {"implant",
               {{"femoral", s.femoralMesh},
                {"insert", s.insertMesh},
                {"unit", getName(s.meshUnit)},
                {"femoral_pose", {{"translation_mm", {fp[0], fp[1], fp[2]}}, {"rotation_deg", {fa[0], fa[1], fa[2]}}}},
                {"insert_pose", {{"translation_mm", {ip[0], ip[1], ip[2]}}, {"rotation_deg", {ia[0], ia[1], ia[2]}}}},
                {"medial_side", s.medialSide}}},
              {"waveforms",
               {{"file", s.waveformsFile},
                {"cycle_s", s.cyclePeriod},
                {"columns",
                 {{"time", s.timeColumn}}}}},
              {"material",
               {{"model", s.material.law == FoundationMaterial::Law::Linear ? "linear" : "nonlinear"},
                {"youngs_modulus_MPa", megapascalsFromPascals(s.material.youngsModulus)},
                {"poissons_ratio", s.material.poissonsRatio}}},
              {"wear",
               {{"factor_mm3_per_Nm", wearFactorMm3PerNmFromSi(s.laws.wearFactor)},
                {"factor_sd_mm3_per_Nm", wearFactorMm3PerNmFromSi(s.wearFactorSd)},
                {"creep", s.laws.creepEnabled},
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
    // Only what the run uses: a thickness or a backing, never a dummy of both.
    if (s.thickness) j["implant"]["thickness_mm"] = *s.thickness * 1e3;
    else j["implant"]["backing"] = s.backingMesh;
    for (const auto& [key, column] : s.columns) j["waveforms"]["columns"][key] = column;
    if (!s.station.is_null()) j["station"] = s.station;
    return j.dump();
}

void checkStudyInputFile(const Study& study, const std::string& field, const std::string& path) {
    namespace fs = std::filesystem;
    std::error_code ec;
    if (path.empty())
        throw InputError(study.source.empty() ? "(study)" : study.source,
                         "field '" + field + "' is required by rig '" + study.rig + "'",
                         "Name the file (see the rig's example study: kneewear rigs)");
    if (fs::exists(path, ec)) return;
    const std::string folder =
        study.source.empty() ? std::string("the working directory") : fs::absolute(study.source).parent_path().string();
    throw InputError(study.source.empty() ? "(study)" : study.source,
                     "field '" + field + "' names " + path + ", which does not exist",
                     "Paths in a study resolve against the study's own folder (" + folder + ")");
}

std::string describeRunFingerprint(const Study& s) {
    json contents = json::object();
    for (const auto& [field, path] : std::initializer_list<std::pair<const char*, const std::string*>>{
             {"implant.femoral", &s.femoralMesh}, {"implant.insert", &s.insertMesh},
             {"implant.backing", &s.backingMesh}, {"waveforms.file", &s.waveformsFile}})
        if (!path->empty() && !(field == std::string("implant.backing") && s.thickness))
            contents[field] = calcFileFnv1aHex(*path);
    return json{{"study", json::parse(describeStudy(s))}, {"input_contents_fnv1a", contents}}.dump();
}

}  // namespace kneewear
