// Cross-shear of a polyethylene element over one cycle: how far its sliding
// departs from one direction. Polyethylene's molecules orient along the
// principal sliding direction and wear much faster when rubbed across it
// (Wang 1997; Kang, Galvin, Fisher et al. 2008), so wear laws beyond a
// constant Archard factor take it as an input.
//
// Convention (named WorkWeightedTensor): with work weights
// w_i = p_i |v_i| dt_i and unit slip directions t_i in the element's tangent
// plane, in the insert's own frame (the molecular orientation is fixed in
// the material),
//     M  = sum_i w_i t_i t_i^T                      (2 x 2, symmetric)
//     CS = lambda_min(M) / trace(M)                 (0 .. 0.5)
// and the principal molecular orientation is M's major eigenvector. It
// splits work (force times distance), so contributions add: linear
// reciprocation gives 0, a circle at constant speed and load 0.5 (no
// orientation), an A x B rectangle min(A, B) / (A + B). (Another convention
// in the literature splits sliding distance only, with |cos| and |sin| of
// the angle to the principal direction; it gives other numbers.)
#pragma once

namespace kneewear {

/// M = sum w t t^T in an element's tangent basis (e1, e2), accumulated
/// frame by frame. Units of w (here Pa m: the Archard integrand).
struct CrossShearTensor {
    double m11 = 0, m12 = 0, m22 = 0;
    /// Adds weight `w` (>= 0) along the direction (d1, d2); a zero direction adds nothing.
    void add(double w, double d1, double d2);
};

struct CrossShear {
    double ratio = 0;               ///< CS = lambda_min / trace, in [0, 0.5]; 0 without sliding
    double orientation = 0;         ///< principal direction's angle from e1 (rad, in (-pi/2, pi/2])
    bool orientationDefined = false;  ///< false without sliding or when lambda_min = lambda_max (to 1e-9)
};

/// The cross-shear and principal orientation of M (closed-form 2 x 2 eigenproblem).
CrossShear calcCrossShear(const CrossShearTensor& M);

}  // namespace kneewear
