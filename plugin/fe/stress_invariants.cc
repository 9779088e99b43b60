#include "fe/stress_invariants.h"

#include <Eigen/Eigenvalues>
#include <cmath>

namespace kneewear {

double calcVonMisesStress(const Voigt& s) {
    const double a = s(0) - s(1), b = s(1) - s(2), c = s(2) - s(0);
    return std::sqrt(0.5 * (a * a + b * b + c * c) + 3 * (s(3) * s(3) + s(4) * s(4) + s(5) * s(5)));
}

double calcMaximumShearStress(const Voigt& s) {
    Eigen::Matrix3d t;
    t << s(0), s(5), s(4), s(5), s(1), s(3), s(4), s(3), s(2);
    const Eigen::Vector3d principal = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(t, Eigen::EigenvaluesOnly).eigenvalues();
    return 0.5 * (principal(2) - principal(0));
}

}  // namespace kneewear
