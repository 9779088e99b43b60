// Contact-evaluation benchmark: the same sphere-on-layer case through
// kneewear's ElasticFoundationContact and Simbody's ElasticFoundationForce,
// timed side by side in one run.
#include <chrono>
#include <cmath>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "cli/commands.h"
#include "indenter/sphere_indenter.h"
#include "mesh/mesh_generators.h"

namespace kneewear::cli {
namespace {

constexpr double kIndentation = 2e-4;  // m; contact radius ~2.8 mm on R = 20 mm

// Simbody's elastic foundation on the same case. It needs a closed mesh, so
// the layer is a slab whose top face is the kneewear layer grid; springs sit
// on the mesh only, so the analytic sphere is rigid, as in kneewear.
class SimbodyIndenter {
public:
    explicit SimbodyIndenter(const SphereIndenterSpec& spec)
        : m_spec(spec), m_matter(m_system), m_forces(m_system), m_contacts(m_system) {
        const SimTK::Transform X_xToZ(SimTK::Rotation(-SimTK::Pi / 2, SimTK::YAxis));
        m_slider = SimTK::MobilizedBody::Slider(
            m_matter.updGround(), X_xToZ,
            SimTK::Body::Rigid(SimTK::MassProperties(1, SimTK::Vec3(0), SimTK::UnitInertia(1))),
            X_xToZ);
        const SurfaceMesh slab = makeSlabMesh(spec.layerSize, spec.layerSize, spec.layerThickness,
                                              spec.layerCells, spec.layerCells);
        SimTK::PolygonalMesh poly;
        for (const SimTK::Vec3& v : slab.vertices) poly.addVertex(v);
        for (const auto& t : slab.triangles) poly.addFace(SimTK::Array_<int>(t.begin(), t.end()));
        const SimTK::ContactSetIndex set = m_contacts.createContactSet();
        m_contacts.addBody(set, m_matter.updGround(), SimTK::ContactGeometry::TriangleMesh(poly),
                           SimTK::Transform());
        m_contacts.addBody(set, m_slider, SimTK::ContactGeometry::Sphere(spec.sphereRadius),
                           SimTK::Transform());
        SimTK::ElasticFoundationForce ef(m_forces, m_contacts, set);
        const double K = calcConfinedModulus(spec.material.youngsModulus, spec.material.poissonsRatio);
        ef.setBodyParameters(SimTK::ContactSurfaceIndex(0), K / spec.layerThickness, 0, 0, 0, 0);
        m_system.realizeTopology();
    }
    const SimTK::MultibodySystem& getSystem() const { return m_system; }
    const SimTK::MobilizedBody::Slider& getSlider() const { return m_slider; }
    double calcVerticalForceOnSphere(const SimTK::State& s) const {
        return m_system.getRigidBodyForces(s, SimTK::Stage::Dynamics)[m_slider.getMobilizedBodyIndex()][1][2];
    }

private:
    SphereIndenterSpec m_spec;
    SimTK::MultibodySystem m_system;
    SimTK::SimbodyMatterSubsystem m_matter;
    SimTK::GeneralForceSubsystem m_forces;
    SimTK::GeneralContactSubsystem m_contacts;
    SimTK::MobilizedBody::Slider m_slider;
};

// Mean wall time (us) of one position change + realize(Dynamics), which runs
// the contact evaluation once. Alternating q by 1 nm invalidates every cache.
double timeEvaluation(const SimTK::MultibodySystem& system, const SimTK::MobilizedBody::Slider& slider,
                      SimTK::State s, double seconds) {
    using Clock = std::chrono::steady_clock;
    const double q0 = slider.getQ(s);
    long count = 0;
    const auto start = Clock::now();
    double elapsed = 0;
    while (elapsed < seconds || count < 5) {
        for (int i = 0; i < 4; ++i, ++count) {
            slider.setQ(s, q0 + (count % 2) * 1e-9);
            system.realize(s, SimTK::Stage::Dynamics);
        }
        elapsed = std::chrono::duration<double>(Clock::now() - start).count();
    }
    return 1e6 * elapsed / count;
}

}  // namespace

int runContactBench(bool json, double seconds, std::ostream& out) {
    if (!json)
        out << "kneewear bench contact: rigid sphere R = 20 mm indented " << kIndentation * 1e3
            << " mm into a 6 mm linear UHMWPE layer; one evaluation = set q + realize(Dynamics)\n"
            << std::setw(10) << "elements" << std::setw(12) << "in_contact" << std::setw(14)
            << "kneewear_us" << std::setw(14) << "simbody_us" << std::setw(10) << "ratio"
            << std::setw(16) << "kneewear_F_N" << std::setw(16) << "simbody_F_N" << '\n';
    for (int cells : {22, 45, 90, 180}) {
        SphereIndenterSpec spec;
        spec.layerCells = cells;
        spec.sphereLevels = 6;
        const SphereIndenter ours(spec);
        const SimbodyIndenter theirs(spec);

        const SimTK::State sOurs = ours.makeState(kIndentation);
        SimTK::State sTheirs = theirs.getSystem().getDefaultState();
        theirs.getSlider().setQ(sTheirs, spec.sphereRadius - kIndentation);
        theirs.getSystem().realize(sTheirs, SimTK::Stage::Dynamics);

        const ContactReport& report = ours.getContact().getContactReport(sOurs);
        const double fOurs = -report.total.forceOnLayerInG[2];
        const double fTheirs = theirs.calcVerticalForceOnSphere(sTheirs);
        // Same physical case, or the timing compares different work.
        if (!(std::abs(fOurs - fTheirs) <= 0.03 * std::abs(fTheirs)))
            throw std::runtime_error("bench contact: forces disagree at " +
                                     std::to_string(2 * cells * cells) + " elements: kneewear " +
                                     std::to_string(fOurs) + " N, Simbody " +
                                     std::to_string(fTheirs) + " N (tolerance 3 %)");

        const double usOurs = timeEvaluation(ours.getSystem(), ours.getSlider(), sOurs, seconds);
        const double usTheirs = timeEvaluation(theirs.getSystem(), theirs.getSlider(), sTheirs, seconds);
        const int elements = ours.getContact().getNumElements();
        if (json) {
            out << nlohmann::json{{"elements", elements},
                                  {"elements_in_contact", report.total.numInContact},
                                  {"kneewear_us", usOurs},
                                  {"simbody_us", usTheirs},
                                  {"ratio", usTheirs / usOurs},
                                  {"kneewear_force_N", fOurs},
                                  {"simbody_force_N", fTheirs}}
                       .dump()
                << '\n';
        } else {
            out << std::setw(10) << elements << std::setw(12) << report.total.numInContact
                << std::fixed << std::setprecision(1) << std::setw(14) << usOurs << std::setw(14)
                << usTheirs << std::setw(10) << usTheirs / usOurs << std::setw(16) << fOurs
                << std::setw(16) << fTheirs << std::defaultfloat << '\n';
        }
    }
    return 0;
}

}  // namespace kneewear::cli
