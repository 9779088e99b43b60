// Frictionless contact of the layer's top surface with a rigid indenter,
// along the insert's z, on the factored stiffness (linear_elastic_layer.h).
//
// Candidate node i (a top node the indenter may reach) has penetration d0_i
// (m: how far the indenter's surface lies below the node's undeformed
// position; negative for a gap). A downward contact force lambda_i >= 0 acts
// on it. With C = [K_ff^-1] over the candidates' z dofs (one solve with m
// right-hand sides) and s the candidates' z displacements under the other
// prescribed values alone, non-penetration u_z,i <= -d0_i reads
//     w = C lambda - d >= 0,  lambda >= 0,  lambda . w = 0,   d = d0 + s,
// a linear complementarity problem with C symmetric positive definite,
// solved by block principal pivoting on the active set (Judice & Pires
// 1994): solve C_AA lambda_A = d_A, move the active nodes pulling
// (lambda < 0) out and the inactive ones penetrating (w < 0) in, until
// neither is left; dense, m up to a few thousand. The load-matched pose
// moves the indenter along z until the total force is a given load.
#pragma once

#include <vector>

#include "fe/linear_elastic_layer.h"
#include "mesh/surface_mesh.h"

namespace kneewear {

struct LayerContact {
    std::vector<double> force;  ///< N per candidate, >= 0 (downward on the layer)
    std::vector<double> gap;    ///< m per candidate after loading, >= 0 (0 where in contact)
    Eigen::VectorXd u;          ///< m, 3 per node
    int numActive = 0, iterations = 0;
    double totalForce = 0;      ///< N
};

/// How far a rigid surface `rigidInI` (m, the layer's frame, normals
/// pointing out of the rigid body) lies below each of `nodes` of the layer
/// along -z (m; negative where it is above: a gap), by a ray up +z from
/// `reach` (m) below the node; +infinity where the line misses it (no
/// candidate).
std::vector<double> calcPenetrations(const LayerMesh& mesh, const std::vector<int>& nodes, const SurfaceMesh& rigidInI,
                                     double reach);

/// The contact of one set of candidates (top nodes, their z free) with the
/// layer's other prescribed dofs at `given`: the compliance is computed once
/// (one solve with m right-hand sides), then any penetrations are solved
/// against it.
class LayerContactProblem {
public:
    LayerContactProblem(const LinearElasticLayer& layer, std::vector<int> candidates, Eigen::VectorXd given);

    /// The contact at penetrations `d0` (m, one per candidate). Throws
    /// std::runtime_error naming the iteration count when the pivoting cycles.
    LayerContact solve(const std::vector<double>& d0) const;
    /// The approach a (m: the indenter moved down -z by a, every penetration
    /// d0 + a) at which the total force is `force` (N, > 0), and its contact:
    /// a 1-D root of the monotone force-approach curve (TOMS 748). Throws
    /// std::runtime_error when no approach within 10 mm reaches it.
    std::pair<double, LayerContact> solveForForce(const std::vector<double>& d0, double force) const;

private:
    const LinearElasticLayer& m_layer;
    std::vector<int> m_candidates, m_dofs;
    Eigen::VectorXd m_given, m_free;
    Eigen::MatrixXd m_compliance;
};

}  // namespace kneewear
