#include "indenter/sphere_indenter.h"

#include "numerics/root_finding.h"
#include "mesh/layer_thickness.h"
#include "mesh/mesh_generators.h"

namespace kneewear {

SphereIndenter::SphereIndenter(const SphereIndenterSpec& spec)
    : m_spec(spec), m_matter(m_system), m_forces(m_system) {
    // The slider moves along its frames' x axis; turn x onto ground's z.
    const SimTK::Transform X_xToZ(SimTK::Rotation(-SimTK::Pi / 2, SimTK::YAxis));
    const SimTK::Body::Rigid sphereBody(SimTK::MassProperties(1.0, SimTK::Vec3(0), SimTK::UnitInertia(1)));
    m_slider = SimTK::MobilizedBody::Slider(m_matter.updGround(), X_xToZ, sphereBody, X_xToZ);

    SurfaceMesh layer = makeRectangleMesh(spec.layerSize, spec.layerSize, spec.layerCells,
                                          spec.layerCells);
    ElasticFoundationParameters params;
    params.material = spec.material;
    params.thickness = makeUniformThickness(layer, spec.layerThickness);
    m_contact = std::make_unique<ElasticFoundationContact>(
        m_forces, m_slider, makeIcosphereMesh(spec.sphereRadius, spec.sphereLevels),
        m_matter.updGround(), std::move(layer), std::move(params));
    m_system.realizeTopology();
}

SimTK::State SphereIndenter::makeState(double indentation, double speed) const {
    SimTK::State s = m_system.getDefaultState();
    m_slider.setQ(s, m_spec.sphereRadius - indentation);
    m_slider.setU(s, -speed);
    m_system.realize(s, SimTK::Stage::Dynamics);
    return s;
}

double SphereIndenter::findIndentationForLoad(double load) const {
    RootOptions options;
    options.absTolerance = 1e-15;  // m
    return findRoot(
        [&](double d) { return -m_contact->getContactReport(makeState(d)).total.forceOnLayerInG[2] - load; },
        0, 0.99 * m_spec.layerThickness, "SphereIndenter::findIndentationForLoad", options);
}


double calcSphereOnLayerForce(double K, double h, double R, double delta) {
    return K / h * SimTK::Pi * delta * delta * (R - delta / 3);
}

}  // namespace kneewear
