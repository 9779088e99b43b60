#include "cylinder/cylinder_on_plate_closed_form.h"

#include <gtest/gtest.h>

#include <cmath>

#include "cylinder/cylinder_validation.h"

namespace kneewear {
namespace {

CylinderWearInputs makeInputs() {
    return makeCylinderWearInputs(CylinderOnPlateSpec{}, getCylinderValidationWearFactor());
}

}  // namespace

TEST(CylinderClosedForm, SegmentFunctionSeriesMatchesDirectFormula) {
    for (double th : {0.049, 0.03, 0.01})
        EXPECT_NEAR(calcSegmentFunction(th) / (th - std::sin(th) * std::cos(th)), 1, 1e-10) << th;
    EXPECT_NEAR(calcSegmentFunction(1e-6) / (2.0 / 3 * 1e-18), 1, 1e-10);  // 2 th^3 / 3
    EXPECT_DOUBLE_EQ(calcSegmentFunction(0.5), 0.5 - std::sin(0.5) * std::cos(0.5));
}

TEST(CylinderClosedForm, SatisfiesA1ToA6) {
    const CylinderWearInputs in = makeInputs();
    const double C = in.confinedModulus / in.plateThickness;
    for (double N : {1e5, 1e6, 5e6}) {
        const CylinderWearSolution s = calcCylinderWearClosedForm(in, N);
        // A1 from docs/method.md's numbers, not the inputs' fields: k = 1e-7
        // mm^3/(N m) = 1e-16 m^3/(N m), S = 2 pi 40 mm per cycle, F = 1000 N.
        EXPECT_NEAR(s.wearVolume / (1e-16 * N * 2 * SimTK::Pi * 0.040 * 1000), 1, 1e-12);     // A1
        EXPECT_NEAR(s.wearDepth, s.wornRadius * (1 - std::cos(s.wornHalfAngle)), 1e-15);       // A2
        // A3 and A4 together: the worn area's edge (A3: a = A / 2w) lies on the
        // worn circle of radius R_w and depth delta (A2), whose chord half-
        // width is sqrt(2 R_w delta - delta^2) (sagitta theorem).
        const double chordHalfWidth = std::sqrt(2 * s.wornRadius * s.wearDepth - s.wearDepth * s.wearDepth);
        EXPECT_NEAR(s.wearArea / (2 * in.plateWidth) / chordHalfWidth, 1, 1e-9);            // A3, A4
        EXPECT_NEAR(s.wornRadius * s.wornRadius * calcSegmentFunction(s.wornHalfAngle) * in.plateWidth /
                        s.wearVolume, 1, 1e-10);                                                // A5
        EXPECT_NEAR(C * (in.cylinderRadius * in.cylinderRadius * calcSegmentFunction(s.contactHalfAngle) *
                             in.plateWidth - s.wearVolume) / in.load, 1, 1e-10);                // A6
    }
    // Known magnitudes of the validation case at 5 Mc: V = 125.7 mm^3.
    EXPECT_NEAR(calcCylinderWearClosedForm(in, 5e6).wearVolume * 1e9, 125.66, 0.01);
}

TEST(CylinderClosedForm, FlatAtZeroCyclesAndWearWidensContact) {
    const CylinderWearInputs in = makeInputs();
    const CylinderWearSolution s0 = calcCylinderWearClosedForm(in, 0);
    EXPECT_EQ(s0.wearDepth, 0);
    EXPECT_TRUE(std::isinf(s0.wornRadius));
    // Small-angle A6: F = C R^2 (2/3) th^3 w.
    const double th = std::cbrt(1.5 * in.load * in.plateThickness /
                                (in.confinedModulus * in.cylinderRadius * in.cylinderRadius * in.plateWidth));
    EXPECT_NEAR(s0.contactHalfAngle / th, 1, 1e-3);
    double previous = s0.halfWidth;
    for (double N : {1e6, 2e6, 5e6}) {
        const CylinderWearSolution s = calcCylinderWearClosedForm(in, N);
        EXPECT_GT(s.halfWidth, previous);
        EXPECT_GT(s.wornRadius, in.cylinderRadius);  // the groove is flatter than the cylinder
        previous = s.halfWidth;
    }
}

TEST(CylinderClosedForm, ZeroCyclesMatchesTheContactModelsHalfWidth) {
    // The rig's static pose: elements in contact span 2a (to one 0.1 mm cell).
    CylinderOnPlateRig rig;
    const SimTK::State s = rig.findStaticPose();
    const ContactReport& r = rig.getContact().getContactReport(s);
    const SurfaceMesh& plate = rig.getContact().getLayerSurface();
    double xmax = 0;
    for (const ElementContact& c : r.proximity)
        if (c.isInContact()) xmax = std::max(xmax, std::abs(plate.centroids[c.element][0]));
    const double a = calcCylinderWearClosedForm(makeInputs(), 0).halfWidth;
    EXPECT_NEAR(xmax, a, 1e-4);
    EXPECT_NEAR(r.total.contactArea / (2 * a * rig.getSpec().plateWidth), 1, 0.03);
}

}  // namespace kneewear
