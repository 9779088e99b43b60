// kneewear's elastic-foundation contact in a Simbody model of your own: a
// rigid sphere (R = 20 mm) on a vertical slider pressed 0.2 mm into a 6 mm
// linear UHMWPE layer fixed to ground. Prints the contact force and the
// elastic foundation's closed form for a sphere,
//     F = (K / h) pi delta^2 (R - delta / 3),   K = (1 - nu) E / ((1 + nu)(1 - 2 nu)),
// and exits 1 if they differ by more than 3 % (faceting of the meshes).
#include <cmath>
#include <cstdio>
#include <utility>

#include "contact/elastic_foundation_contact.h"
#include "material/foundation_material.h"
#include "mesh/layer_thickness.h"
#include "mesh/mesh_generators.h"

int main() {
    const double R = 0.02, h = 0.006, delta = 2e-4;  // m

    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter(system);
    SimTK::GeneralForceSubsystem forces(system);
    // The slider moves along its frames' x axis; turn x onto ground's z.
    const SimTK::Transform X_xToZ(SimTK::Rotation(-SimTK::Pi / 2, SimTK::YAxis));
    const SimTK::Body::Rigid sphereBody(SimTK::MassProperties(1.0, SimTK::Vec3(0), SimTK::UnitInertia(1)));
    SimTK::MobilizedBody::Slider sphere(matter.updGround(), X_xToZ, sphereBody, X_xToZ);

    // Meshes from kneewear's generators here; loadSurfaceMesh("insert.stl", ...)
    // reads your own (STL, OBJ, PLY).
    kneewear::SurfaceMesh layer = kneewear::makeRectangleMesh(0.03, 0.03, 120, 120);  // in ground, normal +z
    kneewear::ElasticFoundationParameters parameters;
    parameters.material = kneewear::FoundationMaterial::linearUhmwpe();
    parameters.thickness = kneewear::makeUniformThickness(layer, h);
    const kneewear::ElasticFoundationContact contact(forces, sphere, kneewear::makeIcosphereMesh(R, 6),
                                                     matter.updGround(), std::move(layer), std::move(parameters));
    system.realizeTopology();

    SimTK::State s = system.getDefaultState();
    sphere.setQ(s, R - delta);  // the sphere's lowest point at z = -delta
    system.realize(s, SimTK::Stage::Dynamics);
    const kneewear::ContactReport& report = contact.getContactReport(s);
    const double force = -report.total.forceOnLayerInG[2];

    const kneewear::FoundationMaterial& m = contact.getParameters().material;
    const double K = kneewear::calcConfinedModulus(m.youngsModulus, m.poissonsRatio);
    const double closedForm = K / h * SimTK::Pi * delta * delta * (R - delta / 3);
    std::printf("sphere on layer: force %.2f N, closed form %.2f N, ratio %.4f, contact area %.2f mm^2\n", force,
                closedForm, force / closedForm, report.total.contactArea * 1e6);
    return std::abs(force / closedForm - 1) <= 0.03 ? 0 : 1;
}
