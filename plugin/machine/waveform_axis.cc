#include "machine/waveform_axis.h"

namespace kneewear {
namespace {

class WaveformMotionImpl : public SimTK::Motion::Custom::Implementation {
public:
    explicit WaveformMotionImpl(PeriodicSpline w) : m_w(std::move(w)) {}
    Implementation* clone() const override { return new WaveformMotionImpl(*this); }
    SimTK::Motion::Level getLevel(const SimTK::State&) const override { return SimTK::Motion::Position; }
    void calcPrescribedPosition(const SimTK::State& s, int, SimTK::Real* q) const override {
        q[0] = m_w.calcValue(s.getTime());
    }
    void calcPrescribedPositionDot(const SimTK::State& s, int, SimTK::Real* qdot) const override {
        qdot[0] = m_w.calcFirstDerivative(s.getTime());
    }
    void calcPrescribedPositionDotDot(const SimTK::State& s, int, SimTK::Real* qddot) const override {
        qddot[0] = m_w.calcSecondDerivative(s.getTime());
    }

private:
    PeriodicSpline m_w;
};

class RampMotionImpl : public SimTK::Motion::Custom::Implementation {
public:
    RampMotionImpl(double q0, double rate) : m_q0(q0), m_rate(rate) {}
    Implementation* clone() const override { return new RampMotionImpl(*this); }
    SimTK::Motion::Level getLevel(const SimTK::State&) const override { return SimTK::Motion::Position; }
    void calcPrescribedPosition(const SimTK::State& s, int, SimTK::Real* q) const override {
        q[0] = m_q0 + m_rate * s.getTime();
    }
    void calcPrescribedPositionDot(const SimTK::State&, int, SimTK::Real* qdot) const override { qdot[0] = m_rate; }
    void calcPrescribedPositionDotDot(const SimTK::State&, int, SimTK::Real* qddot) const override { qddot[0] = 0; }

private:
    double m_q0, m_rate;
};

class WaveformMobilityForceImpl : public SimTK::Force::Custom::Implementation {
public:
    WaveformMobilityForceImpl(const SimTK::MobilizedBody& mobod, int whichU, PeriodicSpline w, double scale)
        : m_mobod(mobod), m_whichU(whichU), m_w(std::move(w)), m_scale(scale) {}
    void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>&, SimTK::Vector_<SimTK::Vec3>&,
                   SimTK::Vector& mobilityForces) const override {
        m_mobod.applyOneMobilityForce(s, m_whichU, m_scale * m_w.calcValue(s.getTime()), mobilityForces);
    }
    SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }  // not conservative
    bool dependsOnlyOnPositions() const override { return false; }

private:
    SimTK::MobilizedBody m_mobod;
    int m_whichU;
    PeriodicSpline m_w;
    double m_scale;
};

}  // namespace

WaveformMotion::WaveformMotion(SimTK::MobilizedBody& mobod, PeriodicSpline waveform)
    : SimTK::Motion::Custom(mobod, new WaveformMotionImpl(std::move(waveform))) {}

RampMotion::RampMotion(SimTK::MobilizedBody& mobod, double q0, double rate)
    : SimTK::Motion::Custom(mobod, new RampMotionImpl(q0, rate)) {}

WaveformMobilityForce::WaveformMobilityForce(SimTK::GeneralForceSubsystem& forces,
                                             const SimTK::MobilizedBody& mobod, int whichU,
                                             PeriodicSpline waveform, double scale)
    : SimTK::Force::Custom(forces, new WaveformMobilityForceImpl(mobod, whichU, std::move(waveform), scale)) {}

}  // namespace kneewear
