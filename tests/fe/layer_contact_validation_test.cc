// The FE layer's contact against closed forms (docs/validation.md, "The
// FE layer against closed forms and CalculiX"), on quarter models with
// symmetry holds; labelled slow (minutes under the sanitizers):
//  - a paraboloid on a layer much thicker than the contact approaches Hertz,
//    converging as the layers are refined;
//  - on a thin bonded layer, the thin-layer asymptotes: the foundation's own
//    law (Winkler) for nu = 0, the incompressible squeeze for nu -> 1/2,
//    each closer as the contact widens against the thickness.
#include "fe/layer_contact.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <tuple>

#include "fe_test_meshes.h"

namespace kneewear {
namespace {

// A paraboloid of radius R, its apex at the origin, pressed into a quarter
// layer (symmetric about x = 0 and y = 0) bonded to its tray: by `depth`
// (m), or load-matched to `force` (N, the whole layer's) when it is > 0.
struct Indentation {
    double force = 0, approach = 0;  ///< N (the whole layer's), m
    double rSquared = 0;             ///< m^2: the force-weighted mean of r^2 (a^2 times a closed form's ratio)
    double centrePressure = 0;       ///< Pa: the apex node's force over its nodal area
};

Indentation indent(const SurfaceMesh& top, double H, int layers, double grading, double E, double nu, double R,
                   double reach, double depth, double force = 0) {
    const LayerMesh mesh = extrudeLayer(top, std::vector<double>(top.vertices.size(), H), layers, grading);
    const LinearElasticLayer layer(mesh, E, nu, WedgeIntegration::MeanDilatation,
                                   testing::addQuarterSymmetry(mesh, makeTraySupport(mesh, TraySupport::Bonded)));
    std::vector<double> area(top.vertices.size(), 0.0);
    for (int e = 0; e < top.getNumElements(); ++e)
        for (int v : top.triangles[e]) area[v] += top.areas[e] / 3;
    std::vector<int> candidates, vertices;
    std::vector<double> d0;
    for (int v = 0; v < mesh.numVertices; ++v) {
        const double r2 = top.vertices[v][0] * top.vertices[v][0] + top.vertices[v][1] * top.vertices[v][1];
        if (r2 < reach * reach) candidates.push_back(mesh.getNode(v, 0)), vertices.push_back(v), d0.push_back(depth - r2 / (2 * R));
    }
    const LayerContactProblem problem(layer, candidates, Eigen::VectorXd::Zero(3 * mesh.nodes.size()));
    Indentation out{0, depth, 0, 0};
    LayerContact c;
    if (force > 0) std::tie(out.approach, c) = problem.solveForForce(d0, force / 4);
    else c = problem.solve(d0);
    double sum = 0, moment = 0;
    for (size_t i = 0; i < candidates.size(); ++i) {
        const SimTK::Vec3& x = top.vertices[vertices[i]];
        sum += c.force[i], moment += c.force[i] * (x[0] * x[0] + x[1] * x[1]);
        if (x.norm() < 1e-12) out.centrePressure = c.force[i] / area[vertices[i]];
        EXPECT_LT(c.force[i] > 0 ? x.norm() : 0, 0.98 * reach) << "the contact reaches the candidates' edge";
    }
    out.force = 4 * sum, out.rSquared = moment / sum;
    return out;
}

TEST(LayerContact, ASphereOnAThickLayerApproachesHertz) {
    // Hertz (Johnson 1985, eqs 4.22-4.23): a^3 = 3 P R / (4 E*), p0 = 3 P / (2 pi a^2),
    // delta = a^2 / R, E* = E / (1 - nu^2); the force-weighted mean of r^2 is 2 a^2 / 5.
    // The layer is 10 a deep on a bonded tray: the half-space's displacement
    // at that depth below the load (Boussinesq, Johnson eq. 3.22),
    // P (1 + nu)(3 - 2 nu) / (2 pi E H), is missing from the approach.
    const double E = 463e6, nu = 0.46, R = 0.02, a = 1e-3, H = 10 * a;
    const double Estar = E / (1 - nu * nu), P = 4 * Estar * a * a * a / (3 * R);
    const double delta = a * a / R - P * (1 + nu) * (3 - 2 * nu) / (2 * SimTK::Pi * E * H);
    // Refined through the depth, each step changes a and the approach less
    // than the one before (measured: a 0.911, 0.980, 0.995 of Hertz's;
    // approach 0.940, 1.006, 1.020 of the corrected one).
    std::vector<std::pair<double, double>> results;  // (a, approach) relative to the closed forms
    for (const int layers : {3, 6, 12}) {
        const Indentation h = indent(testing::makeGradedQuarter(10 * a, 30, 3.0), H, layers, 2.0, E, nu, R, 1.5 * a, 0, P);
        results.emplace_back(std::sqrt(2.5 * h.rSquared) / a, h.approach / delta);
        std::printf("Hertz, %2d layers: a %.4f, p0 %.4f, approach %.4f of the closed forms'\n", layers, results.back().first,
                    h.centrePressure / (3 * P / (2 * SimTK::Pi * a * a)), results.back().second);
        if (layers < 12) continue;
        EXPECT_NEAR(h.centrePressure, 3 * P / (2 * SimTK::Pi * a * a), 0.05 * 3 * P / (2 * SimTK::Pi * a * a));
    }
    EXPECT_NEAR(results[2].first, 1, 0.03);
    EXPECT_NEAR(results[2].second, 1, 0.04);  // the Boussinesq correction is itself approximate
    EXPECT_LT(std::abs(results[2].first - results[1].first), 0.5 * std::abs(results[1].first - results[0].first));
    EXPECT_LT(std::abs(results[2].second - results[1].second), 0.5 * std::abs(results[1].second - results[0].second));
}

TEST(LayerContact, ASphereOnAThinBondedLayerApproachesItsAsymptotes) {
    // A paraboloid pressed delta into a layer h thick, bonded to its tray,
    // contact radius a >> h:
    //  - nu = 0 (compressible): the uniaxial-strain (Winkler) limit, the
    //    foundation's own law: p = K (delta - r^2 / 2R) / h, a^2 = 2 R delta,
    //    P = pi K R delta^2 / h, K = E (nu = 0); mean r^2 = a^2 / 3;
    //  - nu -> 1/2 (incompressible): the squeeze of a thin layer (lubrication
    //    approximation; Jaffar 1989, Chadwick 2002): p = 3 mu (a^2 - r^2)^2 / (32 R h^3),
    //    a^2 = 4 R delta, P = 2 pi mu R^2 delta^3 / h^3; mean r^2 = a^2 / 4.
    const double E = 463e6, R = 0.1, h = 0.5e-3;
    struct Limit {
        double nu, a2PerRDelta, r2Ratio;
        double (*force)(double E, double nu, double R, double delta, double h);
    };
    const Limit limits[] = {
        {0.0, 2, 1.0 / 3, [](double E, double, double R, double d, double h) { return SimTK::Pi * E * R * d * d / h; }},
        {0.49999, 4, 1.0 / 4,
         [](double E, double nu, double R, double d, double h) { return 2 * SimTK::Pi * E / (2 * (1 + nu)) * R * R * d * d * d / (h * h * h); }}};
    // The compressible layer is at its limit at a/h = 5 already (measured:
    // force 0.999, a 1.000); the incompressible one approaches its leading
    // term from above, slowly (force 2.24 at a/h = 5, 1.37 at 10; 1.28 at 10
    // on a mesh twice as fine; 4 layers converged to 1 %), its next-order
    // terms being large.
    for (const Limit& limit : limits) {
        std::vector<double> forceRatio;
        for (const double aOverH : {5.0, 10.0}) {
            const double a = aOverH * h, delta = a * a / (limit.a2PerRDelta * R), L = a + 8 * h;
            const Indentation t = indent(testing::makeGradedQuarter(L, static_cast<int>(std::lround(L / 0.2e-3)), 0), h, 4, 1,
                                         E, limit.nu, R, 1.3 * a, delta);
            const double P = limit.force(E, limit.nu, R, delta, h), aFe = std::sqrt(t.rSquared / limit.r2Ratio);
            forceRatio.push_back(t.force / P);
            std::printf("thin layer, nu %.5f, a/h %.0f: force %.4f, a %.4f of the asymptote's\n", limit.nu, aOverH, t.force / P,
                        aFe / a);
            if (limit.nu == 0) {
                EXPECT_NEAR(t.force, P, 0.01 * P) << "a/h " << aOverH;
                EXPECT_NEAR(aFe, a, 0.01 * a) << "a/h " << aOverH;
            } else if (aOverH == 10) {
                EXPECT_NEAR(aFe, a, 0.06 * a);
                EXPECT_GT(t.force, P);
                EXPECT_LT(t.force, 1.45 * P);
            }
        }
        if (limit.nu > 0) {
            EXPECT_LT(forceRatio[1] - 1, 0.5 * (forceRatio[0] - 1));
        }
    }
}

}  // namespace
}  // namespace kneewear
