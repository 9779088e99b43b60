#include "fe/linear_elastic_layer.h"

#include <Eigen/CholmodSupport>
#include <Eigen/SparseCore>
#include <algorithm>
#include <chrono>
#include <stdexcept>

namespace kneewear {

struct LinearElasticLayer::Impl {
    LayerMesh mesh;
    Eigen::Matrix<double, 6, 6> D;
    WedgeIntegration integration;
    std::vector<char> prescribed;
    std::vector<int> freeIndex;  // per dof: its row in K_ff, -1 when prescribed
    Eigen::SparseMatrix<double> K, Kff, Kfp;
    Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>> factor;
    double factorSeconds = 0, factorNonzeros = 0;

    WedgeNodes getNodes(int w) const {
        WedgeNodes x;
        for (int n = 0; n < 6; ++n) x[n] = mesh.nodes[mesh.wedges[w][n]];
        return x;
    }
};

LinearElasticLayer::LinearElasticLayer(LayerMesh mesh, double E, double nu, WedgeIntegration integration,
                                       std::vector<char> prescribed)
    : m_impl(std::make_unique<Impl>()) {
    Impl& m = *m_impl;
    m.mesh = std::move(mesh);
    m.D = calcIsotropicElasticity(E, nu);
    m.integration = integration;
    const int dofs = 3 * static_cast<int>(m.mesh.nodes.size());
    if (static_cast<int>(prescribed.size()) != dofs)
        throw std::invalid_argument("LinearElasticLayer: " + std::to_string(prescribed.size()) + " prescribed flags for " +
                                    std::to_string(dofs) + " dofs");
    m.prescribed = std::move(prescribed);
    std::vector<Eigen::Triplet<double>> all;
    all.reserve(m.mesh.wedges.size() * 18 * 18);
    for (size_t w = 0; w < m.mesh.wedges.size(); ++w) {
        const WedgeStiffness Ke = calcWedgeStiffness(m.getNodes(static_cast<int>(w)), m.D, integration);
        for (int a = 0; a < 6; ++a)
            for (int b = 0; b < 6; ++b)
                for (int i = 0; i < 3; ++i)
                    for (int j = 0; j < 3; ++j)
                        all.emplace_back(3 * m.mesh.wedges[w][a] + i, 3 * m.mesh.wedges[w][b] + j, Ke(3 * a + i, 3 * b + j));
    }
    m.K.resize(dofs, dofs);
    m.K.setFromTriplets(all.begin(), all.end());
    m.freeIndex.assign(dofs, -1);
    int numFree = 0;
    for (int d = 0; d < dofs; ++d)
        if (!m.prescribed[d]) m.freeIndex[d] = numFree++;
    std::vector<Eigen::Triplet<double>> ff, fp;
    for (int c = 0; c < m.K.outerSize(); ++c)
        for (Eigen::SparseMatrix<double>::InnerIterator it(m.K, c); it; ++it) {
            const int r = m.freeIndex[it.row()];
            if (r < 0) continue;
            if (m.freeIndex[it.col()] >= 0) ff.emplace_back(r, m.freeIndex[it.col()], it.value());
            else fp.emplace_back(r, static_cast<int>(it.col()), it.value());
        }
    m.Kff.resize(numFree, numFree);
    m.Kff.setFromTriplets(ff.begin(), ff.end());
    m.Kfp.resize(numFree, dofs);
    m.Kfp.setFromTriplets(fp.begin(), fp.end());
    const auto start = std::chrono::steady_clock::now();
    m.factor.compute(m.Kff);
    m.factorSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    m.factorNonzeros = m.factor.cholmod().lnz;
    if (m.factor.info() != Eigen::Success)
        throw std::runtime_error("LinearElasticLayer: the stiffness of the free dofs is not positive definite (" +
                                 std::to_string(numFree) + " free dofs): the layer is not held against rigid motion");
}

LinearElasticLayer::~LinearElasticLayer() = default;

Eigen::VectorXd LinearElasticLayer::solve(const Eigen::VectorXd& given) const {
    return solve(given, Eigen::VectorXd::Zero(given.size()));
}

Eigen::VectorXd LinearElasticLayer::solve(const Eigen::VectorXd& given, const Eigen::VectorXd& loads) const {
    const Impl& m = *m_impl;
    Eigen::VectorXd up = Eigen::VectorXd::Zero(given.size());
    Eigen::VectorXd ff = Eigen::VectorXd::Zero(m.Kff.rows());
    for (int d = 0; d < given.size(); ++d)
        if (m.prescribed[d]) up(d) = given(d);
        else ff(m.freeIndex[d]) = loads(d);
    const Eigen::VectorXd uf = m.factor.solve(ff - m.Kfp * up);
    Eigen::VectorXd u = up;
    for (int d = 0; d < given.size(); ++d)
        if (m.freeIndex[d] >= 0) u(d) = uf(m.freeIndex[d]);
    return u;
}

Eigen::MatrixXd LinearElasticLayer::calcCompliance(const std::vector<int>& dofs, double blockBytes) const {
    const Impl& m = *m_impl;
    for (const int d : dofs)
        if (m.freeIndex.at(d) < 0)
            throw std::invalid_argument("LinearElasticLayer::calcCompliance: dof " + std::to_string(d) + " is prescribed");
    // Blocks of right-hand sides: all of them at once would take rows x m
    // doubles (29 GB for the fine insert's).
    const Eigen::Index rows = m.Kff.rows(), count = static_cast<Eigen::Index>(dofs.size());
    const Eigen::Index block = std::max<Eigen::Index>(1, static_cast<Eigen::Index>(blockBytes / (8.0 * std::max<Eigen::Index>(rows, 1))));
    Eigen::MatrixXd C(count, count);
    for (Eigen::Index first = 0; first < count; first += block) {
        const Eigen::Index n = std::min(block, count - first);
        Eigen::MatrixXd unit = Eigen::MatrixXd::Zero(rows, n);
        for (Eigen::Index j = 0; j < n; ++j) unit(m.freeIndex[dofs[first + j]], j) = 1;
        const Eigen::MatrixXd x = m.factor.solve(unit);
        for (Eigen::Index i = 0; i < count; ++i) C.row(i).segment(first, n) = x.row(m.freeIndex[dofs[i]]);
    }
    return C;
}

Eigen::VectorXd LinearElasticLayer::calcNodalForces(const Eigen::VectorXd& u) const { return m_impl->K * u; }

Voigt LinearElasticLayer::calcStress(int wedge, const Eigen::VectorXd& u) const {
    const Impl& m = *m_impl;
    WedgeDisplacements ue;
    for (int n = 0; n < 6; ++n) ue.segment<3>(3 * n) = u.segment<3>(3 * m.mesh.wedges[wedge][n]);
    return calcWedgeStress(m.getNodes(wedge), m.D, m.integration, ue);
}

const LayerMesh& LinearElasticLayer::getMesh() const { return m_impl->mesh; }
int LinearElasticLayer::getNumFreeDofs() const { return static_cast<int>(m_impl->Kff.rows()); }
double LinearElasticLayer::getFactorSeconds() const { return m_impl->factorSeconds; }
double LinearElasticLayer::getFactorNonzeros() const { return m_impl->factorNonzeros; }

}  // namespace kneewear
