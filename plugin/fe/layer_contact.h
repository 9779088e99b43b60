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
// neither is left; dense, m up to a few thousand.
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

/// Contact of `candidates` (top nodes, their z free) at penetrations `d0`
/// (m), the layer's other prescribed dofs at `given`. Throws
/// std::runtime_error naming the iteration count when the pivoting cycles.
LayerContact solveLayerContact(const LinearElasticLayer& layer, const std::vector<int>& candidates,
                               const std::vector<double>& d0, const Eigen::VectorXd& given);

}  // namespace kneewear
