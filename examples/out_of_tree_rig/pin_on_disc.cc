#include "pin_on_disc.h"

#include <cmath>

#include "common/input_error.h"
#include "numerics/root_finding.h"
#include "io/study_section.h"
#include "mesh/layer_thickness.h"
#include "mesh/mesh_generators.h"
#include "registry.h"

namespace pin_on_disc {

using namespace kneewear;

PinOnDiscSpec makePinOnDiscSpec(const Study& study) {
    PinOnDiscSpec spec;
    StudySection station(study.station, "station", study.source);
    spec.load = station.number("load_N", spec.load, 1e-3, 1e5);
    spec.trackRadius = 1e-3 * station.number("track_radius_mm", spec.trackRadius * 1e3, 1, 1000);
    spec.pinSide = 1e-3 * station.number("pin_side_mm", spec.pinSide * 1e3, 0.1, 100);
    spec.pinCells = station.integer("pin_cells", spec.pinCells, 1, 1000);
    spec.pinThickness = 1e-3 * station.number("pin_thickness_mm", spec.pinThickness * 1e3, 0.1, 100);
    spec.cycleDuration = station.number("cycle_s", spec.cycleDuration, 1e-3, 1e3);
    station.rejectUnknown();
    if (spec.pinSide * std::sqrt(0.5) >= spec.trackRadius)
        throw InputError(study.source, "field 'station.pin_side_mm' is too large for the track radius",
                         "The pin must not cover the disc's axis");
    spec.material = study.material;
    return spec;
}

struct PinOnDiscRig::Model {
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter{system};
    SimTK::GeneralForceSubsystem forces{system};
    SimTK::MobilizedBody::Slider pin;
    SimTK::MobilizedBody::Pin disc;
    std::unique_ptr<ElasticFoundationContact> contact;
};

PinOnDiscRig::PinOnDiscRig(const PinOnDiscSpec& spec) : m_spec(spec), m_model(std::make_unique<Model>()) {
    Model& m = *m_model;
    const SimTK::Body::Rigid body(SimTK::MassProperties(1.0, SimTK::Vec3(0), SimTK::UnitInertia(1)));
    // The slider moves along its frames' x: turn x onto ground z, at the
    // track radius. The pin's body frame is ground-aligned, its face at z = q.
    const SimTK::Rotation R_xToZ(-SimTK::Pi / 2, SimTK::YAxis);
    m.pin = SimTK::MobilizedBody::Slider(m.matter.updGround(),
                                         SimTK::Transform(R_xToZ, SimTK::Vec3(spec.trackRadius, 0, 0)), body,
                                         SimTK::Transform(R_xToZ));
    SimTK::Force::MobilityConstantForce(m.forces, m.pin, -spec.load);  // pressed down
    m.disc = SimTK::MobilizedBody::Pin(m.matter.updGround(), SimTK::Transform(), body, SimTK::Transform());
    SimTK::Motion::Steady(m.disc, 2 * SimTK::Pi / spec.cycleDuration);

    // The pin's face, facing down (-z) onto the disc's top face (z = 0, +z).
    SurfaceMesh face = transformSurfaceMesh(makeRectangleMesh(spec.pinSide, spec.pinSide, spec.pinCells, spec.pinCells),
                                            SimTK::Transform(SimTK::Rotation(SimTK::Pi, SimTK::XAxis)));
    const double discSide = 2 * (spec.trackRadius + spec.pinSide);
    m_damage = std::make_shared<DamageField>(face.getNumElements());
    ElasticFoundationParameters params;
    params.material = spec.material;
    params.thickness = makeUniformThickness(face, spec.pinThickness);
    params.damage = m_damage;
    m.contact = std::make_unique<ElasticFoundationContact>(m.forces, m.disc, makeRectangleMesh(discSide, discSide, 8, 8),
                                                           m.pin, std::move(face), std::move(params));
    m.system.realizeTopology();
}

PinOnDiscRig::~PinOnDiscRig() = default;

const ElasticFoundationContact& PinOnDiscRig::getContact() const { return *m_model->contact; }

void PinOnDiscRig::solveEquilibrium(SimTK::State& s) const {
    const Model& m = *m_model;
    // Contact force up on the pin at face height z, minus the load.
    const auto excess = [&](double z) {
        m.pin.setOneQ(s, 0, z);
        m.system.realize(s, SimTK::Stage::Velocity);
        return m.contact->getContactReport(s).total.forceOnLayerInG[2] - m_spec.load;
    };
    RootOptions options;
    options.absTolerance = 1e-15;  // m
    m.pin.setOneQ(s, 0, findRoot(excess, -0.99 * m_spec.pinThickness, 0, "pin-on-disc equilibrium", options));
    m.system.realize(s, SimTK::Stage::Velocity);
}

SimTK::State PinOnDiscRig::findStaticPose() {
    SimTK::State s = m_model->system.getDefaultState();
    m_model->system.prescribe(s);
    solveEquilibrium(s);
    return s;
}

std::vector<SimTK::State> PinOnDiscRig::simulateCycle(const SimTK::State& start, int numFrames) {
    // Reserved: a State moved by a growing vector is a copy whose cache must
    // be realized again before it is read (driver/rig.h).
    std::vector<SimTK::State> frames;
    frames.reserve(numFrames);
    const double T = m_spec.cycleDuration;
    for (int i = 0; i < numFrames; ++i) {
        SimTK::State s = start;
        s.updTime() = start.getTime() + i * T / numFrames;
        m_model->disc.setOneQ(s, 0, std::fmod(2 * SimTK::Pi * s.getTime() / T, 2 * SimTK::Pi));
        m_model->system.prescribe(s);
        solveEquilibrium(s);
        frames.push_back(std::move(s));
    }
    return frames;
}

std::vector<FrameOutput> PinOnDiscRig::calcFrameOutputs(const SimTK::State& s) const {
    return {{"disc_angle_deg", m_model->disc.getOneQ(s, 0) * 180 / SimTK::Pi},
            {"pin_face_height_mm", m_model->pin.getOneQ(s, 0) * 1e3}};
}

void registerPinOnDisc() {
    addRigType({"pin-on-disc", "Pin-on-disc tester (out-of-tree example): flat UHMWPE pin, constant load, turning disc",
                "",
                [](const Study& study, std::vector<std::string>*) -> std::unique_ptr<Rig> {
                    return std::make_unique<PinOnDiscRig>(makePinOnDiscSpec(study));
                },
                {"station", "material", "wear", "evolution", "run"}});  // no [implant], no [waveforms]
}

}  // namespace pin_on_disc
