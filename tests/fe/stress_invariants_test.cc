// Von Mises' and Tresca's measures (stress_invariants.h) on states whose
// values are known: uniaxial stress s gives s and s/2 in any orientation,
// pure shear t gives sqrt(3) t and t, a hydrostatic state gives zero.
#include "fe/stress_invariants.h"

#include <gtest/gtest.h>

#include <cmath>

namespace kneewear {
namespace {

Voigt toVoigt(const Eigen::Matrix3d& t) {
    Voigt s;
    s << t(0, 0), t(1, 1), t(2, 2), t(1, 2), t(0, 2), t(0, 1);
    return s;
}

TEST(StressInvariants, AUniaxialStressInAnyOrientation) {
    const double sigma = -12e6;
    const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, -2, 0.5).normalized()).toRotationMatrix();
    const Voigt s = toVoigt(R * Eigen::Vector3d(sigma, 0, 0).asDiagonal() * R.transpose());
    EXPECT_NEAR(calcVonMisesStress(s), std::abs(sigma), 1e-9 * std::abs(sigma));
    EXPECT_NEAR(calcMaximumShearStress(s), std::abs(sigma) / 2, 1e-9 * std::abs(sigma));
}

TEST(StressInvariants, PureShearAndAHydrostaticState) {
    const double tau = 3e6;
    Voigt shear = Voigt::Zero();
    shear(4) = tau;  // xz
    EXPECT_NEAR(calcVonMisesStress(shear), std::sqrt(3.0) * tau, 1e-9 * tau);
    EXPECT_NEAR(calcMaximumShearStress(shear), tau, 1e-9 * tau);
    Voigt hydrostatic = Voigt::Zero();
    hydrostatic.head<3>().setConstant(-40e6);
    EXPECT_NEAR(calcVonMisesStress(hydrostatic), 0, 1e-9 * 40e6);
    EXPECT_NEAR(calcMaximumShearStress(hydrostatic), 0, 1e-9 * 40e6);
}

}  // namespace
}  // namespace kneewear
