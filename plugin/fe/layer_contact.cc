#include "fe/layer_contact.h"

#include <Eigen/Dense>
#include <stdexcept>
#include <string>

#include "mesh/triangle_bvh.h"
#include "numerics/root_finding.h"

namespace kneewear {

std::vector<double> calcPenetrations(const LayerMesh& mesh, const std::vector<int>& nodes, const SurfaceMesh& rigidInI,
                                     double reach) {
    const TriangleBvh bvh(rigidInI);
    std::vector<double> d0(nodes.size(), SimTK::Infinity);
    for (size_t i = 0; i < nodes.size(); ++i) {
        RayHit hit;
        const SimTK::Vec3 below = mesh.nodes[nodes[i]] - SimTK::Vec3(0, 0, reach);
        if (bvh.findFirstHit(below, SimTK::Vec3(0, 0, 1), 0, SimTK::Infinity, RayFacing::Opposing, -1, &hit))
            d0[i] = reach - hit.t;
    }
    return d0;
}

LayerContactProblem::LayerContactProblem(const LinearElasticLayer& layer, std::vector<int> candidates, Eigen::VectorXd given)
    : m_layer(layer), m_candidates(std::move(candidates)), m_given(std::move(given)) {
    for (int n : m_candidates) m_dofs.push_back(3 * n + 2);
    m_compliance = layer.calcCompliance(m_dofs);
    m_free = layer.solve(m_given);
}

LayerContact LayerContactProblem::solve(const std::vector<double>& d0) const {
    const int m = static_cast<int>(m_candidates.size());
    if (static_cast<int>(d0.size()) != m)
        throw std::invalid_argument("LayerContactProblem::solve: " + std::to_string(d0.size()) + " penetrations for " +
                                    std::to_string(m) + " candidates");
    const Eigen::MatrixXd& C = m_compliance;
    Eigen::VectorXd d(m);
    for (int i = 0; i < m; ++i) d(i) = d0[i] + m_free(m_dofs[i]);
    const double tol = 1e-12 * std::max(d.cwiseAbs().maxCoeff(), 1e-300);
    std::vector<char> active(m);
    for (int i = 0; i < m; ++i) active[i] = d(i) > 0;
    Eigen::VectorXd lambda = Eigen::VectorXd::Zero(m);
    LayerContact out;
    for (out.iterations = 1; out.iterations <= 100; ++out.iterations) {
        std::vector<int> A;
        for (int i = 0; i < m; ++i)
            if (active[i]) A.push_back(i);
        Eigen::MatrixXd CAA(A.size(), A.size());
        Eigen::VectorXd dA(A.size());
        for (size_t a = 0; a < A.size(); ++a) {
            dA(a) = d(A[a]);
            for (size_t b = 0; b < A.size(); ++b) CAA(a, b) = C(A[a], A[b]);
        }
        const Eigen::VectorXd lA = A.empty() ? Eigen::VectorXd() : Eigen::VectorXd(CAA.llt().solve(dA));
        lambda.setZero();
        for (size_t a = 0; a < A.size(); ++a) lambda(A[a]) = lA(a);
        const Eigen::VectorXd w = C * lambda - d;
        const double pull = 1e-12 * std::max(lambda.cwiseAbs().maxCoeff(), 1e-300);
        bool changed = false;
        for (int i = 0; i < m; ++i)
            if (active[i] ? lambda(i) < -pull : w(i) < -tol) active[i] = !active[i], changed = true;
        if (!changed) break;
    }
    if (out.iterations > 100)
        throw std::runtime_error("LayerContactProblem::solve: the active set did not settle in 100 pivots (" +
                                 std::to_string(m) + " candidates)");
    Eigen::VectorXd loads = Eigen::VectorXd::Zero(m_given.size());
    for (int i = 0; i < m; ++i) loads(m_dofs[i]) = -lambda(i);
    out.u = m_layer.solve(m_given, loads);
    const Eigen::VectorXd w = C * lambda - d;
    for (int i = 0; i < m; ++i) {
        out.force.push_back(lambda(i));
        out.gap.push_back(std::max(0.0, w(i)));
        out.numActive += active[i];
        out.totalForce += lambda(i);
    }
    return out;
}

std::pair<double, LayerContact> LayerContactProblem::solveForForce(const std::vector<double>& d0, double force) const {
    const auto shifted = [&](double a) {
        std::vector<double> d = d0;
        for (double& x : d) x += a;
        return d;
    };
    const auto excess = [&](double a) { return solve(shifted(a)).totalForce - force; };
    double deepest = -SimTK::Infinity;
    for (double x : d0) deepest = std::max(deepest, x);
    const double lo = -deepest;  // every candidate just clear: no force
    double hi = lo + 1e-6;
    while (excess(hi) < 0) {
        hi = lo + 2 * (hi - lo);
        if (hi - lo > 0.01)
            throw std::runtime_error("LayerContactProblem::solveForForce: no approach within 10 mm carries " +
                                     std::to_string(force) + " N");
    }
    RootOptions options;
    options.absTolerance = 1e-12;
    const double a = findRoot(excess, lo, hi, "the FE layer's load-matched approach", options);
    return {a, solve(shifted(a))};
}

}  // namespace kneewear
