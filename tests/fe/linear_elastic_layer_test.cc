// The layer model (linear_elastic_layer.h, layer_mesh.h) against closed forms:
//  - uniaxial strain: a layer bonded to a rigid tray under a bonded rigid
//    punch much wider than it is thick carries, away from its edges, the
//    pressure K d / h, K = E (1 - nu) / ((1 + nu) (1 - 2 nu)): the elastic
//    foundation's own law (docs/method.md), for nu = 0 and 0.46;
//  - uniaxial stress: the same layer sliding on its tray under a
//    frictionless punch (every top node pushed down d, free across) is
//    compressed homogeneously: pressure E d / h everywhere;
//  - volumetric locking: a plane-strain cantilever of nearly incompressible
//    material (nu = 0.4999) tip-loaded by a prescribed deflection. Against
//    Timoshenko's P/delta (bending L^3 / (3 E' I) plus shear L / (kappa G A),
//    E' = E / (1 - nu^2), kappa = 5/6), full integration locks (several
//    times too stiff) while the mean-dilatation B-bar is as close as the same
//    mesh is at nu = 0, where nothing locks.
#include "fe/linear_elastic_layer.h"

#include <gtest/gtest.h>

#include "fe_test_meshes.h"

namespace kneewear {
namespace {

// Prescribed flags and values of a flat layer (surface at z = 0, extruded
// down by h): the bottom bonded, the top's dofs `topHeld` given `topValue`.
struct Held {
    std::vector<char> flags;
    Eigen::VectorXd values;
};

TEST(LinearElasticLayer, AWidePunchGivesTheUniaxialStrainPressure) {
    const double E = 463e6, h = 1e-3, d = 10e-6, W = 0.02;
    const SurfaceMesh top = testing::makeFlatSurface(W, W, 20, 20);
    for (double nu : {0.0, 0.46}) {
        const LayerMesh mesh = extrudeLayer(top, std::vector<double>(top.vertices.size(), h), 4);
        const int V = mesh.numVertices, N = static_cast<int>(mesh.nodes.size());
        std::vector<char> held(3 * N, 0);
        Eigen::VectorXd given = Eigen::VectorXd::Zero(3 * N);
        for (int v = 0; v < V; ++v)
            for (int i = 0; i < 3; ++i) {
                held[3 * mesh.getNode(v, 0) + i] = held[3 * mesh.getNode(v, 4) + i] = 1;  // both faces bonded
                if (i == 2) given(3 * mesh.getNode(v, 0) + 2) = -d;
            }
        const LinearElasticLayer layer(mesh, E, nu, WedgeIntegration::MeanDilatation, held);
        const Eigen::VectorXd u = layer.solve(given);
        const double K = E * (1 - nu) / ((1 + nu) * (1 - 2 * nu)), p = K * d / h;
        // The wedges under the centre's 4 x 4 mm: far (8 h) from every edge.
        int checked = 0;
        for (size_t w = 0; w < mesh.wedges.size(); ++w) {
            const SimTK::Vec3& c = top.centroids[mesh.wedgeElement[w]];
            if (std::abs(c[0] - W / 2) > 2e-3 || std::abs(c[1] - W / 2) > 2e-3) continue;
            EXPECT_NEAR(-layer.calcStress(static_cast<int>(w), u)(2), p, 1e-3 * p) << "nu " << nu;
            ++checked;
        }
        EXPECT_GT(checked, 100);
    }
}

TEST(LinearElasticLayer, ASlidingLayerUnderAFrictionlessPunchIsInUniaxialStress) {
    const double E = 463e6, nu = 0.46, h = 2e-3, d = 10e-6;
    const SurfaceMesh top = testing::makeFlatSurface(0.01, 0.008, 10, 8);
    const LayerMesh mesh = extrudeLayer(top, std::vector<double>(top.vertices.size(), h), 3);
    std::vector<char> held = makeTraySupport(mesh, TraySupport::Sliding);
    Eigen::VectorXd given = Eigen::VectorXd::Zero(3 * mesh.nodes.size());
    for (int v = 0; v < mesh.numVertices; ++v) held[3 * mesh.getNode(v, 0) + 2] = 1, given(3 * mesh.getNode(v, 0) + 2) = -d;
    const LinearElasticLayer layer(mesh, E, nu, WedgeIntegration::MeanDilatation, held);
    const Eigen::VectorXd u = layer.solve(given);
    for (size_t w = 0; w < mesh.wedges.size(); ++w) {
        const Voigt s = layer.calcStress(static_cast<int>(w), u);
        EXPECT_NEAR(-s(2), E * d / h, 1e-6 * E * d / h);
        EXPECT_NEAR(s(0), 0, 1e-6 * E * d / h);
    }
    // Bonded instead, the layer cannot spread at its base: stiffer.
    std::vector<char> bonded = makeTraySupport(mesh, TraySupport::Bonded);
    for (int v = 0; v < mesh.numVertices; ++v) bonded[3 * mesh.getNode(v, 0) + 2] = 1;
    const LinearElasticLayer stuck(mesh, E, nu, WedgeIntegration::MeanDilatation, bonded);
    const Eigen::VectorXd f = stuck.calcNodalForces(stuck.solve(given)), g = layer.calcNodalForces(u);
    double bondedForce = 0, slidingForce = 0;
    for (int v = 0; v < mesh.numVertices; ++v) bondedForce -= f(3 * mesh.getNode(v, 0) + 2), slidingForce -= g(3 * mesh.getNode(v, 0) + 2);
    EXPECT_NEAR(slidingForce, E * d / h * 0.01 * 0.008, 1e-6 * slidingForce);
    EXPECT_GT(bondedForce, 1.2 * slidingForce);
}

// The cantilever's stiffness P / delta (N/m) over the exact one.
double calcCantileverStiffnessRatio(double nu, WedgeIntegration integration) {
    const double E = 463e6, L = 10e-3, b = 1e-3, h = 1e-3, delta = 1e-6;
    const SurfaceMesh top = testing::makeFlatSurface(L, b, 40, 2);
    const LayerMesh mesh = extrudeLayer(top, std::vector<double>(top.vertices.size(), h), 4);
    const int N = static_cast<int>(mesh.nodes.size());
    std::vector<char> held(3 * N, 0);
    Eigen::VectorXd given = Eigen::VectorXd::Zero(3 * N);
    std::vector<int> tip;
    for (int n = 0; n < N; ++n) {
        held[3 * n + 1] = 1;  // plane strain: no y motion anywhere
        if (mesh.nodes[n][0] < 1e-9) held[3 * n] = held[3 * n + 2] = 1;  // clamped at x = 0
        if (mesh.nodes[n][0] > L - 1e-9) held[3 * n + 2] = 1, given(3 * n + 2) = -delta, tip.push_back(n);
    }
    const LinearElasticLayer layer(mesh, E, nu, integration, held);
    const Eigen::VectorXd f = layer.calcNodalForces(layer.solve(given));
    double P = 0;
    for (int n : tip) P -= f(3 * n + 2);
    const double Ep = E / (1 - nu * nu), G = E / (2 * (1 + nu)), I = b * h * h * h / 12;
    const double compliance = L * L * L / (3 * Ep * I) + L / (5.0 / 6 * G * b * h);
    return (P / delta) * compliance;
}

TEST(LinearElasticLayer, FullIntegrationLocksAndTheMeanDilatationDoesNot) {
    const double mesh = calcCantileverStiffnessRatio(0.0, WedgeIntegration::Full);  // the mesh's own bending error
    const double bbar = calcCantileverStiffnessRatio(0.4999, WedgeIntegration::MeanDilatation);
    const double full = calcCantileverStiffnessRatio(0.4999, WedgeIntegration::Full);
    EXPECT_NEAR(bbar, mesh, 0.1 * mesh) << "full " << full;
    EXPECT_GT(full, 3 * bbar) << "mesh " << mesh << ", B-bar " << bbar;
}

}  // namespace
}  // namespace kneewear
