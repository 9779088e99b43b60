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
//    mesh is at nu = 0, where nothing locks;
//  - an independent solver: CalculiX on the same mesh (below).
#include "fe/linear_elastic_layer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>

#include "common/subprocess.h"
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

namespace kneewear {
namespace {

TEST(LinearElasticLayer, TheComplianceIsTheLoadsResponseInAnyBlocking) {
    // C(i, j): the displacement of dof i under a unit load at dof j, as
    // solve() with that load gives it; symmetric (Maxwell-Betti); the same
    // when the right-hand sides go in blocks of 7 columns.
    const SurfaceMesh top = testing::makeFlatSurface(0.01, 0.01, 8, 8);
    const LayerMesh mesh = extrudeLayer(top, std::vector<double>(top.vertices.size(), 2e-3), 2);
    const LinearElasticLayer layer(mesh, 463e6, 0.46, WedgeIntegration::MeanDilatation, makeTraySupport(mesh, TraySupport::Bonded));
    std::vector<int> dofs;
    for (int v = 0; v < mesh.numVertices; v += 2) dofs.push_back(3 * mesh.getNode(v, 0) + 2);
    const Eigen::MatrixXd C = layer.calcCompliance(dofs);
    const double rows = layer.getNumFreeDofs();
    EXPECT_LT((layer.calcCompliance(dofs, 8.0 * rows * 7) - C).cwiseAbs().maxCoeff(), 1e-12 * C.cwiseAbs().maxCoeff());
    EXPECT_LT((C - C.transpose()).cwiseAbs().maxCoeff(), 1e-9 * C.cwiseAbs().maxCoeff());
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(3 * mesh.nodes.size());
    Eigen::VectorXd load = zero;
    load(dofs[5]) = 1;
    const Eigen::VectorXd u = layer.solve(zero, load);
    for (size_t i = 0; i < dofs.size(); ++i) EXPECT_NEAR(u(dofs[i]), C(i, 5), 1e-12 * C.cwiseAbs().maxCoeff());
}

// The same mesh and prescribed displacements solved by CalculiX (ccx, an
// independent solver): a curved, tapering layer bonded to its tray, a dimple
// pressed into the middle of its top, nu = 0.3. CalculiX's C3D6 integrates
// at two points on the centroid line (its .dat lists two per element), so it
// is compared with WedgeIntegration::CentroidLine to solver precision, and
// the B-bar and 6-point elements with it to what the quadratures differ by
// on this mesh. Skipped where ccx is not installed.
struct CalculixResult {
    std::vector<double> reactionZ;   ///< N per prescribed top node, in order
    std::vector<Voigt> stress;       ///< Pa per wedge: the mean over its integration points
};

CalculixResult runCalculix(const LayerMesh& mesh, const std::vector<int>& pressed, const std::vector<double>& uz, double E,
                           double nu, const std::string& ccx) {
    const std::string dir = std::string(KNEEWEAR_TEST_TMP) + "/calculix";
    std::filesystem::create_directories(dir);
    std::ofstream inp(dir + "/layer.inp");
    inp << std::scientific << std::setprecision(13) << "*NODE\n";  // ccx reads 20 characters a field
    for (size_t n = 0; n < mesh.nodes.size(); ++n)
        inp << n + 1 << ", " << mesh.nodes[n][0] << ", " << mesh.nodes[n][1] << ", " << mesh.nodes[n][2] << '\n';
    inp << "*ELEMENT, TYPE=C3D6, ELSET=EALL\n";
    for (size_t w = 0; w < mesh.wedges.size(); ++w) {
        const auto& x = mesh.wedges[w];  // ccx's first triangle is the one its normal points away from: the bottom
        inp << w + 1 << ", " << x[3] + 1 << ", " << x[4] + 1 << ", " << x[5] + 1 << ", " << x[0] + 1 << ", " << x[1] + 1 << ", "
            << x[2] + 1 << '\n';
    }
    inp << "*NSET, NSET=NBASE\n";
    for (int v = 0; v < mesh.numVertices; ++v) inp << mesh.getNode(v, mesh.numLayers) + 1 << '\n';
    inp << "*NSET, NSET=NPRESSED\n";
    for (int n : pressed) inp << n + 1 << '\n';
    inp << "*BOUNDARY\nNBASE, 1, 3\n*MATERIAL, NAME=PE\n*ELASTIC\n" << E << ", " << nu
        << "\n*SOLID SECTION, ELSET=EALL, MATERIAL=PE\n*STEP\n*STATIC\n*BOUNDARY\n";
    for (size_t i = 0; i < pressed.size(); ++i) inp << pressed[i] + 1 << ", 3, 3, " << uz[i] << '\n';
    inp << "*NODE PRINT, NSET=NPRESSED\nRF\n*EL PRINT, ELSET=EALL\nS\n*END STEP\n";
    inp.close();
    // ccx writes spooles.out into its working folder: run it in `dir`.
    const std::filesystem::path caller = std::filesystem::current_path();
    std::filesystem::current_path(dir);
    const ProcessResult r = runProcess({ccx, "-i", dir + "/layer"});
    std::filesystem::current_path(caller);
    EXPECT_TRUE(r.succeeded()) << r.describeEnd() << ": " << r.output.substr(0, 2000);
    // The .dat lists "forces (fx,fy,fz) for set NPRESSED" then node, fx, fy, fz;
    // "stresses (elem, integ.pnt.,sxx,syy,szz,sxy,sxz,syz)" then one line per point.
    std::ifstream dat(dir + "/layer.dat");
    CalculixResult out{std::vector<double>(pressed.size(), SimTK::NaN), std::vector<Voigt>(mesh.wedges.size(), Voigt::Zero())};
    std::map<int, size_t> index;
    for (size_t i = 0; i < pressed.size(); ++i) index[pressed[i] + 1] = i;
    std::vector<int> points(mesh.wedges.size(), 0);
    std::string line, block;
    while (std::getline(dat, line)) {
        if (line.find("forces") != std::string::npos) block = "forces";
        else if (line.find("stresses") != std::string::npos) block = "stresses";
        std::istringstream in(line);
        if (block == "forces") {
            int node;
            double f[3];
            if (in >> node >> f[0] >> f[1] >> f[2]) out.reactionZ[index.at(node)] = f[2];
        } else if (block == "stresses") {
            int element, point;
            double s[6];
            if (in >> element >> point >> s[0] >> s[1] >> s[2] >> s[3] >> s[4] >> s[5]) {
                Voigt v;
                v << s[0], s[1], s[2], s[5], s[4], s[3];  // ccx: xy, xz, yz; ours: yz, xz, xy
                out.stress[element - 1] += v, ++points[element - 1];
            }
        }
    }
    for (size_t w = 0; w < mesh.wedges.size(); ++w) {
        EXPECT_GT(points[w], 0) << "wedge " << w;
        out.stress[w] /= std::max(points[w], 1);
    }
    return out;
}

TEST(LinearElasticLayer, CalculixGivesTheSameReactionsAndStresses) {
    const std::string ccx = findOnPath("ccx");
    if (ccx.empty()) GTEST_SKIP() << "ccx (Debian's calculix-ccx) is not installed";
    const double E = 463e6, nu = 0.3, W = 0.012;
    // A dished top over a tray it meets at a slant: depths 4 to 5.5 mm.
    SurfaceMesh flat = testing::makeFlatSurface(W, W, 10, 10);
    std::vector<SimTK::Vec3> v;
    std::vector<double> depth;
    for (const SimTK::Vec3& p : flat.vertices) {
        const double x = p[0] - W / 2, y = p[1] - W / 2;
        v.emplace_back(p[0], p[1], 5e-3 * (x * x + y * y) / (W * W));
        depth.push_back(4e-3 + 0.125 * p[0] + v.back()[2]);
    }
    const SurfaceMesh top = buildSurfaceMesh(v, flat.triangles, "dished top");
    const LayerMesh mesh = extrudeLayer(top, depth, 3, 1.5);
    std::vector<int> pressed;
    std::vector<double> uz;
    std::vector<char> held = makeTraySupport(mesh, TraySupport::Bonded);
    Eigen::VectorXd given = Eigen::VectorXd::Zero(3 * mesh.nodes.size());
    for (int k = 0; k < mesh.numVertices; ++k) {
        const double r2 = std::pow(top.vertices[k][0] - W / 2, 2) + std::pow(top.vertices[k][1] - W / 2, 2);
        if (r2 > 9e-6) continue;
        const int n = mesh.getNode(k, 0);
        pressed.push_back(n), uz.push_back(-20e-6 * (1 - r2 / 9e-6));
        held[3 * n + 2] = 1, given(3 * n + 2) = uz.back();
    }
    const CalculixResult c = runCalculix(mesh, pressed, uz, E, nu, ccx);
    for (const WedgeIntegration integration :
         {WedgeIntegration::CentroidLine, WedgeIntegration::Full, WedgeIntegration::MeanDilatation}) {
        const LinearElasticLayer layer(mesh, E, nu, integration, held);
        const Eigen::VectorXd u = layer.solve(given);
        const Eigen::VectorXd f = layer.calcNodalForces(u);
        double total = 0, ccxTotal = 0, worstReaction = 0, worstStress = 0, largestStress = 0;
        for (size_t i = 0; i < pressed.size(); ++i) {
            total += f(3 * pressed[i] + 2), ccxTotal += c.reactionZ[i];
            worstReaction = std::max(worstReaction, std::abs(f(3 * pressed[i] + 2) - c.reactionZ[i]));
        }
        for (size_t w = 0; w < mesh.wedges.size(); ++w) {
            worstStress = std::max(worstStress, (layer.calcStress(static_cast<int>(w), u) - c.stress[w]).cwiseAbs().maxCoeff());
            largestStress = std::max(largestStress, c.stress[w].cwiseAbs().maxCoeff());
        }
        std::printf("%s: total reaction %.6g N (ccx %.6g N), worst node %.3g N, worst stress component %.3g of the largest\n",
                    integration == WedgeIntegration::CentroidLine ? "centroid line"
                    : integration == WedgeIntegration::Full       ? "6 points"
                                                                  : "B-bar",
                    total, ccxTotal, worstReaction,
                    worstStress / largestStress);
        if (integration == WedgeIntegration::CentroidLine) {
            // Measured: 5e-7 N of 43 N per node, stresses within 1e-7 of the largest.
            EXPECT_NEAR(total, ccxTotal, 1e-7 * std::abs(ccxTotal));
            EXPECT_LT(worstReaction, 1e-7 * std::abs(ccxTotal));
            EXPECT_LT(worstStress, 1e-6 * largestStress);
        } else {
            // Measured: 6 points 0.4 % stiffer, B-bar 0.9 % softer.
            EXPECT_NEAR(total, ccxTotal, 0.02 * std::abs(ccxTotal));
        }
    }
}

}  // namespace
}  // namespace kneewear
