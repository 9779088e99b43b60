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
//
// Convention DistanceSplit: pressure is ignored; the principal orientation
// phi is the major eigenvector of sum_i s_i t_i t_i^T with s_i = |v_i| dt_i,
// and each step's distance is split along and across it,
//     CS = sum_i s_i |sin(theta_i - phi)| / sum_i s_i (|cos(theta_i - phi)| + |sin(theta_i - phi)|).
// Both give 0, 0.5 and min(A, B) / (A + B) for the paths above; they differ
// when pressure varies along the path or steps run oblique to phi.
#pragma once

#include <string>
#include <vector>

namespace kneewear {

enum class CrossShearConvention { WorkWeightedTensor, DistanceSplit };
/// "work-weighted-tensor" or "distance-split".
const char* getName(CrossShearConvention convention);
/// The inverse of getName. Throws std::invalid_argument naming the legal names.
CrossShearConvention parseCrossShearConvention(const std::string& name);

/// One frame of an element's sliding: pressure (Pa), distance |v| dt (m) and
/// the unit slip direction (d1, d2) in the element's tangent basis.
struct SlidingStep {
    double pressure = 0, distance = 0, d1 = 0, d2 = 0;
};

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

/// Cross-shear of one element's steps in the DistanceSplit convention.
CrossShear calcDistanceSplitCrossShear(const std::vector<SlidingStep>& steps);

}  // namespace kneewear
