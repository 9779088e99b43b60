// `kneewear verify fe [STUDY] --out DIR`: the elastic foundation against the
// FE layer (fe/fe_verification.h) at one frame of the study's cycle (by
// default its peak axial load; --frame N, --time T, or --static), on the
// unworn insert or the worn one a run left (--run DIR [--simulation N]).
// FE is linear, so the foundation it is compared with is the linear one with
// the same E, nu and thickness: a nonlinear study runs with its linear
// UHMWPE law (463 MPa, 0.46) for both, says so, and its own nonlinear
// foundation at the same frame is reported beside them. Writes DIR/
// verify_fe.json, pressure.vtp (the pressure maps and their difference),
// section.csv (the subsurface stresses in the plane through their peak) and
// the figures pressure_maps.png and section.png.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli/commands.h"
#include "common/input_error.h"
#include "common/peak_memory.h"
#include "fe/fe_verification.h"
#include "io/result_files.h"
#include "machine/knee_study.h"
#include "measure/run_damage.h"
#include "measure/worn_surface.h"
#include "mesh/placement.h"
#include "registry.h"
#include "run/figures.h"
#include "units/units.h"

namespace kneewear::cli {
namespace {

struct FrameChoice {
    int index = -1;  ///< the cycle's frame; -1 for the static pose
    std::string description;
};

// Realizes a copied state again: its cache is not copied up to date.
void realizeCopy(const Rig& rig, SimTK::State& s) {
    rig.getContact().getLayerBody().getMatterSubsystem().getSystem().realize(s, SimTK::Stage::Velocity);
}

// The frame to verify (realized): the static pose, frame N of the first
// cycle, the frame nearest time T, or the frame of the largest axial_load_N.
SimTK::State findFrame(Rig& rig, const Study& study, const VerifyFeCommand& c, FrameChoice* choice) {
    SimTK::State s = rig.findStaticPose();
    if (c.atStatic) {
        *choice = {-1, "the static pose"};
        realizeCopy(rig, s);
        return s;
    }
    std::vector<SimTK::State> cycle = rig.simulateCycle(s, study.framesPerCycle);
    const int n = static_cast<int>(cycle.size());
    int frame = c.frame;
    if (c.time >= 0) frame = static_cast<int>(std::lround(std::fmod(c.time, rig.getCycleDuration()) / rig.getCycleDuration() * n)) % n;
    if (frame >= n)
        throw InputError(study.source, "--frame " + std::to_string(frame) + " is past the cycle's " + std::to_string(n) + " frames",
                         "Give 0 to " + std::to_string(n - 1));
    for (SimTK::State& f : cycle) realizeCopy(rig, f);
    if (frame < 0) {
        double peak = -SimTK::Infinity;
        for (int i = 0; i < n; ++i)
            for (const FrameOutput& o : rig.calcFrameOutputs(cycle[i]))
                if (o.name == "axial_load_N" && o.value > peak) peak = o.value, frame = i;
        frame = std::max(frame, 0);
    }
    std::ostringstream d;
    d << "frame " << frame << " (t = " << cycle[frame].getTime() - cycle[0].getTime() << " s into the cycle)";
    *choice = {frame, d.str()};
    SimTK::State chosen = cycle[frame];
    realizeCopy(rig, chosen);
    return chosen;
}

// The articular surface the FE layer is meshed from, in the insert's frame,
// and each vertex's depth straight down to the backing: the damage taken off
// by vertex (measure/worn_surface.h), as `kneewear export worn` writes it.
std::pair<SurfaceMesh, std::vector<double>> findLayer(const Study& study, const ElasticFoundationContact& contact,
                                                      const DamageState& damage) {
    const SurfaceMesh& unworn = contact.getLayerSurface();
    const SurfaceMesh top = calcWornSurfaceByVertex(unworn, getWornDepths(damage, WornPart::Damage));
    std::vector<double> depths(top.vertices.size());
    if (study.thickness) {
        for (size_t v = 0; v < depths.size(); ++v) depths[v] = *study.thickness - (unworn.vertices[v][2] - top.vertices[v][2]);
        return {top, depths};
    }
    checkStudyInputFile(study, "implant.backing", study.backingMesh);
    try {
        return {top, calcDepthsToBacking(top, loadPlacedSurfaceMesh(study.backingMesh, study.insertPlacement))};
    } catch (const std::invalid_argument& e) {
        throw InputError(study.backingMesh, e.what(), "The FE layer needs the backing under every articular vertex");
    }
}

nlohmann::json describeLoads(const std::vector<std::string>& regions, const std::vector<RegionLoad>& loads) {
    nlohmann::json j;
    for (size_t k = 0; k < regions.size(); ++k) {
        const RegionLoad& r = loads[k];
        j[regions[k]] = {{"force_N", r.force},
                         {"contact_area_mm2", squareMillimetresFromSquareMetres(r.contactArea)},
                         {"peak_pressure_MPa", megapascalsFromPascals(r.peakPressure)},
                         {"mean_pressure_MPa", megapascalsFromPascals(r.meanPressure)},
                         {"centre_of_pressure_mm", nlohmann::json::array()}};
        if (r.force > 0)
            j[regions[k]]["centre_of_pressure_mm"] = {millimetresFromMetres(r.centreOfPressure[0]),
                                                      millimetresFromMetres(r.centreOfPressure[1])};
    }
    return j;
}

nlohmann::json describeSubsurface(const std::vector<std::string>& regions, const std::vector<SubsurfaceStress>& s) {
    const auto one = [](const SubsurfaceStress& m) {
        return nlohmann::json{{"von_mises_max_MPa", megapascalsFromPascals(m.vonMises)},
                              {"depth_mm", millimetresFromMetres(m.vonMisesDepth)},
                              {"max_shear_max_MPa", megapascalsFromPascals(m.maxShear)},
                              {"max_shear_depth_mm", millimetresFromMetres(m.maxShearDepth)},
                              {"von_mises_at_mm",
                               {millimetresFromMetres(m.vonMisesAt[0]), millimetresFromMetres(m.vonMisesAt[1]),
                                millimetresFromMetres(m.vonMisesAt[2])}}};
    };
    nlohmann::json j = one(s.back());  // the total's at the top, each region's below
    for (size_t k = 0; k + 1 < regions.size(); ++k) j[regions[k]] = one(s[k]);
    return j;
}

nlohmann::json describeFeLayer(const std::vector<std::string>& regions, const FeLayerVerification& fe) {
    nlohmann::json j = describeLoads(regions, fe.loadMatched.loads);
    j["tray"] = fe.tray == TraySupport::Bonded ? "bonded" : "sliding";
    j["same_pose"] = describeLoads(regions, fe.samePose.loads);
    j["subsurface"] = describeSubsurface(regions, fe.subsurface);
    j["load_matched_approach_mm"] = millimetresFromMetres(fe.approach);
    j["free_dofs"] = fe.freeDofs;
    j["candidates"] = fe.numCandidates;
    j["factor_nonzeros"] = fe.factorNonzeros;
    j["factor_seconds"] = fe.factorSeconds;
    j["solve_seconds"] = fe.solveSeconds;
    return j;
}

// The linear foundation's force at a fixed pose is proportional to E: the
// modulus that makes it carry what the FE layer carries at that pose.
nlohmann::json describeMatchingModulus(const std::vector<std::string>& regions, const FoundationField& ef,
                                       const FeLayerVerification& fe, double E) {
    nlohmann::json j;
    for (size_t k = 0; k < regions.size(); ++k)
        if (ef.loads[k].force > 0) j[regions[k]] = megapascalsFromPascals(E * fe.samePose.loads[k].force / ef.loads[k].force);
    return j;
}

// The wedges under the plane y = y_peak through the largest von Mises
// stress: a sagittal section for a knee's insert.
std::string formatSection(const FeLayerVerification& fe) {
    const double y = fe.subsurface.back().vonMisesAt[1];
    std::ostringstream out;
    out << "x_mm,z_mm,depth_mm,von_mises_MPa,max_shear_MPa\n" << std::setprecision(8);
    for (size_t w = 0; w < fe.mesh.wedges.size(); ++w) {
        double lo = SimTK::Infinity, hi = -SimTK::Infinity;
        SimTK::Vec3 centre(0);
        for (int n : fe.mesh.wedges[w]) lo = std::min(lo, fe.mesh.nodes[n][1]), hi = std::max(hi, fe.mesh.nodes[n][1]), centre += fe.mesh.nodes[n] / 6;
        if (lo > y || hi < y) continue;
        out << millimetresFromMetres(centre[0]) << ',' << millimetresFromMetres(centre[2]) << ','
            << millimetresFromMetres(fe.wedgeDepth[w]) << ',' << megapascalsFromPascals(fe.wedgeVonMises[w]) << ','
            << megapascalsFromPascals(fe.wedgeMaxShear[w]) << '\n';
    }
    return out.str();
}

std::vector<double> toMegapascals(std::vector<double> p) {
    for (double& x : p) x = megapascalsFromPascals(x);
    return p;
}

void printTable(std::ostream& out, const std::vector<std::string>& regions, const FoundationField& ef,
                const FeLayerVerification& fe, const std::string& feName) {
    out << std::left << std::setw(9) << "region" << std::right << std::setw(34) << "force N  EF / FE same pose / FE"
        << std::setw(24) << "area mm^2  EF / FE" << std::setw(22) << "peak MPa  EF / FE" << std::setw(30)
        << "von Mises MPa at depth mm\n"
        << std::fixed << std::setprecision(1);
    for (size_t k = 0; k < regions.size(); ++k)
        out << std::left << std::setw(9) << regions[k] << std::right << std::setw(14) << ef.loads[k].force << " / "
            << std::setw(7) << fe.samePose.loads[k].force << " / " << std::setw(7) << fe.loadMatched.loads[k].force
            << std::setw(14) << squareMillimetresFromSquareMetres(ef.loads[k].contactArea) << " / " << std::setw(6)
            << squareMillimetresFromSquareMetres(fe.loadMatched.loads[k].contactArea) << std::setw(13)
            << megapascalsFromPascals(ef.loads[k].peakPressure) << " / " << std::setw(5)
            << megapascalsFromPascals(fe.loadMatched.loads[k].peakPressure) << std::setw(14)
            << megapascalsFromPascals(fe.subsurface[k].vonMises) << " at " << std::setprecision(2)
            << millimetresFromMetres(fe.subsurface[k].vonMisesDepth) << std::setprecision(1) << '\n';
    out << std::defaultfloat << std::setprecision(3) << feName << " (" << (fe.tray == TraySupport::Bonded ? "bonded" : "sliding") << " tray): "
        << fe.freeDofs << " free dofs, factor " << fe.factorSeconds << " s, contact and stresses " << fe.solveSeconds
        << " s; load-matched approach " << millimetresFromMetres(fe.approach) << " mm (the VV moment is not re-solved)\n";
}

}  // namespace

int runVerifyFe(const VerifyFeCommand& c, std::ostream& out) {
    if (c.simulation > 0 && c.runDir.empty())
        throw InputError(c.study, "--simulation " + std::to_string(c.simulation) + " was given without --run",
                         "Give the run's folder with --run DIR");
    if ((c.atStatic ? 1 : 0) + (c.frame >= 0 ? 1 : 0) + (c.time >= 0 ? 1 : 0) > 1)
        throw InputError(c.study, "more than one of --static, --frame and --time", "Give one of them");
    const Study given = readStudy(c.study, c.overrides);
    if (given.insertMesh.empty()) throw InputError(c.study, "names no implant.insert", "Verify a knee study");
    DamageState damage;
    if (!c.runDir.empty()) damage = readRunDamage(c.runDir, given, loadKneeImplant(given), c.simulation);
    const bool replaced = given.material.law != FoundationMaterial::Law::Linear;
    std::vector<std::string> overrides = c.overrides;
    if (replaced) {
        overrides.push_back("material.model=linear");
        overrides.push_back("material.youngs_modulus_MPa=463");
    }
    const Study study = replaced ? readStudy(c.study, overrides) : given;
    std::unique_ptr<Rig> rig = makeRig(study);
    if (!c.runDir.empty()) rig->updDamageField().commit(damage);
    FrameChoice choice;
    const SimTK::State frame = findFrame(*rig, study, c, &choice);
    const ElasticFoundationContact& contact = rig->getContact();
    std::vector<std::string> regions = contact.getParameters().regions.names;
    regions.push_back("total");
    const FoundationField ef = summarizeFoundation(contact, frame);
    if (!(ef.loads.back().force > 0))
        throw std::runtime_error("kneewear verify fe: the elastic foundation has no contact at " + choice.description +
                                 " of " + c.study + ": nothing to verify there");

    FoundationField efStudy;  // the study's own nonlinear foundation at the same frame
    if (replaced) {
        std::unique_ptr<Rig> own = makeRig(given);
        if (!c.runDir.empty()) own->updDamageField().commit(damage);
        VerifyFeCommand same = c;
        same.atStatic = choice.index < 0, same.frame = choice.index, same.time = -1;
        FrameChoice ignored;
        efStudy = summarizeFoundation(own->getContact(), findFrame(*own, given, same, &ignored));
    }

    const auto [top, depths] = findLayer(study, contact, rig->updDamageField().getState());
    FeVerificationOptions options;
    options.layers = c.layers;
    options.youngsModulus = study.material.youngsModulus;
    options.poissonsRatio = study.material.poissonsRatio;
    const SurfaceMesh rigidInI = findRigidSurfaceInLayer(contact, frame);
    std::vector<FeLayerVerification> fe;  // the first is `fe`, the primary
    for (const TraySupport tray : {TraySupport::Bonded, TraySupport::Sliding}) {
        if (c.tray != "both" && (tray == TraySupport::Bonded) != (c.tray == "bonded")) continue;
        options.tray = tray;
        try {
            fe.push_back(verifyFeLayer(top, contact.getParameters().regions, depths, rigidInI, ef.loads.back().force, options));
        } catch (const std::runtime_error& e) {
            throw std::runtime_error(std::string(e.what()) + ", at " + choice.description + " of " + c.study);
        }
    }

    nlohmann::json j = {
        {"study", c.study},
        {"frame", choice.description},
        {"frame_index", choice.index},
        {"insert", c.runDir.empty() ? "unworn"
                                    : "worn: " + c.runDir + " after " + std::to_string(damage.cycles / 1e6) + " Mc (" +
                                          std::to_string(damage.simulations) + " simulations), the damage taken off by vertex"},
        {"material", replaced ? "the study's nonlinear law replaced by linear UHMWPE (463 MPa, 0.46) for ef and fe; "
                                "ef_study is the study's own law at the same frame"
                              : "the study's linear law for both"},
        {"youngs_modulus_MPa", megapascalsFromPascals(options.youngsModulus)},
        {"poissons_ratio", options.poissonsRatio},
        {"layers", c.layers},
        {"factor_seconds", fe.front().factorSeconds},
        {"solve_seconds", fe.front().solveSeconds},
        {"peak_memory_MB", getPeakMemoryMegabytes()},
        {"note", "fe carries ef's axial force by moving the FE layer along its z (fe.same_pose: at ef's pose); the VV "
                 "moment balance is not re-solved"},
        {"matching_youngs_modulus_MPa", describeMatchingModulus(regions, ef, fe.front(), options.youngsModulus)},
        {"ef", describeLoads(regions, ef.loads)}};
    if (replaced) j["ef_study"] = describeLoads(regions, efStudy.loads);
    for (const FeLayerVerification& f : fe)
        j[&f == &fe.front() ? "fe" : "fe_sliding"] = describeFeLayer(regions, f);

    std::filesystem::create_directories(c.outDir);
    writeTextFile(c.outDir + "/verify_fe.json", j.dump(2) + "\n");
    std::vector<NamedColumn> cells = {{"ef_pressure_MPa", toMegapascals(ef.elementPressure)},
                                      {"fe_pressure_MPa", toMegapascals(fe.front().loadMatched.elementPressure)}};
    std::vector<double> difference(cells[1].second);
    for (size_t e = 0; e < difference.size(); ++e) difference[e] -= cells[0].second[e];
    cells.emplace_back("fe_minus_ef_pressure_MPa", std::move(difference));
    if (fe.size() > 1) cells.emplace_back("fe_sliding_pressure_MPa", toMegapascals(fe.back().loadMatched.elementPressure));
    if (replaced) cells.emplace_back("ef_study_pressure_MPa", toMegapascals(efStudy.elementPressure));
    writeVtp(c.outDir + "/pressure.vtp", top, cells);
    writeTextFile(c.outDir + "/section.csv", formatSection(fe.front()));
    if (c.json) out << j.dump(2) << '\n';
    else {
        out << "kneewear verify fe: " << c.study << " at " << choice.description << ", " << j["insert"].get<std::string>()
            << "; " << j["material"].get<std::string>() << '\n';
        for (const FeLayerVerification& f : fe) printTable(out, regions, ef, f, &f == &fe.front() ? "fe" : "fe_sliding");
        if (replaced)
            out << std::fixed << std::setprecision(1) << "the study's own law: force " << efStudy.loads.back().force << " N, area "
                << squareMillimetresFromSquareMetres(efStudy.loads.back().contactArea) << " mm^2, peak "
                << megapascalsFromPascals(efStudy.loads.back().peakPressure) << " MPa\n" << std::defaultfloat;
        if (j["matching_youngs_modulus_MPa"].contains("total"))
            out << std::fixed << std::setprecision(1)
                << "the foundation carries the FE layer's force at this pose with material.youngs_modulus_MPa = "
                << j["matching_youngs_modulus_MPa"]["total"].get<double>() << " (linear law)\n" << std::defaultfloat;
        out << "results in " << c.outDir << '\n';
    }
    if (!c.skipFigures) makeFigures("plot_verify_fe.py", c.outDir);
    return 0;
}

}  // namespace kneewear::cli
