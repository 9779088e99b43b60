// Frictionless contact on the layer (layer_contact.h):
//  - a rigid plane pressed d into a wide layer bonded to its tray touches
//    everywhere and gives the uniaxial-strain pressure K d / h away from the
//    edges (the elastic foundation's law);
//  - a rigid cylinder pressed into it: every force >= 0, every gap >= 0,
//    force x gap = 0 (complementarity), the forces balance the tray's
//    reactions, and the same displacements follow from prescribing the
//    active nodes' penetration (the pivoting's answer is the contact's); the
//    load-matched approach carries the load asked for.
// The closed-form validations against Hertz and the thin-layer asymptotes,
// minutes under the sanitizers: layer_contact_validation_test.cc.
#include "fe/layer_contact.h"

#include <gtest/gtest.h>

#include <cmath>

#include "fe_test_meshes.h"

namespace kneewear {
namespace {

struct Layer {
    LayerMesh mesh;
    std::vector<int> top;
};

Layer makeLayer(double W, int n, double h, int layers) {
    const SurfaceMesh surface = testing::makeFlatSurface(W, W, n, n);
    Layer l{extrudeLayer(surface, std::vector<double>(surface.vertices.size(), h), layers), {}};
    for (int v = 0; v < l.mesh.numVertices; ++v) l.top.push_back(l.mesh.getNode(v, 0));
    return l;
}

TEST(LayerContact, ARigidPlaneGivesTheUniaxialStrainPressure) {
    // 60 thicknesses wide: with the top free to slide, the edges' relief reaches
    // further in than under a bonded punch (at 12 thicknesses the centre is 14 % low).
    const double E = 463e6, nu = 0.46, h = 0.5e-3, d = 5e-6, W = 0.03;
    const Layer l = makeLayer(W, 20, h, 2);
    const LinearElasticLayer layer(l.mesh, E, nu, WedgeIntegration::MeanDilatation, makeTraySupport(l.mesh, TraySupport::Bonded));
    const LayerContactProblem problem(layer, l.top, Eigen::VectorXd::Zero(3 * l.mesh.nodes.size()));
    const LayerContact c = problem.solve(std::vector<double>(l.top.size(), d));
    EXPECT_EQ(c.numActive, static_cast<int>(l.top.size()));
    const double K = E * (1 - nu) / ((1 + nu) * (1 - 2 * nu));
    for (size_t w = 0; w < l.mesh.wedges.size(); ++w) {
        const SimTK::Vec3& x = l.mesh.nodes[l.mesh.wedges[w][0]];
        if (std::abs(x[0] - W / 2) < 2e-3 && std::abs(x[1] - W / 2) < 2e-3) {
            EXPECT_NEAR(-layer.calcStress(static_cast<int>(w), c.u)(2), K * d / h, 0.01 * K * d / h);
        }
    }
}

TEST(LayerContact, ACylindersContactIsComplementaryAndBalanced) {
    const double E = 463e6, nu = 0.46, R = 0.02, depth = 20e-6, W = 0.012;
    const Layer l = makeLayer(W, 24, 2e-3, 4);
    const std::vector<char> held = makeTraySupport(l.mesh, TraySupport::Bonded);
    const LinearElasticLayer layer(l.mesh, E, nu, WedgeIntegration::MeanDilatation, held);
    // A cylinder along y whose lowest line is `depth` below the surface at x = W / 2.
    std::vector<double> d0;
    for (int n : l.top) {
        const double x = l.mesh.nodes[n][0] - W / 2;
        d0.push_back(depth - (R - std::sqrt(R * R - x * x)));
    }
    const Eigen::VectorXd given = Eigen::VectorXd::Zero(3 * l.mesh.nodes.size());
    const LayerContactProblem problem(layer, l.top, given);
    const LayerContact c = problem.solve(d0);
    ASSERT_GT(c.numActive, 0);
    ASSERT_LT(c.numActive, static_cast<int>(l.top.size()));
    for (size_t i = 0; i < l.top.size(); ++i) {
        EXPECT_GE(c.force[i], 0);
        EXPECT_GE(c.gap[i], 0);
        EXPECT_LE(c.force[i] * c.gap[i], 1e-12 * c.totalForce * depth);
        // In contact the node sits on the cylinder: u_z = -d0.
        if (c.force[i] > 0) {
            EXPECT_NEAR(c.u(3 * l.top[i] + 2), -d0[i], 1e-12);
        }
    }
    // The tray carries it all.
    const Eigen::VectorXd f = layer.calcNodalForces(c.u);
    double tray = 0;
    for (int v = 0; v < l.mesh.numVertices; ++v) tray += f(3 * l.mesh.getNode(v, l.mesh.numLayers) + 2);
    EXPECT_NEAR(tray, c.totalForce, 1e-9 * c.totalForce);
    // The active nodes prescribed at their penetration: the same field.
    std::vector<char> pinned = held;
    Eigen::VectorXd at = given;
    for (size_t i = 0; i < l.top.size(); ++i)
        if (c.force[i] > 0) pinned[3 * l.top[i] + 2] = 1, at(3 * l.top[i] + 2) = -d0[i];
    const LinearElasticLayer prescribed(l.mesh, E, nu, WedgeIntegration::MeanDilatation, pinned);
    EXPECT_LT((prescribed.solve(at) - c.u).cwiseAbs().maxCoeff(), 1e-9 * depth);
    // Load-matched: the approach that carries twice this force, and it does.
    const auto [approach, matched] = problem.solveForForce(d0, 2 * c.totalForce);
    EXPECT_NEAR(matched.totalForce, 2 * c.totalForce, 1e-9 * c.totalForce);
    EXPECT_GT(approach, 0);
    EXPECT_GT(matched.numActive, c.numActive);
}

TEST(LayerContact, PenetrationsAreTheRigidSurfacesDepthBelowEachNode) {
    const Layer l = makeLayer(0.01, 10, 1e-3, 1);
    // A tilted plane, facing down, 0.2 mm below the surface at x = 0 and rising 1 in 100 along x.
    const SurfaceMesh plane = transformSurfaceMesh(
        buildSurfaceMesh({{-0.01, -0.01, 0}, {0.02, -0.01, 0}, {0.02, 0.02, 0}, {-0.01, 0.02, 0}}, {{0, 2, 1}, {0, 3, 2}}, "plane"),
        SimTK::Transform(SimTK::Rotation(-0.01, SimTK::YAxis), SimTK::Vec3(0, 0, -0.2e-3)));
    const std::vector<double> d0 = calcPenetrations(l.mesh, l.top, plane, 1e-3);
    for (size_t i = 0; i < l.top.size(); ++i)
        EXPECT_NEAR(d0[i], 0.2e-3 - std::tan(0.01) * l.mesh.nodes[l.top[i]][0], 1e-12);
    // Beyond the plane's edge: no candidate.
    const SurfaceMesh small = transformSurfaceMesh(plane, SimTK::Transform(SimTK::Vec3(0.1, 0, 0)));
    EXPECT_TRUE(std::isinf(calcPenetrations(l.mesh, l.top, small, 1e-3)[0]));
}

}  // namespace
}  // namespace kneewear
