#include "machine/tibial_axes.h"

namespace kneewear {

const char* getName(TibialAxis axis) {
    static const char* names[] = {"ap", "ml", "si", "ie", "vv"};
    return names[static_cast<int>(axis)];
}

bool isRotational(TibialAxis axis) { return axis == TibialAxis::Ie || axis == TibialAxis::Vv; }

SimTK::MobilizedBody addTibialAxis(SimTK::MobilizedBody& parent, TibialAxis axis, const SimTK::Transform& X_GI0,
                                   const SimTK::Body& body) {
    // The mobilizer frame whose x (sliders) or z (pins) is the ground axis.
    SimTK::Transform X_axis;  // ap slides along x, ie turns about z
    if (axis == TibialAxis::Ml) X_axis = SimTK::Transform(SimTK::Rotation(SimTK::UnitVec3(0, 1, 0), SimTK::XAxis));
    if (axis == TibialAxis::Si) X_axis = SimTK::Transform(SimTK::Rotation(SimTK::UnitVec3(0, 0, 1), SimTK::XAxis));
    if (axis == TibialAxis::Vv) X_axis = SimTK::Transform(SimTK::Rotation(SimTK::UnitVec3(1, 0, 0), SimTK::ZAxis));
    const SimTK::Transform X_inboard = axis == TibialAxis::Ap ? SimTK::Transform(X_GI0.p()) * X_axis : X_axis;
    // The insert's frame turned on its fixture by X_GI0's rotation.
    const SimTK::Transform X_outboard = axis == TibialAxis::Vv ? SimTK::Transform(~X_GI0.R()) * X_axis : X_axis;
    if (isRotational(axis)) return SimTK::MobilizedBody::Pin(parent, X_inboard, body, X_outboard);
    return SimTK::MobilizedBody::Slider(parent, X_inboard, body, X_outboard);
}

SimTK::MobilizedBody::Pin addFlexionAxis(SimTK::MobilizedBody& ground, const SimTK::Transform& X_GF0,
                                         const SimTK::Body& body) {
    // Pin about z of its frames: the parent frame's z is ground's -y.
    const SimTK::Transform X_GP(SimTK::Rotation(SimTK::UnitVec3(0, -1, 0), SimTK::ZAxis), X_GF0.p());
    return SimTK::MobilizedBody::Pin(ground, X_GP, body, ~X_GF0 * X_GP);
}

}  // namespace kneewear
