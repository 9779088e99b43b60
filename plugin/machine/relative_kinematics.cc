#include "machine/relative_kinematics.h"

#include <stdexcept>

namespace kneewear {

RelativePoseSequence parseRelativePoseSequence(const std::string& name) {
    if (name == "grood_suntay") return RelativePoseSequence::GroodSuntay;
    if (name == "xyz") return RelativePoseSequence::BodyXyz;
    throw std::invalid_argument("relative pose sequence \"" + name + "\"; expected \"grood_suntay\" or \"xyz\"");
}

namespace {

// The Grood-Suntay axes as columns (e2, e1, e3): the floating axis, C's y and
// I's z, in I. The floating axis e1 x e3 = cos(rx) R_z(rz) x.
SimTK::Mat33 calcGroodSuntayAxes(const SimTK::Rotation& R_IC, double rz) {
    const SimTK::Vec3 e2 = SimTK::Rotation(rz, SimTK::ZAxis) * SimTK::Vec3(1, 0, 0);
    const SimTK::Vec3 e1 = R_IC * SimTK::Vec3(0, 1, 0), e3(0, 0, 1);
    return SimTK::Mat33(e2, e1, e3);
}

}  // namespace

SimTK::Transform calcX_IC(RelativePoseSequence sequence, const RelativePose& pose) {
    const SimTK::Vec3& a = pose.angles;
    if (sequence == RelativePoseSequence::BodyXyz)
        return {SimTK::Rotation(SimTK::BodyRotationSequence, a[0], SimTK::XAxis, a[1], SimTK::YAxis, a[2], SimTK::ZAxis),
                pose.translation};
    const SimTK::Rotation R_IC(SimTK::BodyRotationSequence, a[2], SimTK::ZAxis, a[0], SimTK::XAxis, a[1], SimTK::YAxis);
    return {R_IC, calcGroodSuntayAxes(R_IC, a[2]) * pose.translation};
}

RelativePose calcRelativePose(RelativePoseSequence sequence, const SimTK::Transform& X_IC) {
    if (sequence == RelativePoseSequence::BodyXyz)
        return {X_IC.R().convertThreeAxesRotationToThreeAngles(SimTK::BodyRotationSequence, SimTK::XAxis, SimTK::YAxis,
                                                               SimTK::ZAxis),
                X_IC.p()};
    const SimTK::Vec3 zxy = X_IC.R().convertThreeAxesRotationToThreeAngles(SimTK::BodyRotationSequence, SimTK::ZAxis,
                                                                            SimTK::XAxis, SimTK::YAxis);
    const SimTK::Mat33 axes = calcGroodSuntayAxes(X_IC.R(), zxy[0]);
    return {SimTK::Vec3(zxy[1], zxy[2], zxy[0]), axes.invert() * X_IC.p()};
}

namespace {

// F in G at flexion q: turned about ground's -y through X_GF0's origin.
SimTK::Transform calcX_GF(const KneeImplant& implant, double flexion) {
    return {SimTK::Rotation(-flexion, SimTK::YAxis) * implant.X_GF0.R(), implant.X_GF0.p()};
}

}  // namespace

SimTK::Transform calcX_IC(const KneeImplant& implant, const StationCoordinates& q) {
    using A = TibialAxis;
    const auto at = [&](A axis) { return q.tibial[static_cast<int>(axis)]; };
    const SimTK::Transform X_GI(SimTK::Rotation(SimTK::BodyRotationSequence, at(A::Ie), SimTK::ZAxis, at(A::Vv),
                                                SimTK::XAxis) *
                                    implant.X_GI0.R(),
                                implant.X_GI0.p() + SimTK::Vec3(at(A::Ap), at(A::Ml), at(A::Si)));
    return ~X_GI * calcX_GF(implant, q.flexion) * implant.X_FC;
}

StationCoordinates calcStationCoordinates(const KneeImplant& implant, const SimTK::Transform& X_IC) {
    const SimTK::Rotation A = implant.X_GF0.R() * implant.X_FC.R() * ~X_IC.R() * ~implant.X_GI0.R();
    const SimTK::Vec3 yzx =
        A.convertThreeAxesRotationToThreeAngles(SimTK::BodyRotationSequence, SimTK::YAxis, SimTK::ZAxis, SimTK::XAxis);
    StationCoordinates q;
    q.flexion = yzx[0];
    const SimTK::Transform X_GI = calcX_GF(implant, q.flexion) * implant.X_FC * ~X_IC;
    const SimTK::Vec3 moved = X_GI.p() - implant.X_GI0.p();
    q.tibial = {moved[0], moved[1], moved[2], yzx[1], yzx[2]};
    return q;
}

MeasuredKinematics::MeasuredKinematics(const std::vector<double>& times, const std::vector<KneeKinematics>& samples,
                                       double period) {
    std::array<std::vector<double>, 6> values;
    for (const KneeKinematics& k : samples) {
        const double v[6] = {k.flexion, k.varusValgus, k.internalExternal, k.anteriorPosterior, k.medialLateral,
                             k.superiorInferior};
        for (int c = 0; c < 6; ++c) values[c].push_back(v[c]);
    }
    for (int c = 0; c < 6; ++c) m_splines[c] = PeriodicSpline(times, values[c], period);
}

KneeKinematics MeasuredKinematics::calcValue(double t) const {
    return {m_splines[0].calcValue(t), m_splines[1].calcValue(t), m_splines[2].calcValue(t),
            m_splines[3].calcValue(t), m_splines[4].calcValue(t), m_splines[5].calcValue(t)};
}

void appendMeasuredOutputs(const MeasuredKinematics& measured, double t, double anatomicalSign,
                           std::vector<FrameOutput>& out) {
    for (FrameOutput& o : getFrameOutputs(measured.calcValue(t), anatomicalSign))
        out.push_back({"measured_" + o.name, o.value});
}

}  // namespace kneewear
