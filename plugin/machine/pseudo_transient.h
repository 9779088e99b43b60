// Pseudo-transient continuation (Kelley and Keyes 1998, SIAM J Numer Anal
// 35:508) for r(x) = 0 with stiffness A = -dr/dx: damped pseudo-dynamics to
// rest, each step backward Euler in a pseudo-time 1 / mu,
//     (A + mu I) dx = r,    mu = max(damping max_a |A_aa|, -2 lambda_min),
// with lambda_min the smallest eigenvalue of A's symmetric part. Along an
// unstable mode (lambda < 0: a femur on a ridge of a worn insert) mu
// outweighs |lambda|, so the step follows the force there, away from the
// saddle, where Newton's step (mu = 0) heads for it. The damping follows the
// residual (switched evolution relaxation, Mulder and van Leer 1985, J Comput
// Phys 59:232): large steps as it falls, short ones as it grows.
// Units: whatever A and r carry (QuasiStaticEquilibrium passes them scaled,
// dimensionless); the damping is relative to the largest |A_aa|.
#pragma once

#include <optional>

#include <Eigen/Dense>

namespace kneewear {

/// The step dx of (A + mu I) dx = r above. nullopt when A has no diagonal
/// stiffness at all (nothing holds any axis: no step to take) or the step is
/// not finite. A square, r of its size, damping > 0.
std::optional<Eigen::VectorXd> calcPseudoTransientStep(const Eigen::MatrixXd& A, const Eigen::VectorXd& r,
                                                       double damping);

/// The next step's damping: damping sqrt(meritAfter / meritBefore), within
/// [1e-8, 1e2] (merits: squared residual norms, meritBefore > 0).
double calcNextPseudoTransientDamping(double damping, double meritBefore, double meritAfter);

}  // namespace kneewear
