#include "cylinder/cylinder_on_plate.h"

#include <cmath>

#include "numerics/root_finding.h"
#include "mesh/layer_thickness.h"
#include "mesh/mesh_generators.h"

namespace kneewear {

struct CylinderOnPlateRig::Model {
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter{system};
    SimTK::GeneralForceSubsystem forces{system};
    SimTK::MobilizedBody::Slider carriage;
    SimTK::MobilizedBody::Pin cylinder;
    std::unique_ptr<ElasticFoundationContact> contact;
};

CylinderOnPlateRig::CylinderOnPlateRig(const CylinderOnPlateSpec& spec)
    : m_spec(spec), m_model(std::make_unique<Model>()) {
    Model& m = *m_model;
    const SimTK::Body::Rigid body(SimTK::MassProperties(1.0, SimTK::Vec3(0), SimTK::UnitInertia(1)));
    // Slider moves along its frames' x: turn x onto ground z. Pin turns about
    // its frames' z: turn z onto ground y (the cylinder axis).
    const SimTK::Transform X_xToZ(SimTK::Rotation(-SimTK::Pi / 2, SimTK::YAxis));
    m.carriage = SimTK::MobilizedBody::Slider(m.matter.updGround(), X_xToZ, body, X_xToZ);
    // (The carriage's body frame is ground-aligned: both slider frames are X_xToZ.)
    const SimTK::Transform X_zToY(SimTK::Rotation(-SimTK::Pi / 2, SimTK::XAxis));
    m.cylinder = SimTK::MobilizedBody::Pin(m.carriage, X_zToY, body, X_zToY);
    SimTK::Motion::Steady(m.cylinder, spec.spinRate);
    SimTK::Force::MobilityConstantForce(m.forces, m.carriage, -spec.load);

    SurfaceMesh plate = makeRectangleMesh(spec.plateLength, spec.plateWidth, spec.plateCells, 1);
    m_damage = std::make_shared<DamageField>(plate.getNumElements());
    ElasticFoundationParameters params;
    params.material = spec.material;
    params.thickness = makeUniformThickness(plate, spec.plateThickness);
    params.damage = m_damage;
    m.contact = std::make_unique<ElasticFoundationContact>(
        m.forces, m.cylinder,
        makeCylinderMesh(spec.cylinderRadius, spec.cylinderLength, spec.cylinderFacets, 1),
        m.matter.updGround(), std::move(plate), std::move(params));
    m.system.realizeTopology();
}

CylinderOnPlateRig::~CylinderOnPlateRig() = default;

const ElasticFoundationContact& CylinderOnPlateRig::getContact() const { return *m_model->contact; }

void CylinderOnPlateRig::solveEquilibrium(SimTK::State& s) const {
    const Model& m = *m_model;
    const double R = m_spec.cylinderRadius, h = m_spec.plateThickness;
    // Load carried by the contact at carriage height z (the cylinder axis).
    const auto excess = [&](double z) {
        m.carriage.setOneQ(s, 0, z);
        m.system.realize(s, SimTK::Stage::Velocity);
        return -m.contact->getContactReport(s).total.forceOnLayerInG[2] - m_spec.load;
    };
    RootOptions options;
    options.absTolerance = 1e-15;  // m
    const double z = findRoot(excess, R - 0.99 * h, R, "cylinder-on-plate static equilibrium", options);
    m.carriage.setOneQ(s, 0, z);
    m.system.realize(s, SimTK::Stage::Velocity);
}

SimTK::State CylinderOnPlateRig::findStaticPose() {
    SimTK::State s = m_model->system.getDefaultState();
    m_model->system.prescribe(s);
    solveEquilibrium(s);
    return s;
}

std::vector<SimTK::State> CylinderOnPlateRig::simulateCycle(const SimTK::State& start, int numFrames) {
    return solveCycleFrames(start, numFrames, getCycleDuration(), [this](SimTK::State& s) {
        m_model->cylinder.setOneQ(s, 0, std::fmod(m_spec.spinRate * s.getTime(), 2 * SimTK::Pi));
        m_model->system.prescribe(s);
        solveEquilibrium(s);
    });
}

}  // namespace kneewear
