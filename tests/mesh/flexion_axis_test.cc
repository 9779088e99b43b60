#include "mesh/flexion_axis.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "common/test_helpers.h"
#include "mesh/implant_geometry.h"

namespace kneewear {
namespace {

const double kDeg = SimTK::Pi / 180;

TEST(FlexionAxis, FitRecoversTheSagittalArcCentreOfASingleRadiusFemur) {
    // The generated condyles' lowest lines are circles of radius 38 mm about
    // F's y axis: the fit must find that axis and radius (to the facets'
    // chord error, R (1 - cos(dphi/2)) ~ 0.01 mm at 160 cells over 150 deg).
    const CruciateRetainingImplantSpec spec;
    const SurfaceMesh femoral = makeCruciateRetainingImplant(spec).femoral;
    const FlexionAxisFit fit = fitFlexionAxis(femoral, 10 * kDeg, 90 * kDeg);
    EXPECT_NEAR(fit.axis.point[0], 0, 2e-5);
    EXPECT_NEAR(fit.axis.point[2], 0, 2e-5);
    EXPECT_NEAR(std::abs(fit.axis.direction[1]), 1, 1e-6);
    for (const CondyleCircleFit& c : fit.condyles) {
        // The circle through triangle centroids lies inside the lowest line
        // by up to the frontal patch's sag; the centroids of the fitted band
        // are on tori, so the radius lies between R - sag and R.
        EXPECT_GT(c.radius, spec.femoralSagittalRadius - 2e-3);
        EXPECT_LT(c.radius, spec.femoralSagittalRadius);
        EXPECT_GT(c.numPoints, 100);
        EXPECT_LT(c.rmsResidual, 2e-3);
    }
    EXPECT_LT(fit.condyles[0].centre[1], 0);  // the -y condyle first
    EXPECT_NEAR(fit.condyles[1].centre[1] - fit.condyles[0].centre[1], spec.condyleSpacing, 2e-3);
}

TEST(FlexionAxis, FitMovesWithTheMesh) {
    // Covariance: fitting a rigidly moved femur gives the moved axis.
    const SurfaceMesh femoral = makeCruciateRetainingImplant({}).femoral;
    const SimTK::Transform X(SimTK::Rotation(SimTK::BodyRotationSequence, 2 * kDeg, SimTK::XAxis, 5 * kDeg,
                                             SimTK::YAxis, -3 * kDeg, SimTK::ZAxis),
                             SimTK::Vec3(0.004, -0.002, 0.031));
    const FlexionAxisFit a = fitFlexionAxis(femoral, 10 * kDeg, 90 * kDeg);
    const FlexionAxisFit b = fitFlexionAxis(transformSurfaceMesh(femoral, X), 10 * kDeg + 5 * kDeg, 90 * kDeg + 5 * kDeg);
    // The moved axis passes through the moved point within 0.1 mm.
    const SimTK::Vec3 moved = X * a.axis.point, d = X.R() * a.axis.direction;
    const SimTK::Vec3 off = b.axis.point - moved;
    EXPECT_LT((off - SimTK::dot(off, d) * d).norm(), 1e-4);
    EXPECT_GT(std::abs(SimTK::dot(b.axis.direction, d)), 1 - 1e-4);
}

TEST(FlexionAxis, TheFemoralFrameSitsOnTheAxis) {
    const FlexionAxis axis{SimTK::Vec3(0.01, 0.002, 0.04), SimTK::UnitVec3(0.05, -1, 0.1)};
    const SimTK::Transform X_CF = calcX_CF(axis);
    EXPECT_NEAR((X_CF.p() - axis.point).norm(), 0, 0);
    // y along the axis, turned to C's +y; x in C's x-y plane... perpendicular to y.
    const SimTK::Vec3 yF = X_CF.R().y(), xF = X_CF.R().x();
    EXPECT_NEAR(SimTK::dot(yF, -SimTK::Vec3(axis.direction)), 1, 1e-15);
    EXPECT_NEAR(SimTK::dot(xF, yF), 0, 1e-15);
    EXPECT_GT(xF[0], 0.99);
    EXPECT_THROW(calcX_CF({SimTK::Vec3(0), SimTK::UnitVec3(1, 0.2, 0)}), std::invalid_argument);
}

TEST(FlexionAxis, TooFewPosteriorTrianglesIsAClearError) {
    // The generated condyles end at 115 deg: nothing faces 150 to 170 deg.
    const SurfaceMesh femoral = makeCruciateRetainingImplant({}).femoral;
    testing::expectInputError([&] { fitFlexionAxis(femoral, 150 * kDeg, 170 * kDeg); },
                              {"fitting the flexion axis", "posterior condyles", "at least 12"});
}

}  // namespace
}  // namespace kneewear
