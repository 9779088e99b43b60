// `kneewear verify fe [STUDY] --out DIR`: the elastic foundation against the
// FE layer (fe/fe_verification.h) at one frame of the study's cycle (by
// default its peak axial load; --frame N, or --static for the static pose).
// Both are linear here: a nonlinear study runs with the linear UHMWPE law
// (463 MPa, 0.46) for both, and says so. Writes DIR/verify_fe.json.
#include <algorithm>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "common/input_error.h"
#include "common/peak_memory.h"
#include "fe/fe_verification.h"
#include "io/result_files.h"
#include "mesh/layer_thickness.h"
#include "mesh/placement.h"
#include "registry.h"
#include "units/units.h"

namespace kneewear::cli {
namespace {


// The frame to verify: the static pose, frame N of the first cycle, or the
// cycle's frame of the largest axial_load_N (a copy: realize it before use).
SimTK::State findFrame(Rig& rig, const Study& study, int frame, bool atStatic, std::string* which) {
    SimTK::State s = rig.findStaticPose();
    if (atStatic) {
        *which = "the static pose";
        return s;
    }
    std::vector<SimTK::State> cycle = rig.simulateCycle(s, study.framesPerCycle);
    if (frame >= static_cast<int>(cycle.size()))
        throw InputError(study.source, "--frame " + std::to_string(frame) + " is past the cycle's " +
                                           std::to_string(cycle.size()) + " frames",
                         "Give 0 to " + std::to_string(cycle.size() - 1));
    for (SimTK::State& f : cycle)  // copies: realized again before their cache is read
        rig.getContact().getLayerBody().getMatterSubsystem().getSystem().realize(f, SimTK::Stage::Velocity);
    if (frame < 0) {
        double peak = -SimTK::Infinity;
        for (size_t i = 0; i < cycle.size(); ++i)
            for (const FrameOutput& o : rig.calcFrameOutputs(cycle[i]))
                if (o.name == "axial_load_N" && o.value > peak) peak = o.value, frame = static_cast<int>(i);
        if (frame < 0) frame = 0;
    }
    *which = "frame " + std::to_string(frame) + " (t = " + std::to_string(cycle[frame].getTime()) + " s)";
    return cycle[frame];
}

nlohmann::json describeLoads(const FeVerification& v, const std::vector<RegionLoad>& loads) {
    nlohmann::json j;
    for (size_t k = 0; k < v.regions.size(); ++k)
        j[v.regions[k]] = {{"force_N", loads[k].force},
                           {"contact_area_mm2", squareMillimetresFromSquareMetres(loads[k].contactArea)},
                           {"peak_pressure_MPa", megapascalsFromPascals(loads[k].peakPressure)}};
    return j;
}

// The linear foundation's force at a fixed pose is proportional to E: the
// modulus that makes it carry what the FE layer carries at that pose.
nlohmann::json describeMatchingModulus(const FeVerification& v, double E) {
    nlohmann::json j;
    for (size_t k = 0; k < v.regions.size(); ++k)
        if (v.ef[k].force > 0) j[v.regions[k]] = megapascalsFromPascals(E * v.feSamePose[k].force / v.ef[k].force);
    return j;
}

}  // namespace

int runVerifyFe(const VerifyFeCommand& c, std::ostream& out) {
    std::vector<std::string> overrides = c.overrides;
    Study study = readStudy(c.study, overrides);
    const bool replaced = study.material.law != FoundationMaterial::Law::Linear;
    if (replaced) {
        overrides.push_back("material.model=linear");
        overrides.push_back("material.youngs_modulus_MPa=463");
        study = readStudy(c.study, overrides);
    }
    if (study.insertMesh.empty()) throw InputError(c.study, "names no implant.insert", "Verify a knee study");
    std::unique_ptr<Rig> rig = makeRig(study);
    std::string which;
    SimTK::State frame = findFrame(*rig, study, c.frame, c.atStatic, &which);
    const ElasticFoundationContact& contact = rig->getContact();
    contact.getLayerBody().getMatterSubsystem().getSystem().realize(frame, SimTK::Stage::Velocity);
    const SurfaceMesh& top = contact.getLayerSurface();
    std::vector<double> depths(top.vertices.size(), study.thickness ? *study.thickness : 0.0);
    if (!study.thickness) {
        checkStudyInputFile(study, "implant.backing", study.backingMesh);
        try {
            depths = calcDepthsToBacking(top, loadPlacedSurfaceMesh(study.backingMesh, study.insertPlacement));
        } catch (const std::invalid_argument& e) {
            throw InputError(study.backingMesh, e.what(), "The FE layer needs the backing under every articular vertex");
        }
    }
    FeVerificationOptions options;
    options.layers = c.layers;
    options.tray = c.tray == "sliding" ? TraySupport::Sliding : TraySupport::Bonded;
    options.youngsModulus = study.material.youngsModulus;
    options.poissonsRatio = study.material.poissonsRatio;
    const FeVerification v = verifyFoundation(contact, frame, depths, options);
    nlohmann::json j = {{"study", c.study},
                        {"frame", which},
                        {"material", replaced ? "the study's nonlinear law replaced by linear UHMWPE (463 MPa, 0.46) for both"
                                              : "the study's linear law for both"},
                        {"youngs_modulus_MPa", megapascalsFromPascals(options.youngsModulus)},
                        {"poissons_ratio", options.poissonsRatio},
                        {"layers", c.layers},
                        {"tray", c.tray},
                        {"free_dofs", v.freeDofs},
                        {"candidates", v.numCandidates},
                        {"factor_seconds", v.factorSeconds},
                        {"factor_nonzeros", v.factorNonzeros},
                        {"solve_seconds", v.solveSeconds},
                        {"peak_memory_MB", getPeakMemoryMegabytes()},
                        {"load_matched_approach_mm", millimetresFromMetres(v.approach)},
                        {"note", "fe_load_matched moves the FE layer along its z to carry EF's force; the VV moment "
                                 "balance is not re-solved"},
                        {"matching_youngs_modulus_MPa", describeMatchingModulus(v, options.youngsModulus)},
                        {"ef", describeLoads(v, v.ef)},
                        {"fe_same_pose", describeLoads(v, v.feSamePose)},
                        {"fe", describeLoads(v, v.feLoadMatched)}};
    std::filesystem::create_directories(c.outDir);
    writeTextFile(c.outDir + "/verify_fe.json", j.dump(2) + "\n");
    if (c.json) {
        out << j.dump(2) << '\n';
        return 0;
    }
    out << "kneewear verify fe: " << c.study << " at " << which << "; " << j["material"].get<std::string>() << "\n"
        << std::left << std::setw(9) << "region" << std::right << std::setw(34) << "force N  EF / FE same pose / FE"
        << std::setw(30) << "area mm^2  EF / FE" << std::setw(30) << "peak MPa  EF / FE" << '\n'
        << std::fixed << std::setprecision(1);
    for (size_t k = 0; k < v.regions.size(); ++k)
        out << std::left << std::setw(9) << v.regions[k] << std::right << std::setw(14) << v.ef[k].force << " / "
            << std::setw(7) << v.feSamePose[k].force << " / " << std::setw(7) << v.feLoadMatched[k].force << std::setw(18)
            << squareMillimetresFromSquareMetres(v.ef[k].contactArea) << " / " << std::setw(7)
            << squareMillimetresFromSquareMetres(v.feLoadMatched[k].contactArea) << std::setw(18)
            << megapascalsFromPascals(v.ef[k].peakPressure) << " / " << std::setw(7)
            << megapascalsFromPascals(v.feLoadMatched[k].peakPressure) << '\n';
    out << std::defaultfloat << "FE: " << v.freeDofs << " free dofs, factor " << v.factorSeconds << " s, contact "
        << v.solveSeconds << " s; load-matched approach " << millimetresFromMetres(v.approach)
        << " mm (the VV moment is not re-solved)\n";
    if (j["matching_youngs_modulus_MPa"].contains("total"))
        out << std::fixed << std::setprecision(1)
            << "the foundation carries the FE layer's force at this pose with material.youngs_modulus_MPa = "
            << j["matching_youngs_modulus_MPa"]["total"].get<double>() << " (linear law)\n";
    out << "results in " << c.outDir << '\n';
    return 0;
}

}  // namespace kneewear::cli
