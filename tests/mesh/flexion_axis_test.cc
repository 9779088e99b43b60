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

// Faces the fit must not be fooled by, added to a femur: small triangles on
// an arc of `radius` about C's y axis at sagittal angles [from, to] (outward
// normals in the sagittal band) over y in [yLo, yHi] (m, rad).
SurfaceMesh addArcFaces(const SurfaceMesh& femur, double radius, double from, double to, double yLo, double yHi, int count) {
    std::vector<SimTK::Vec3> v = femur.vertices;
    std::vector<std::array<int, 3>> t = femur.triangles;
    for (int i = 0; i < count; ++i) {
        const double theta = from + (to - from) * (i + 0.5) / count;
        const double y = yLo + (yHi - yLo) * ((i * 7) % count + 0.5) / count;
        const SimTK::Vec3 p(-radius * std::sin(theta), y, -radius * std::cos(theta));
        const SimTK::Vec3 tangent(-std::cos(theta), 0, std::sin(theta));
        const int k = static_cast<int>(v.size());
        v.insert(v.end(), {p, p + 5e-4 * tangent, p + SimTK::Vec3(0, 5e-4, 0)});
        t.push_back({k, k + 1, k + 2});
    }
    return buildSurfaceMesh(v, t, "contaminated.stl");
}

// Issue 38.1: faces between the condyles (an intercondylar notch, a
// trochlear groove running into it, a posterior-stabilized box) neither
// split a condyle nor bend its circle, in the component frame or a foreign
// one: radii within 0.05 mm, the axis within 0.05 mm and 0.05 deg of the
// clean femur's, the contaminating faces rejected.
TEST(FlexionAxis, FacesBetweenTheCondylesDoNotFoolTheFit) {
    const SurfaceMesh clean = makeCruciateRetainingImplant({}).femoral;
    const FlexionAxisFit reference = fitFlexionAxis(clean, 10 * kDeg, 90 * kDeg);
    EXPECT_TRUE(reference.warnings.empty()) << reference.warnings.front();
    struct Case {
        const char* name;
        SurfaceMesh femur;
    };
    const std::vector<Case> cases = {
        // ~40 notch faces with normals over 15-83 deg, off centre as a real notch's rims are.
        {"notch", addArcFaces(clean, 0.028, 15 * kDeg, 83 * kDeg, -0.006, 0.004, 40)},
        {"groove", addArcFaces(clean, 0.033, 10 * kDeg, 40 * kDeg, -0.003, 0.003, 30)},
        {"box", addArcFaces(addArcFaces(clean, 0.012, 60 * kDeg, 90 * kDeg, -0.008, 0.008, 30), 0.020, 20 * kDeg,
                            70 * kDeg, -0.008, 0.008, 30)},
    };
    const SimTK::Transform X(SimTK::Rotation(SimTK::BodyRotationSequence, 3 * kDeg, SimTK::XAxis, 7 * kDeg,
                                             SimTK::YAxis, -4 * kDeg, SimTK::ZAxis),
                             SimTK::Vec3(-0.02, 0.011, 0.35));
    for (const Case& c : cases) {
        for (const bool foreign : {false, true}) {
            SCOPED_TRACE(std::string(c.name) + (foreign ? " in a foreign frame" : ""));
            const SurfaceMesh femur = foreign ? transformSurfaceMesh(c.femur, X) : c.femur;
            const double shift = foreign ? 7 * kDeg : 0;  // the sagittal angles turn with the rotation about y
            const FlexionAxisFit fit = fitFlexionAxis(femur, 10 * kDeg + shift, 90 * kDeg + shift);
            const SimTK::Vec3 point = foreign ? X * reference.axis.point : reference.axis.point;
            const SimTK::Vec3 direction = foreign ? X.R() * reference.axis.direction : SimTK::Vec3(reference.axis.direction);
            const SimTK::Vec3 off = fit.axis.point - point;
            EXPECT_LT((off - SimTK::dot(off, direction) * direction).norm(), 5e-5);
            EXPECT_GT(std::abs(SimTK::dot(fit.axis.direction, direction)), std::cos(0.05 * kDeg));
            int rejected = 0;
            for (int k = 0; k < 2; ++k) {
                EXPECT_NEAR(fit.condyles[k].radius, reference.condyles[k].radius, 5e-5);
                rejected += fit.condyles[k].numRejected;
            }
            EXPECT_GE(rejected, 25);  // most contaminating faces (in the band) rejected, not fitted
        }
    }
}

// Issue 38.1: the shipped variants are the test of the warnings: the default
// and the asymmetric design (38 / 34 mm, each circular, on one axis) fit
// cleanly; the J-curve (38, 30, 20 mm arcs) warns that its profile is not
// one circle over the fitted range and names it; a femur turned 3 deg in
// the frontal plane warns of the tilt.
TEST(FlexionAxis, TheFitWarnsWhenItLooksImplausible) {
    for (const char* clean : {"default", "asymmetric"}) {
        const FlexionAxisFit fit = fitFlexionAxis(makeCruciateRetainingImplant(makeImplantVariant(clean)).femoral,
                                                  10 * kDeg, 90 * kDeg);
        EXPECT_TRUE(fit.warnings.empty()) << clean << ": " << fit.warnings.front();
        EXPECT_LT(fit.tilt, 1e-4 * kDeg) << clean;
    }
    const FlexionAxisFit j = fitFlexionAxis(makeCruciateRetainingImplant(makeImplantVariant("j-curve")).femoral,
                                            10 * kDeg, 90 * kDeg);
    ASSERT_FALSE(j.warnings.empty());
    EXPECT_NE(j.warnings[0].find("over flexion 10 to 90 deg is contaminated or not one circle"), std::string::npos)
        << j.warnings[0];
    const SurfaceMesh tilted = transformSurfaceMesh(makeCruciateRetainingImplant({}).femoral,
                                                    SimTK::Transform(SimTK::Rotation(3 * kDeg, SimTK::XAxis)));
    const FlexionAxisFit t = fitFlexionAxis(tilted, 10 * kDeg, 90 * kDeg);
    EXPECT_NEAR(t.tilt, 3 * kDeg, 0.05 * kDeg);
    EXPECT_NEAR(std::abs(t.frontalTilt), 3 * kDeg, 0.05 * kDeg);
    bool warned = false;
    for (const std::string& w : t.warnings) warned |= w.find("the axis tilts 3") != std::string::npos;
    EXPECT_TRUE(warned);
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
