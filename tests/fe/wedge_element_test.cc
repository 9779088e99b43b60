// The linear wedge (wedge_element.h): rigid motions cost nothing, an affine
// displacement gives its exact uniform stress (the patch test) with each
// integration (6 points, B-bar, the centroid line), and the reference volume
// is integrated exactly.
#include "fe/wedge_element.h"

#include <gtest/gtest.h>

namespace kneewear {
namespace {

// A skewed wedge: a slanted top triangle 1.2 mm above a smaller one.
const WedgeNodes kWedge = {SimTK::Vec3(0, 0, 1.2e-3),   SimTK::Vec3(1e-3, 0.1e-3, 1.3e-3), SimTK::Vec3(0.2e-3, 0.9e-3, 1.1e-3),
                           SimTK::Vec3(0.05e-3, 0, 0), SimTK::Vec3(0.9e-3, 0, 0),          SimTK::Vec3(0.1e-3, 0.8e-3, 0)};

WedgeDisplacements makeAffine(const Eigen::Matrix3d& A, const Eigen::Vector3d& c) {
    WedgeDisplacements u;
    for (int n = 0; n < 6; ++n) u.segment<3>(3 * n) = A * Eigen::Vector3d(kWedge[n][0], kWedge[n][1], kWedge[n][2]) + c;
    return u;
}

TEST(WedgeElement, RigidMotionsCostNothing) {
    const Eigen::Matrix<double, 6, 6> D = calcIsotropicElasticity(463e6, 0.46);
    for (WedgeIntegration integration : {WedgeIntegration::Full, WedgeIntegration::MeanDilatation, WedgeIntegration::CentroidLine}) {
        const WedgeStiffness K = calcWedgeStiffness(kWedge, D, integration);
        Eigen::Matrix3d spin;  // a small rotation's skew matrix
        spin << 0, -3, 2, 3, 0, -1, -2, 1, 0;
        for (const WedgeDisplacements& u : {makeAffine(Eigen::Matrix3d::Zero(), Eigen::Vector3d(1e-4, -2e-4, 3e-4)),
                                            makeAffine(1e-4 * spin, Eigen::Vector3d::Zero())})
            EXPECT_LT((K * u).norm(), 1e-9 * K.norm() * u.norm());
        EXPECT_LT((K - K.transpose()).norm(), 1e-9 * K.norm());
    }
}

TEST(WedgeElement, AnAffineDisplacementGivesItsExactStress) {
    const Eigen::Matrix<double, 6, 6> D = calcIsotropicElasticity(463e6, 0.46);
    Eigen::Matrix3d A;
    A << 1e-3, 2e-4, -3e-4, 5e-4, -2e-3, 1e-4, 0, 4e-4, 1.5e-3;
    const Eigen::Matrix3d e = 0.5 * (A + A.transpose());
    Voigt strain;
    strain << e(0, 0), e(1, 1), e(2, 2), 2 * e(1, 2), 2 * e(0, 2), 2 * e(0, 1);
    const Voigt exact = D * strain;
    for (WedgeIntegration integration : {WedgeIntegration::Full, WedgeIntegration::MeanDilatation, WedgeIntegration::CentroidLine}) {
        const Voigt s = calcWedgeStress(kWedge, D, integration, makeAffine(A, Eigen::Vector3d(1e-5, 0, 0)));
        EXPECT_LT((s - exact).norm(), 1e-9 * exact.norm());
    }
}

TEST(WedgeElement, AStraightPrismsVolumeIsAreaTimesHeight) {
    const WedgeNodes prism = {SimTK::Vec3(0, 0, 2e-3), SimTK::Vec3(3e-3, 0, 2e-3), SimTK::Vec3(0, 1e-3, 2e-3),
                              SimTK::Vec3(0, 0, 0),    SimTK::Vec3(3e-3, 0, 0),    SimTK::Vec3(0, 1e-3, 0)};
    EXPECT_NEAR(calcWedgeVolume(prism), 1.5e-6 * 2e-3, 1e-20);
    EXPECT_THROW(calcIsotropicElasticity(463e6, 0.5), std::invalid_argument);
}

}  // namespace
}  // namespace kneewear
