#include "run/study_check.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <sstream>

#include "common/input_error.h"
#include "mesh/placement.h"
#include "run/figures.h"

namespace kneewear {
namespace {

using nlohmann::json;

std::string formatNumber(double v, int digits = 3) {
    std::ostringstream s;
    s << std::setprecision(digits) << v;
    return s.str();
}

void writeElementFiles(const Rig& rig, const SimTK::State* pose, const std::string& dir) {
    const ElasticFoundationContact& contact = rig.getContact();
    const SurfaceMesh& layer = contact.getLayerSurface();
    const ElasticFoundationParameters& params = contact.getParameters();
    SimTK::State unsolved;  // the default state when no static pose was found
    if (!pose) {
        const SimTK::System& system = contact.getLayerBody().getMatterSubsystem().getSystem();
        unsolved = system.getDefaultState();
        system.realize(unsolved, SimTK::Stage::Position);
    }
    const SimTK::State& s = pose ? *pose : unsolved;
    const SimTK::Transform X_GB = contact.getLayerBody().getBodyTransform(s), X_GA = contact.getRigidBody().getBodyTransform(s);
    std::vector<double> pressure(layer.getNumElements(), 0.0);
    if (pose)
        for (const ElementContact& c : contact.getContactReport(*pose).proximity) pressure[c.element] = c.pressure;
    std::ofstream insert(dir + "/check_insert.csv");
    insert << "x_mm,y_mm,z_mm,thickness_mm,pressure_MPa,region\n" << std::setprecision(9);
    for (int e = 0; e < layer.getNumElements(); ++e) {
        const SimTK::Vec3 p = X_GB * layer.centroids[e] * 1e3;
        const std::string region =
            params.regions.names.empty() ? "all" : params.regions.names[params.regions.labels[e]];
        insert << p[0] << ',' << p[1] << ',' << p[2] << ',' << params.thickness[e] * 1e3 << ',' << pressure[e] * 1e-6
               << ',' << region << '\n';
    }
    std::ofstream femoral(dir + "/check_femoral.csv");
    femoral << "x_mm,y_mm,z_mm\n" << std::setprecision(9);
    const SurfaceMesh& rigid = contact.getRigidSurface();
    for (int e = 0; e < rigid.getNumElements(); ++e) {
        const SimTK::Vec3 p = X_GA * rigid.centroids[e] * 1e3;
        femoral << p[0] << ',' << p[1] << ',' << p[2] << '\n';
    }
    if (!insert || !femoral) throw InputError(dir, "cannot write the check's element files", "Check the folder");
}

// The rig's default state (its zero pose), realized to Position.
SimTK::State makeZeroPose(const Rig& rig) {
    const SimTK::System& system = rig.getContact().getLayerBody().getMatterSubsystem().getSystem();
    SimTK::State zero = system.getDefaultState();
    system.realize(zero, SimTK::Stage::Position);
    return zero;
}

// The gap between the rigid and the layer surfaces at the zero pose `zero`;
// none when they do not face each other. `rigidZ`: the rigid body's origin
// height there (m).
std::optional<ZeroPoseGap> calcZeroPoseGapOf(const Rig& rig, const SimTK::State& zero, double* rigidZ) {
    const ElasticFoundationContact& contact = rig.getContact();
    KneeImplant pair;
    pair.femoralInF = contact.getRigidSurface();
    pair.insertInI = contact.getLayerSurface();
    pair.X_GF0 = contact.getRigidBody().getBodyTransform(zero);
    pair.X_GI0 = contact.getLayerBody().getBodyTransform(zero);
    pair.regions = contact.getParameters().regions;
    *rigidZ = pair.X_GF0.p()[2];
    try {
        return calcZeroPoseGap(pair);
    } catch (const std::invalid_argument&) {
        return std::nullopt;
    }
}

// Warnings of a mounting a simulator would not have.
void warnOfMounting(const InsertMounting& m, std::vector<std::string>& warnings) {
    const double deg = 180 / SimTK::Pi;
    for (const auto& [tilt, plane] : {std::pair{m.sagittalTilt, "sagittal"}, std::pair{m.frontalTilt, "frontal"}})
        if (tilt && std::abs(*tilt) * deg > kMaxInsertTiltDeg)
            warnings.push_back("the insert's underside is tilted " + formatNumber(*tilt * deg) + " deg (" + plane +
                               ") from the machine's horizontal: a simulator mounts its tray square; if the tilt "
                               "is the model's surgical alignment carried over, set insert_frame so the underside "
                               "lies flat (or give it in insert_pose on purpose)");
    if (std::abs(m.axesAboveSurface) > kMaxAxesFromSurface)
        warnings.push_back("the tibial axes (IE, VV) meet " + formatNumber(m.axesAboveSurface * 1e3) +
                           " mm above the insert's articular surface (negative: below): the insert turns about a "
                           "point far from its contact, which a simulator's axes are not; move the insert frame's "
                           "origin (insert_frame.origin_mm) to where the machine's axes meet");
}

}  // namespace

InsertMounting calcInsertMounting(const SurfaceMesh& insertInI, const SurfaceMesh& undersideInI,
                                  const SimTK::Transform& X_GI0) {
    InsertMounting m;
    SimTK::Vec3 down(0);  // area-weighted normal of the faces that face down, in G
    for (int e = 0; e < undersideInI.getNumElements(); ++e) {
        const SimTK::Vec3 n_G = X_GI0.R() * SimTK::Vec3(undersideInI.normals[e]);
        if (n_G[2] < -0.9) down += undersideInI.areas[e] * n_G;
    }
    if (down.norm() > 0) {
        m.sagittalTilt = std::atan2(down[0], -down[2]);
        m.frontalTilt = std::atan2(down[1], -down[2]);
    }
    std::vector<double> z;
    for (const SimTK::Vec3& c : insertInI.centroids) z.push_back((X_GI0 * c)[2]);
    if (!z.empty()) {
        std::nth_element(z.begin(), z.begin() + z.size() / 2, z.end());
        m.axesAboveSurface = X_GI0.p()[2] - z[z.size() / 2];
    }
    return m;
}

StudyCheck checkStudy(const Study& study, Rig& rig, const std::vector<std::string>& makeWarnings,
                      const std::string& outDir, bool skipFigure, std::chrono::steady_clock::time_point start) {
    StudyCheck check;
    check.warnings = makeWarnings;
    const ElasticFoundationContact& contact = rig.getContact();
    std::vector<double> h = contact.getParameters().thickness;
    std::sort(h.begin(), h.end());
    check.thicknessMin = h.front();
    check.thicknessMax = h.back();
    check.thicknessMedian = h[h.size() / 2];
    // The rig fitted the axis while it was made; the fit alone is one mesh
    // load, not the whole implant again.
    if (study.flexionAxis && !study.flexionAxis->fit) check.givenFlexionAxis = study.flexionAxis->givenInM;
    if (study.flexionAxis && study.flexionAxis->fit)
        check.flexionAxisFit = fitFlexionAxis(loadPlacedSurfaceMesh(study.femoralMesh, study.femoralPlacement),
                                              study.flexionAxis->minFlexion, study.flexionAxis->maxFlexion);

    check.regionNames = contact.getParameters().regions.names;
    double femurZ = 0;
    const SimTK::State zero = makeZeroPose(rig);
    check.zeroPoseGap = calcZeroPoseGapOf(rig, zero, &femurZ);
    if (check.zeroPoseGap && !study.femoralMesh.empty()) {
        // A knee study (the femur's body frame is F): the gap as its
        // femoral_pose gives it, before the seat lowered or raised F to femurZ.
        if (study.seatFemur) {
            const double raised = study.femoralPose.p()[2] - femurZ;
            for (double& g : check.zeroPoseGap->perRegion) g += raised;
            check.zeroPoseGap->least += raised;
        }
        SimTK::Vec3 seat = study.femoralPose.p();
        seat[2] -= check.zeroPoseGap->least;
        check.seatTranslation = seat;
    }
    if (!study.insertMesh.empty()) {
        const SurfaceMesh underside =
            study.backingMesh.empty() || study.thickness ? SurfaceMesh{}
                                                         : loadPlacedSurfaceMesh(study.backingMesh, study.insertPlacement);
        check.insertMounting =
            calcInsertMounting(contact.getLayerSurface(), underside, contact.getLayerBody().getBodyTransform(zero));
        warnOfMounting(*check.insertMounting, check.warnings);
    }

    std::optional<SimTK::State> pose;
    try {
        pose = rig.findStaticPose();
    } catch (const std::exception& e) {
        check.staticPoseError = e.what();
    }
    if (pose) {
        const ContactReport& report = contact.getContactReport(*pose);
        const SimTK::Transform X_GB = contact.getLayerBody().getBodyTransform(*pose);
        const std::vector<std::string>& names = contact.getParameters().regions.names;
        check.totalForce = report.total.forceOnLayerInG.norm();
        for (size_t r = 0; r < report.regions.size(); ++r) {
            const ContactSummary& c = report.regions[r];
            RegionCheck rc{names.empty() ? "all" : names[r], c.forceOnLayerInG.norm(), c.contactArea,
                           ~X_GB * c.centreOfPressureInG, c.numInContact};
            check.regions.push_back(rc);
            if (rc.force < 0.1 * check.totalForce)
                check.warnings.push_back("the " + rc.name + " region carries " + formatNumber(rc.force) + " N (" +
                                         formatNumber(100 * rc.force / std::max(check.totalForce, 1e-300)) +
                                         " %) of the contact force in the static pose: does it touch?");
        }
    }
    const double h99 = h[std::min(h.size() - 1, static_cast<size_t>(0.99 * h.size()))];
    if (check.thicknessMax > 3 * h99)
        check.warnings.push_back("the thickest elements (" + formatNumber(check.thicknessMax * 1e3) +
                                 " mm) are over 3x the 99th percentile (" + formatNumber(h99 * 1e3) +
                                 " mm): rays through a gap in the backing?");

    std::filesystem::create_directories(outDir);
    writeElementFiles(rig, pose ? &*pose : nullptr, outDir);
    check.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::ofstream(outDir + "/check.json") << describeStudyCheck(check) << '\n';
    if (!skipFigure) makeFigures("plot_check.py", outDir);
    return check;
}

std::string describeStudyCheck(const StudyCheck& c) {
    json pose = json::object();
    for (const RegionCheck& r : c.regions)
        pose[r.name] = {{"force_N", r.force},
                        {"contact_area_mm2", r.contactArea * 1e6},
                        {"elements_in_contact", r.numInContact},
                        {"centre_of_pressure_in_insert_mm",
                         r.numInContact ? json{r.centreOfPressureInI[0] * 1e3, r.centreOfPressureInI[1] * 1e3,
                                               r.centreOfPressureInI[2] * 1e3}
                                        : json(nullptr)}};
    pose["total_force_N"] = c.totalForce;
    if (!c.staticPoseError.empty()) pose["error"] = c.staticPoseError;
    json j = {{"static_pose", pose},
              {"thickness_mm", {{"min", c.thicknessMin * 1e3}, {"median", c.thicknessMedian * 1e3}, {"max", c.thicknessMax * 1e3}}},
              {"warnings", c.warnings},
              {"wall_seconds", c.wallSeconds}};
    if (const auto& g = c.zeroPoseGap) {
        json gaps = {{"least", g->least * 1e3}};
        for (size_t r = 0; r < g->perRegion.size(); ++r)
            gaps[r < c.regionNames.size() ? c.regionNames[r] : "all"] =
                std::isfinite(g->perRegion[r]) ? json(g->perRegion[r] * 1e3) : json(nullptr);
        j["zero_pose_gap_mm"] = gaps;
    }
    if (const auto& t = c.seatTranslation) j["seat_translation_mm"] = {(*t)[0] * 1e3, (*t)[1] * 1e3, (*t)[2] * 1e3};
    if (const auto& m = c.insertMounting) {
        const double deg = 180 / SimTK::Pi;
        j["insert_mounting"] = {{"sagittal_tilt_deg", m->sagittalTilt ? json(*m->sagittalTilt * deg) : json(nullptr)},
                                {"frontal_tilt_deg", m->frontalTilt ? json(*m->frontalTilt * deg) : json(nullptr)},
                                {"tibial_axes_above_surface_mm", m->axesAboveSurface * 1e3}};
    }
    if (const auto& a = c.givenFlexionAxis) {
        const SimTK::Vec3 p = a->point * 1e3, d = a->direction;
        j["flexion_axis"] = {{"given", true},
                             {"frame", "the femoral file's axes, mm"},
                             {"point_mm", {p[0], p[1], p[2]}},
                             {"direction", {d[0], d[1], d[2]}}};
    }
    if (const auto& f = c.flexionAxisFit) {
        const SimTK::Vec3 p = f->axis.point * 1e3, d = f->axis.direction;
        const double deg = 180 / SimTK::Pi;
        json condyles = json::array();
        for (const CondyleCircleFit& k : f->condyles)
            condyles.push_back({{"centre_mm", {k.centre[0] * 1e3, k.centre[1] * 1e3, k.centre[2] * 1e3}},
                                {"radius_mm", k.radius * 1e3},
                                {"rms_residual_mm", k.rmsResidual * 1e3},
                                {"faces_used", k.numPoints},
                                {"faces_rejected", k.numRejected}});
        j["flexion_axis"] = {{"frame", "femoral component frame C (x anterior, y left, z superior), mm"},
                             {"point_mm", {p[0], p[1], p[2]}},
                             {"direction", {d[0], d[1], d[2]}},
                             {"tilt_deg", f->tilt * deg},
                             {"frontal_tilt_deg", f->frontalTilt * deg},
                             {"transverse_tilt_deg", f->transverseTilt * deg},
                             {"rms_residual_mm", f->rmsResidual * 1e3},
                             {"condyles", condyles},
                             {"condyle_radii_mm", {f->condyles[0].radius * 1e3, f->condyles[1].radius * 1e3}}};
    }
    return j.dump(2);
}

}  // namespace kneewear
