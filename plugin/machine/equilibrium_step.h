// Pure kernels of one Newton step of the quasi-static solver (docs/solver.md),
// Eigen only. In the scaled system a residual is in units of its scale and a
// step in units of its axis's step scale L_a (1 mm, 0.02 rad):
//     A = S^-1 K L,   rhs = S^-1 r,   dx = L x with (A + D) x = rhs,
// K = -dr/dq the stiffness on the unknown axes (N/m, N/rad, N m/m, N m/rad),
// S = diag(scale), D the Levenberg-Marquardt damping.
#pragma once

#include <vector>

#include <Eigen/Dense>

namespace kneewear {

/// A = S^-1 K L and rhs = S^-1 r (dimensionless) from K, the residuals r (N
/// or N m), their scales and the step scales L (m or rad).
void calcScaledSystem(const Eigen::MatrixXd& K, const std::vector<double>& r, const std::vector<double>& scale,
                      const Eigen::VectorXd& stepScale, Eigen::MatrixXd& A, Eigen::VectorXd& rhs);

/// Adds the damping mu max(|A_aa|, floor) to each A_aa, floor = floorFraction
/// max_b |A_bb| (taken before any is damped): an axis with about no stiffness
/// (ML in its play on flat condyles) is damped too. Returns which axes are
/// neutral (|A_aa| below the floor).
std::vector<bool> addDamping(Eigen::MatrixXd& A, double mu, double floorFraction);

/// The least-norm solution of A x = rhs, back in m or rad: dx = L x. A
/// direction without stiffness (pivots below `threshold` of the largest)
/// gets none, instead of an unbounded step.
Eigen::VectorXd solveLeastNorm(const Eigen::MatrixXd& A, const Eigen::VectorXd& rhs, const Eigen::VectorXd& stepScale,
                               double threshold);

/// The largest fraction (at most 1) of dx that moves no axis by more than its
/// cap (m or rad, > 0).
double calcStepLimit(const Eigen::VectorXd& dx, const std::vector<double>& cap);

/// The merit sum_k (r_k / scale_k)^2 (dimensionless).
double calcMerit(const std::vector<double>& r, const std::vector<double>& scale);

/// Whether an axis sits at a bound of [lo, hi] with its own residual pushing
/// it out (r_a > 0 pushes q_a up, since K = -dr/dq) and unconverged
/// ((r_a / scale_a)^2 above convergedMerit): the equilibrium lies beyond the
/// bound. Never while the whole merit is below stalledMerit.
bool isHeldAtBound(const std::vector<double>& q, const std::vector<double>& r, const std::vector<double>& lo,
                   const std::vector<double>& hi, const std::vector<double>& scale, double convergedMerit,
                   double stalledMerit);

}  // namespace kneewear

namespace kneewear {

/// Continuation: an unknown's first guess at frame i from its positions at
/// the frames before, `recent` = (q_{i-1}, q_{i-2}, ...), at least two. Of
/// the extrapolations of degree 0, 1 and 2 (as many as the frames allow),
/// the one that would have predicted q_{i-1} best from the frames before it
/// gives q_i, unless the tangent made for frame i-1 (`lastTangent`)
/// predicted q_{i-1} better: then `tangent`, the tangent for frame i. With
/// two frames only, `tangent`.
double predictFramePosition(const std::vector<double>& recent, double tangent, double lastTangent);

}  // namespace kneewear
