// kneewear's elastic-foundation contact in a Simbody model of your own: a
// rigid sphere (R = 20 mm) on a vertical slider pressed 0.2 mm into a 6 mm
// linear UHMWPE layer fixed to ground, once as a triangle mesh and once as
// kneewear's analytic sphere. Prints each contact force and the elastic
// foundation's closed form for a sphere,
//     F = (K / h) pi delta^2 (R - delta / 3),   K = (1 - nu) E / ((1 + nu)(1 - 2 nu)),
// and exits 1 if the mesh differs by more than 3 % (its facets) or the
// analytic sphere by more than 0.5 % (the layer's cells only).
#include <cmath>
#include <cstdio>
#include <utility>

#include "contact/elastic_foundation_contact.h"
#include "contact/rigid_shape.h"
#include "material/foundation_material.h"
#include "mesh/layer_thickness.h"
#include "mesh/mesh_generators.h"

namespace {

const double R = 0.02, h = 0.006, delta = 2e-4;  // m

// The force of the sphere `rigid` (a mesh, or a kneewear::RigidShape) pressed delta into the layer.
template <class Rigid>
double pressSphere(Rigid rigid, double* area) {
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
    const kneewear::ElasticFoundationContact contact(forces, sphere, std::move(rigid), matter.updGround(), std::move(layer),
                                                     std::move(parameters));
    system.realizeTopology();

    SimTK::State s = system.getDefaultState();
    sphere.setQ(s, R - delta);  // the sphere's lowest point at z = -delta
    system.realize(s, SimTK::Stage::Dynamics);
    const kneewear::ContactReport& report = contact.getContactReport(s);
    *area = report.total.contactArea;
    return -report.total.forceOnLayerInG[2];
}

}  // namespace

int main() {
    const kneewear::FoundationMaterial m = kneewear::FoundationMaterial::linearUhmwpe();
    const double K = kneewear::calcConfinedModulus(m.youngsModulus, m.poissonsRatio);
    const double closedForm = K / h * SimTK::Pi * delta * delta * (R - delta / 3);
    double meshArea, shapeArea;
    const double mesh = pressSphere(kneewear::makeIcosphereMesh(R, 6), &meshArea);
    const double shape = pressSphere(kneewear::RigidShape::makeSphere(SimTK::Vec3(0), R), &shapeArea);
    std::printf("sphere on layer: closed form %.2f N; meshed sphere %.2f N (ratio %.4f, %.2f mm^2); analytic sphere "
                "%.2f N (ratio %.4f, %.2f mm^2)\n",
                closedForm, mesh, mesh / closedForm, meshArea * 1e6, shape, shape / closedForm, shapeArea * 1e6);
    return std::abs(mesh / closedForm - 1) <= 0.03 && std::abs(shape / closedForm - 1) <= 0.005 ? 0 : 1;
}
