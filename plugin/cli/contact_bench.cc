// Contact-evaluation benchmark: the same contact through kneewear's
// ElasticFoundationContact (on one thread and on all processors) and
// Simbody's ElasticFoundationForce, timed side by side in one run:
//   - a rigid sphere indented into a flat layer, at four layer refinements;
//   - the default implant (meshes/default) at the AMTI station's pose of
//     peak axial load in the default study.
// Simbody's model is linear with one thickness, so both run that law here.
// Three rows a case, as kneewear's cost depends on where it was last asked:
//   cold:     each evaluation 0.1 mm (twice the candidate margin) from the
//             last, so every layer subtree gathers its candidates afresh;
//   warm:     each 1 nm from the last, within the margin, so the gathered
//             candidates are reused;
//   in-cycle: (the implant) every evaluation of a simulation's static pose
//             and 50-frame quasi-static cycle of the AMTI default study, the
//             station's own contact (its law and measured thickness),
//             against Simbody at the cycle's frames.
#include <chrono>
#include <cmath>
#include <functional>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "amti/amti_study.h"
#include "cli/bench_timing.h"
#include "cli/commands.h"
#include "common/fork_join.h"
#include "common/installation.h"
#include "mesh/closed_solid.h"
#include "mesh/layer_thickness.h"
#include "mesh/mesh_generators.h"

namespace kneewear::cli {
namespace {

constexpr double kSphereRadius = 0.02;       // m
constexpr double kSphereIndentation = 2e-4;  // m; contact radius ~2.8 mm
constexpr double kSphereLayerSize = 0.03;    // m
constexpr double kLayerThickness = 0.006;    // m, the sphere's layer
constexpr double kInsertThickness = 0.007;   // m, the default insert under its dwell points
constexpr double kFemoralShell = 0.002;      // m, depth of the closed femoral solid Simbody needs
// Lifts (m) the cold and warm rows cycle through: three poses 0.1 mm apart
// (twice the candidate margin), or two 1 nm apart (well inside it).
const std::vector<double> kColdLifts{0, -1e-4, 1e-4}, kWarmLifts{0, 1e-9};

const FoundationMaterial kMaterial = FoundationMaterial::linearUhmwpe();

// One contact model between a rigid body on a free joint and a layer on
// ground: kneewear's or Simbody's.
class PosedContact {
public:
    virtual ~PosedContact() = default;
    const SimTK::MultibodySystem& getSystem() const { return m_system; }
    /// A state with the rigid body at X_GA, lifted by `lift` (m) along G's z.
    SimTK::State makeState(const SimTK::Transform& X_GA, double lift) const {
        SimTK::State s = m_system.getDefaultState();
        m_body.setQToFitTransform(s, SimTK::Transform(X_GA.R(), X_GA.p() + SimTK::Vec3(0, 0, lift)));
        return s;
    }
    /// The q of the body's lift along G's z.
    int getLiftQIndex(const SimTK::State& s) const { return m_body.getFirstQIndex(s) + 6; }
    /// Vertical force on the rigid body (N), at a state realized to Dynamics.
    double calcVerticalForce(const SimTK::State& s) const {
        return m_system.getRigidBodyForces(s, SimTK::Stage::Dynamics)[m_body.getMobilizedBodyIndex()][1][2];
    }

protected:
    PosedContact()
        : m_body(m_matter.updGround(), SimTK::Transform(),
                 SimTK::Body::Rigid(SimTK::MassProperties(1, SimTK::Vec3(0), SimTK::UnitInertia(1))),
                 SimTK::Transform()) {}
    SimTK::MultibodySystem m_system;
    SimTK::SimbodyMatterSubsystem m_matter{m_system};
    SimTK::GeneralForceSubsystem m_forces{m_system};
    SimTK::MobilizedBody::Free m_body;
};

class KneewearContact : public PosedContact {
public:
    KneewearContact(SurfaceMesh rigidInA, SurfaceMesh layerInG, double thickness, int threads) {
        ElasticFoundationParameters params;
        params.material = kMaterial;
        params.thickness = makeUniformThickness(layerInG, thickness);
        params.numThreads = threads;
        m_contact = std::make_unique<ElasticFoundationContact>(m_forces, m_body, std::move(rigidInA),
                                                               m_matter.updGround(), std::move(layerInG),
                                                               std::move(params));
        m_system.realizeTopology();
    }
    const ElasticFoundationContact& getContact() const { return *m_contact; }

private:
    std::unique_ptr<ElasticFoundationContact> m_contact;
};

// Simbody's elastic foundation: springs on every face of the closed layer
// mesh (stiffness K/h per unit area), none on the rigid geometry.
class SimbodyContact : public PosedContact {
public:
    SimbodyContact(const SurfaceMesh& closedLayerInG, const SimTK::ContactGeometry& rigid, double thickness) {
        const SimTK::ContactSetIndex set = m_contacts.createContactSet();
        m_contacts.addBody(set, m_matter.updGround(), toSimbodyMesh(closedLayerInG), SimTK::Transform());
        m_contacts.addBody(set, m_body, rigid, SimTK::Transform());
        SimTK::ElasticFoundationForce ef(m_forces, m_contacts, set);
        const double K = calcConfinedModulus(kMaterial.youngsModulus, kMaterial.poissonsRatio);
        ef.setBodyParameters(SimTK::ContactSurfaceIndex(0), K / thickness, 0, 0, 0, 0);
        m_system.realizeTopology();
    }
    static SimTK::ContactGeometry::TriangleMesh toSimbodyMesh(const SurfaceMesh& closed) {
        SimTK::PolygonalMesh poly;
        for (const SimTK::Vec3& v : closed.vertices) poly.addVertex(v);
        for (const auto& t : closed.triangles) poly.addFace(SimTK::Array_<int>(t.begin(), t.end()));
        return SimTK::ContactGeometry::TriangleMesh(poly);
    }

private:
    SimTK::GeneralContactSubsystem m_contacts{m_system};
};

// Mean wall time (us) of one contact evaluation with the body at X_GA
// lifted by q plus each of `lifts` (m) in turn.
double timePosedEvaluation(const PosedContact& model, const SimTK::Transform& X_GA, double q,
                           const std::vector<double>& lifts, double seconds) {
    const SimTK::State s = model.makeState(X_GA, q);
    return timeEvaluation(model.getSystem(), s, model.getLiftQIndex(s), lifts, seconds);
}

// Mean wall time (us) of one evaluation at each of `poses` in turn.
double timePosesEvaluation(const PosedContact& model, const std::vector<SimTK::Transform>& poses, double seconds) {
    std::vector<SimTK::State> states;
    for (const SimTK::Transform& X_GA : poses) states.push_back(model.makeState(X_GA, 0));
    const auto start = std::chrono::steady_clock::now();
    long count = 0;
    do {
        for (SimTK::State& s : states) {
            s.invalidateAllCacheAtOrAbove(SimTK::Stage::Position);
            model.getSystem().realize(s, SimTK::Stage::Dynamics);
            ++count;
        }
    } while (getSeconds(start) < seconds);
    return 1e6 * getSeconds(start) / count;
}

struct BenchCase {
    std::string name;
    SurfaceMesh rigidInA, layerInG, closedLayerInG;
    std::unique_ptr<SimTK::ContactGeometry> rigidForSimbody;
    double thickness = 0;
    SimTK::Transform X_G0;  // rigid body frame at q = 0
    double q = 0;           // evaluation height (m)
    std::vector<SimTK::Transform> cyclePoses;  // X_GA at the frames of a cycle (in-cycle row), or none
};

BenchCase makeSphereCase(int cells) {
    BenchCase c;
    c.name = "sphere";
    c.rigidInA = makeIcosphereMesh(kSphereRadius, 6);
    c.layerInG = makeRectangleMesh(kSphereLayerSize, kSphereLayerSize, cells, cells);
    c.closedLayerInG = makeSlabMesh(kSphereLayerSize, kSphereLayerSize, kLayerThickness, cells, cells);
    // Springs sit on the layer only, so Simbody's analytic sphere is as rigid as kneewear's mesh.
    c.rigidForSimbody = std::make_unique<SimTK::ContactGeometry::Sphere>(kSphereRadius);
    c.thickness = kLayerThickness;
    c.q = kSphereRadius - kSphereIndentation;
    return c;
}

// The AMTI default study's station on `threads` threads per evaluation.
AmtiStationSpec makeDefaultStationSpec(int threads) {
    Study study = readStudy(getDataDirectory() + "/rigs/amti/default.toml");
    study.threads = threads;
    return makeAmtiStationSpec(study);
}

// X_IF, the femoral body in the insert's frame, at s.
SimTK::Transform calcFemurInInsert(const ElasticFoundationContact& contact, const SimTK::State& s) {
    return ~contact.getLayerBody().getBodyTransform(s) * contact.getRigidBody().getBodyTransform(s);
}

// The default implant, insert fixed in G, femur where the AMTI station puts
// it at the peak axial load of the default study (13 % of the cycle); the
// cycle's frames for the in-cycle row.
BenchCase makeImplantCase() {
    const AmtiStationSpec spec = makeDefaultStationSpec(1);
    AmtiStation station(spec);
    const int frames = 50;
    const std::vector<SimTK::State> cycle = station.simulateCycle(station.findStaticPose(), frames);
    const ElasticFoundationContact& contact = station.getContact();
    BenchCase c;
    c.name = "implant";
    for (const SimTK::State& s : cycle) {
        station.getSystem().realize(s, SimTK::Stage::Position);
        c.cyclePoses.push_back(calcFemurInInsert(contact, s));
    }
    c.X_G0 = c.cyclePoses[frames * 13 / 100];
    c.rigidInA = spec.femoralInF;
    c.layerInG = spec.insertInI;
    // Closed solids for Simbody: the insert down to its flat underside
    // (z = 0 in I), the femoral component as a shell under its surface.
    std::vector<SimTK::Vec3> underside;
    for (const SimTK::Vec3& v : spec.insertInI.vertices) underside.emplace_back(v[0], v[1], 0);
    c.closedLayerInG = makeClosedSolid(spec.insertInI, underside);
    const std::vector<SimTK::UnitVec3> n = calcVertexNormals(spec.femoralInF);
    std::vector<SimTK::Vec3> inner;
    for (size_t v = 0; v < n.size(); ++v) inner.push_back(spec.femoralInF.vertices[v] - kFemoralShell * n[v]);
    c.rigidForSimbody = std::make_unique<SimTK::ContactGeometry::TriangleMesh>(
        SimbodyContact::toSimbodyMesh(makeClosedSolid(spec.femoralInF, inner)));
    c.thickness = kInsertThickness;
    return c;
}

// kneewear's cost of one evaluation (us) and the share of layer subtrees
// searched afresh over what `run` evaluates; `us` is the time inside the
// contact's evaluations until a caller replaces it with a wall time.
struct KneewearCost {
    double us = 0, afresh = 0;
};

KneewearCost measureCost(const ElasticFoundationContact& contact, const std::function<void()>& run) {
    const long evaluations = contact.getNumEvaluations(), searches = contact.getNumSubtreeSearches(),
               reuses = contact.getNumSubtreeReuses();
    const double seconds = contact.getEvaluationSeconds();
    run();
    const double searched = contact.getNumSubtreeSearches() - searches;
    return {1e6 * (contact.getEvaluationSeconds() - seconds) / std::max(1L, contact.getNumEvaluations() - evaluations),
            searched / std::max(1.0, searched + contact.getNumSubtreeReuses() - reuses)};
}

// In-cycle: every evaluation of repeated cycles of the station (static pose
// and 50 frames), for at least `seconds`.
KneewearCost measureInCycle(int threads, double seconds) {
    AmtiStation station(makeDefaultStationSpec(threads));
    const auto start = std::chrono::steady_clock::now();
    return measureCost(station.getContact(), [&] {
        do station.simulateCycle(station.findStaticPose(), 50);
        while (getSeconds(start) < seconds);
    });
}

struct BenchRow {
    std::string mode;
    KneewearCost one, all;
    double simbodyUs = 0;
};

void printRow(const BenchCase& c, const BenchRow& row, int inContact, int threads, double fOurs, double fTheirs,
              bool json, std::ostream& out) {
    const int elements = c.layerInG.getNumElements();
    const bool forces = row.mode != "in-cycle";  // the in-cycle row runs the station's own law
    if (json) {
        nlohmann::json j{{"case", c.name},
                         {"mode", row.mode},
                         {"elements", elements},
                         {"elements_in_contact", inContact},
                         {"threads", threads},
                         {"subtrees_searched_afresh_share", row.one.afresh},
                         {"kneewear_us_1_thread", row.one.us},
                         {"kneewear_us_threads", row.all.us},
                         {"simbody_us", row.simbodyUs},
                         {"ratio_1_thread", row.simbodyUs / row.one.us},
                         {"ratio_threads", row.simbodyUs / row.all.us}};
        if (forces) {
            j["kneewear_force_N"] = fOurs;
            j["simbody_force_N"] = fTheirs;
        }
        out << j.dump() << '\n';
        return;
    }
    out << std::setw(8) << c.name << std::setw(10) << row.mode << std::setw(10) << elements << std::setw(12)
        << inContact << std::fixed << std::setprecision(2) << std::setw(8) << row.one.afresh << std::setprecision(1)
        << std::setw(14) << row.one.us << std::setw(14) << row.all.us << std::setw(12) << row.simbodyUs
        << std::setw(9) << row.simbodyUs / row.one.us << std::setw(10) << row.simbodyUs / row.all.us;
    if (forces) out << std::setw(14) << fOurs << std::setw(14) << fTheirs;
    else out << std::setw(14) << "-" << std::setw(14) << "-";
    out << std::defaultfloat << '\n';
}

}  // namespace

int runContactBench(bool json, double seconds, std::ostream& out) {
    const int threads = std::max(2, ForkJoinPool::getNumProcessors());
    const std::string many = std::to_string(threads);
    if (!json)
        out << "kneewear bench contact: one evaluation = set q + realize(Dynamics); linear UHMWPE, one thickness "
               "(Simbody's law; in-cycle: the station's own); kneewear on 1 and "
            << many << " threads; afresh: share of layer subtrees searched afresh (1 thread)\n"
            << std::setw(8) << "case" << std::setw(10) << "mode" << std::setw(10) << "elements" << std::setw(12)
            << "in_contact" << std::setw(8) << "afresh" << std::setw(14) << "kneewear_us" << std::setw(14)
            << "kneewear_us_" + many << std::setw(12) << "simbody_us" << std::setw(9) << "ratio" << std::setw(10)
            << "ratio_" + many << std::setw(14) << "kneewear_F_N" << std::setw(14) << "simbody_F_N" << '\n';
    std::vector<BenchCase> cases;
    for (int cells : {22, 45, 90, 180}) cases.push_back(makeSphereCase(cells));
    cases.push_back(makeImplantCase());
    for (BenchCase& c : cases) {
        const KneewearContact oneThread(c.rigidInA, c.layerInG, c.thickness, 1);
        const KneewearContact allThreads(c.rigidInA, c.layerInG, c.thickness, threads);
        const SimbodyContact theirs(c.closedLayerInG, *c.rigidForSimbody, c.thickness);

        SimTK::State sOurs = oneThread.makeState(c.X_G0, c.q);
        oneThread.getSystem().realize(sOurs, SimTK::Stage::Dynamics);
        SimTK::State sTheirs = theirs.makeState(c.X_G0, c.q);
        theirs.getSystem().realize(sTheirs, SimTK::Stage::Dynamics);
        const int inContact = oneThread.getContact().getContactReport(sOurs).total.numInContact;
        const double fOurs = oneThread.calcVerticalForce(sOurs), fTheirs = theirs.calcVerticalForce(sTheirs);
        // Same physical case, or the timing compares different work.
        if (!(fOurs > 0) || !(std::abs(fOurs - fTheirs) <= 0.03 * std::abs(fTheirs)))
            throw std::runtime_error("bench contact: forces disagree on the " + c.name + " at " +
                                     std::to_string(c.layerInG.getNumElements()) + " elements: kneewear " +
                                     std::to_string(fOurs) + " N, Simbody " + std::to_string(fTheirs) +
                                     " N (tolerance 3 %)");
        // A row's time is the wall time of set q + realize(Dynamics), as
        // Simbody's is; the warm row's difference from the time inside the
        // contact is that overhead, which the in-cycle row adds to its time
        // inside the contact (the station's cycle does other work between).
        double overheadOne = 0, overheadAll = 0;
        for (const auto& [mode, lifts] : {std::pair<const char*, const std::vector<double>&>{"cold", kColdLifts},
                                           {"warm", kWarmLifts}}) {
            BenchRow row{mode, {}, {}, 0};
            const auto time = [&](const KneewearContact& model, double& overhead) {
                double wall = 0;
                KneewearCost cost = measureCost(
                    model.getContact(), [&] { wall = timePosedEvaluation(model, c.X_G0, c.q, lifts, seconds); });
                overhead = std::max(0.0, wall - cost.us);
                cost.us = wall;
                return cost;
            };
            row.one = time(oneThread, overheadOne);
            row.all = time(allThreads, overheadAll);
            row.simbodyUs = timePosedEvaluation(theirs, c.X_G0, c.q, lifts, seconds);
            printRow(c, row, inContact, threads, fOurs, fTheirs, json, out);
        }
        if (!c.cyclePoses.empty()) {
            BenchRow row{"in-cycle", measureInCycle(1, seconds), measureInCycle(threads, seconds),
                         timePosesEvaluation(theirs, c.cyclePoses, seconds)};
            row.one.us += overheadOne;
            row.all.us += overheadAll;
            printRow(c, row, inContact, threads, fOurs, fTheirs, json, out);
        }
    }
    return 0;
}

}  // namespace kneewear::cli
