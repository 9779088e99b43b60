// Contact-evaluation benchmark: the same contact through kneewear's
// ElasticFoundationContact (on one thread and on all processors) and
// Simbody's ElasticFoundationForce, timed side by side in one run:
//   - a rigid sphere indented into a flat layer, at four layer refinements;
//   - the default implant (meshes/default) at the AMTI station's pose of
//     peak axial load in the default study.
// Simbody's model is linear with one thickness, so both run that law here.
#include <cmath>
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

const FoundationMaterial kMaterial = FoundationMaterial::linearUhmwpe();

// A body on a vertical slider: q = 0 puts its frame at X_G0, q > 0 lifts it
// along G's z.
SimTK::MobilizedBody::Slider addVerticalSlider(SimTK::SimbodyMatterSubsystem& matter, const SimTK::Transform& X_G0) {
    const SimTK::Transform X_xToZ(SimTK::Rotation(-SimTK::Pi / 2, SimTK::YAxis));  // the slider moves along x
    const SimTK::Body::Rigid body(SimTK::MassProperties(1, SimTK::Vec3(0), SimTK::UnitInertia(1)));
    return SimTK::MobilizedBody::Slider(matter.updGround(), X_xToZ, body, ~X_G0 * X_xToZ);
}

// One contact model between a rigid body on a vertical slider and a layer on
// ground: kneewear's or Simbody's.
class SliderContact {
public:
    virtual ~SliderContact() = default;
    const SimTK::MultibodySystem& getSystem() const { return m_system; }
    const SimTK::MobilizedBody::Slider& getSlider() const { return m_slider; }
    /// Vertical force on the rigid body (N), at a state realized to Dynamics.
    double calcVerticalForce(const SimTK::State& s) const {
        return m_system.getRigidBodyForces(s, SimTK::Stage::Dynamics)[m_slider.getMobilizedBodyIndex()][1][2];
    }

protected:
    explicit SliderContact(const SimTK::Transform& X_G0) : m_slider(addVerticalSlider(m_matter, X_G0)) {}
    SimTK::MultibodySystem m_system;
    SimTK::SimbodyMatterSubsystem m_matter{m_system};
    SimTK::GeneralForceSubsystem m_forces{m_system};
    SimTK::MobilizedBody::Slider m_slider;
};

class KneewearContact : public SliderContact {
public:
    KneewearContact(SurfaceMesh rigidInA, SurfaceMesh layerInG, double thickness, int threads,
                    const SimTK::Transform& X_G0)
        : SliderContact(X_G0) {
        ElasticFoundationParameters params;
        params.material = kMaterial;
        params.thickness = makeUniformThickness(layerInG, thickness);
        params.numThreads = threads;
        m_contact = std::make_unique<ElasticFoundationContact>(m_forces, m_slider, std::move(rigidInA),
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
class SimbodyContact : public SliderContact {
public:
    SimbodyContact(const SurfaceMesh& closedLayerInG, const SimTK::ContactGeometry& rigid, double thickness,
                   const SimTK::Transform& X_G0)
        : SliderContact(X_G0) {
        const SimTK::ContactSetIndex set = m_contacts.createContactSet();
        m_contacts.addBody(set, m_matter.updGround(), toSimbodyMesh(closedLayerInG), SimTK::Transform());
        m_contacts.addBody(set, m_slider, rigid, SimTK::Transform());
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

// Mean wall time (us) of one contact evaluation with the slider at q (m),
// alternating by 1 nm.
double timeSliderEvaluation(const SliderContact& model, double q, double seconds) {
    SimTK::State s = model.getSystem().getDefaultState();
    model.getSlider().setQ(s, q);
    return timeEvaluation(model.getSystem(), s, model.getSlider().getFirstQIndex(s), 1e-9, seconds);
}

struct BenchCase {
    std::string name;
    SurfaceMesh rigidInA, layerInG, closedLayerInG;
    std::unique_ptr<SimTK::ContactGeometry> rigidForSimbody;
    double thickness = 0;
    SimTK::Transform X_G0;  // rigid body frame at q = 0
    double q = 0;           // evaluation height (m)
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

// The default implant, insert fixed in G, femur where the AMTI station puts
// it at the peak axial load of the default study (13 % of the cycle).
BenchCase makeImplantCase() {
    const AmtiStationSpec spec = makeAmtiStationSpec(readStudy(getDataDirectory() + "/rigs/amti/default.toml"));
    AmtiStation station(spec);
    const int frames = 50;
    SimTK::State s = station.simulateCycle(station.findStaticPose(), frames)[frames * 13 / 100];
    station.getSystem().realize(s, SimTK::Stage::Position);
    const ElasticFoundationContact& contact = station.getContact();
    BenchCase c;
    c.name = "implant";
    c.X_G0 = ~contact.getLayerBody().getBodyTransform(s) * contact.getRigidBody().getBodyTransform(s);  // X_IF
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

}  // namespace

int runContactBench(bool json, double seconds, std::ostream& out) {
    const int threads = std::max(2, ForkJoinPool::getNumProcessors());
    const std::string many = std::to_string(threads);
    if (!json)
        out << "kneewear bench contact: one evaluation = set q + realize(Dynamics); linear UHMWPE, one thickness "
               "(Simbody's law); kneewear on 1 and "
            << many << " threads\n"
            << std::setw(8) << "case" << std::setw(10) << "elements" << std::setw(12) << "in_contact"
            << std::setw(14) << "kneewear_us" << std::setw(14) << "kneewear_us_" + many << std::setw(12)
            << "simbody_us" << std::setw(9) << "ratio" << std::setw(10) << "ratio_" + many << std::setw(14)
            << "kneewear_F_N" << std::setw(14) << "simbody_F_N" << '\n';
    std::vector<BenchCase> cases;
    for (int cells : {22, 45, 90, 180}) cases.push_back(makeSphereCase(cells));
    cases.push_back(makeImplantCase());
    for (BenchCase& c : cases) {
        const KneewearContact oneThread(c.rigidInA, c.layerInG, c.thickness, 1, c.X_G0);
        const KneewearContact allThreads(c.rigidInA, c.layerInG, c.thickness, threads, c.X_G0);
        const SimbodyContact theirs(c.closedLayerInG, *c.rigidForSimbody, c.thickness, c.X_G0);

        SimTK::State sOurs = oneThread.getSystem().getDefaultState();
        oneThread.getSlider().setQ(sOurs, c.q);
        oneThread.getSystem().realize(sOurs, SimTK::Stage::Dynamics);
        SimTK::State sTheirs = theirs.getSystem().getDefaultState();
        theirs.getSlider().setQ(sTheirs, c.q);
        theirs.getSystem().realize(sTheirs, SimTK::Stage::Dynamics);
        const ContactReport& report = oneThread.getContact().getContactReport(sOurs);
        const double fOurs = oneThread.calcVerticalForce(sOurs), fTheirs = theirs.calcVerticalForce(sTheirs);
        // Same physical case, or the timing compares different work.
        if (!(fOurs > 0) || !(std::abs(fOurs - fTheirs) <= 0.03 * std::abs(fTheirs)))
            throw std::runtime_error("bench contact: forces disagree on the " + c.name + " at " +
                                     std::to_string(c.layerInG.getNumElements()) + " elements: kneewear " +
                                     std::to_string(fOurs) + " N, Simbody " + std::to_string(fTheirs) +
                                     " N (tolerance 3 %)");

        const double usOne = timeSliderEvaluation(oneThread, c.q, seconds);
        const double usAll = timeSliderEvaluation(allThreads, c.q, seconds);
        const double usTheirs = timeSliderEvaluation(theirs, c.q, seconds);
        const int elements = c.layerInG.getNumElements();
        if (json) {
            out << nlohmann::json{{"case", c.name},
                                  {"elements", elements},
                                  {"elements_in_contact", report.total.numInContact},
                                  {"threads", threads},
                                  {"kneewear_us_1_thread", usOne},
                                  {"kneewear_us_threads", usAll},
                                  {"simbody_us", usTheirs},
                                  {"ratio_1_thread", usTheirs / usOne},
                                  {"ratio_threads", usTheirs / usAll},
                                  {"kneewear_force_N", fOurs},
                                  {"simbody_force_N", fTheirs}}
                       .dump()
                << '\n';
        } else {
            out << std::setw(8) << c.name << std::setw(10) << elements << std::setw(12)
                << report.total.numInContact << std::fixed << std::setprecision(1) << std::setw(14) << usOne
                << std::setw(14) << usAll << std::setw(12) << usTheirs << std::setw(9) << usTheirs / usOne
                << std::setw(10) << usTheirs / usAll << std::setw(14) << fOurs << std::setw(14) << fTheirs
                << std::defaultfloat << '\n';
        }
    }
    return 0;
}

}  // namespace kneewear::cli
