#include "pin_on_plate/pin_on_plate.h"

#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "common/input_error.h"
#include "numerics/root_finding.h"
#include "io/study_section.h"
#include "io/waveforms.h"
#include "mesh/layer_thickness.h"
#include "mesh/mesh_generators.h"
#include "units/units.h"

namespace kneewear {

double PlatePath::calcCycleDuration() const {
    switch (shape) {
    case Shape::Linear: return 2 * a / speed;
    case Shape::Rectangle: return 2 * (a + b) / speed;
    case Shape::Circle: return SimTK::Pi * a / speed;
    case Shape::Ellipse:
    case Shape::Table: return cycle;
    }
    return 0;
}

double PlatePath::calcSlidingDistancePerCycle() const {
    if (shape == Shape::Table) {  // midpoint rule on |v|, fine enough for splines
        const int n = 20000;
        double s = 0;
        for (int i = 0; i < n; ++i) {
            SimTK::Vec2 p, v;
            calcMotion((i + 0.5) * cycle / n, p, v);
            s += v.norm() * cycle / n;
        }
        return s;
    }
    if (shape != Shape::Ellipse) return speed * calcCycleDuration();
    // Ramanujan's second approximation of the perimeter (relative error < 1e-9 for A/B < 4).
    const double p = a / 2, q = b / 2, h = (p - q) * (p - q) / ((p + q) * (p + q));
    return SimTK::Pi * (p + q) * (1 + 3 * h / (10 + std::sqrt(4 - 3 * h)));
}

void PlatePath::calcMotion(double t, SimTK::Vec2& p, SimTK::Vec2& v) const {
    const double T = calcCycleDuration(), phase = t / T - std::floor(t / T);  // in [0, 1)
    switch (shape) {
    case Shape::Linear: {  // -L/2 -> L/2 -> -L/2
        const bool out = phase < 0.5;
        p = SimTK::Vec2(a * (out ? 2 * phase - 0.5 : 1.5 - 2 * phase), 0);
        v = SimTK::Vec2(out ? speed : -speed, 0);
        return;
    }
    case Shape::Rectangle: {  // counter-clockwise from (-A/2, -B/2)
        const double s = phase * 2 * (a + b);
        const SimTK::Vec2 corner[4] = {{-a / 2, -b / 2}, {a / 2, -b / 2}, {a / 2, b / 2}, {-a / 2, b / 2}};
        const SimTK::Vec2 dir[4] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
        const double ends[4] = {a, a + b, 2 * a + b, 2 * (a + b)};
        // A corner belongs to the side it starts (to round-off in t / T), so
        // frames on the corners split the path by the sides' lengths.
        int side = 0;
        while (side < 3 && s >= ends[side] - 1e-12 * ends[3]) ++side;
        const double along = std::max(0.0, s - (side ? ends[side - 1] : 0));
        p = corner[side] + along * dir[side];
        v = speed * dir[side];
        return;
    }
    case Shape::Table:
        p = SimTK::Vec2(x->calcValue(t), y->calcValue(t));
        v = SimTK::Vec2(x->calcFirstDerivative(t), y->calcFirstDerivative(t));
        return;
    case Shape::Circle:
    case Shape::Ellipse: {
        const double w = 2 * SimTK::Pi / T, th = 2 * SimTK::Pi * phase;
        const double rx = a / 2, ry = (shape == Shape::Circle ? a : b) / 2;
        p = SimTK::Vec2(rx * std::cos(th), ry * std::sin(th));
        v = SimTK::Vec2(-rx * w * std::sin(th), ry * w * std::cos(th));
        return;
    }
    }
}

PinOnPlateSpec makePinOnPlateSpec(const Study& study) {
    StudySection station(study.station, "station", study.source);
    PinOnPlateSpec spec;
    const double mm = metresFromMillimetres(1);
    spec.pinDiameter = station.requiredNumber("pin_diameter_mm", 0.1, 1e3, "by rig 'pin-on-plate'") * mm;
    spec.pinLength = station.requiredNumber("pin_length_mm", 0.1, 1e3, "by rig 'pin-on-plate'") * mm;
    spec.pinCells = station.integer("pin_cells", spec.pinCells, 2, 400);
    spec.pinEndRadius = station.number("pin_end_radius_mm", 0, 0, 1e4) * mm;
    if (spec.pinEndRadius > 0 && spec.pinEndRadius < spec.pinDiameter / 2)
        throw InputError(study.source, "field 'station.pin_end_radius_mm' is below the pin's radius",
                         "Give 0 for a flat end or a radius >= pin_diameter_mm / 2");
    spec.load = station.requiredNumber("load_N", 1e-6, 1e6, "by rig 'pin-on-plate'");
    spec.loadAmplitude = station.number("load_amplitude_N", 0, 0, 0.999 * spec.load);
    spec.pinRotationAmplitude = station.number("pin_rotation_deg", 0, 0, 180) * SimTK::Pi / 180;
    // The path is one table, so an override replaces all of it: --set
    // 'station.path={shape="linear", stroke_mm=25.0, speed_mm_per_s=35.0}'.
    const nlohmann::json pathJ = station.sub("path");
    if (pathJ.is_null())
        throw InputError(study.source, "table 'station.path' is required by rig 'pin-on-plate'",
                         "e.g. path = { shape = \"rectangle\", side_a_mm = 25.0, side_b_mm = 10.0, speed_mm_per_s = 35.0 }");
    StudySection pathSection(pathJ, station.path("path"), study.source);
    const std::string shape =
        pathSection.requiredText("shape", {"linear", "rectangle", "circle", "ellipse", "table"}, "by rig 'pin-on-plate'");
    PlatePath& path = spec.path;
    const std::string why = "by path '" + shape + "'";
    if (shape == "table") {
        path.shape = PlatePath::Shape::Table;
        path.cycle = pathSection.requiredNumber("cycle_s", 1e-3, 1e4, why);
        const std::string file = pathSection.requiredText("file", {}, why);
        const std::string resolved =
            (std::filesystem::absolute(study.source).parent_path() / file).lexically_normal().string();
        checkStudyInputFile(study, pathSection.path("file"), resolved);
        const WaveformTable table = readWaveformTable(resolved);
        auto column = [&](const std::string& name, bool required) -> const std::vector<double>* {
            for (size_t c = 0; c < table.columns.size(); ++c)
                if (table.columns[c] == name) return &table.data[c];
            if (required)
                throw InputError(resolved, "has no column '" + name + "'",
                                 "A path table has columns time_s, x_mm, y_mm and optionally rotation_deg");
            return nullptr;
        };
        const std::vector<double>& time = *column("time_s", true);
        auto spline = [&](const std::vector<double>& values, double toSi) {
            std::vector<double> si(values);
            for (double& v : si) v *= toSi;
            try {
                return std::make_shared<const PeriodicSpline>(time, si, path.cycle);
            } catch (const std::invalid_argument& e) {
                throw InputError(resolved, e.what(), "Give >= 3 rows at increasing times within one cycle_s");
            }
        };
        path.x = spline(*column("x_mm", true), mm);
        path.y = spline(*column("y_mm", true), mm);
        if (const std::vector<double>* r = column("rotation_deg", false)) path.rotation = spline(*r, SimTK::Pi / 180);
    } else if (shape == "linear") {
        path.shape = PlatePath::Shape::Linear;
        path.a = pathSection.requiredNumber("stroke_mm", 1e-3, 1e4, why) * mm;
    } else if (shape == "circle") {
        path.shape = PlatePath::Shape::Circle;
        path.a = pathSection.requiredNumber("diameter_mm", 1e-3, 1e4, why) * mm;
    } else {
        path.shape = shape == "rectangle" ? PlatePath::Shape::Rectangle : PlatePath::Shape::Ellipse;
        path.a = pathSection.requiredNumber("side_a_mm", 1e-3, 1e4, why) * mm;
        path.b = pathSection.requiredNumber("side_b_mm", 1e-3, 1e4, why) * mm;
    }
    if (path.shape == PlatePath::Shape::Ellipse) path.cycle = pathSection.requiredNumber("cycle_s", 1e-3, 1e4, why);
    else if (path.shape != PlatePath::Shape::Table) path.speed = pathSection.requiredNumber("speed_mm_per_s", 1e-3, 1e5, why) * mm;
    pathSection.rejectUnknown();
    if (path.rotation && spec.pinRotationAmplitude > 0)
        throw InputError(study.source, "field 'station.pin_rotation_deg' is given and the path table has rotation_deg",
                         "Give the pin's rotation in one place");
    station.rejectUnknown();
    spec.material = study.material;
    return spec;
}

struct PinOnPlateRig::Model {
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter{system};
    SimTK::GeneralForceSubsystem forces{system};
    SimTK::MobilizedBody::Translation plate;
    SimTK::MobilizedBody::Slider carriage;
    SimTK::MobilizedBody::Pin pin;
    std::unique_ptr<ElasticFoundationContact> contact;
};

PinOnPlateRig::PinOnPlateRig(const PinOnPlateSpec& spec) : m_spec(spec), m_model(std::make_unique<Model>()) {
    if (!(spec.loadAmplitude >= 0 && spec.loadAmplitude < spec.load))
        throw std::invalid_argument("PinOnPlateRig: load amplitude " + std::to_string(spec.loadAmplitude) +
                                    " N must be in [0, load = " + std::to_string(spec.load) + " N)");
    Model& m = *m_model;
    const SimTK::Body::Rigid body(SimTK::MassProperties(1.0, SimTK::Vec3(0), SimTK::UnitInertia(1)));
    // The plate's top face is z = 0 of its frame; it translates in x, y under the pin.
    m.plate = SimTK::MobilizedBody::Translation(m.matter.updGround(), body);
    // Slider along x: turn x onto ground z for the pin's height; the pin
    // turns about its own z (ground z).
    const SimTK::Transform X_xToZ(SimTK::Rotation(-SimTK::Pi / 2, SimTK::YAxis));
    m.carriage = SimTK::MobilizedBody::Slider(m.matter.updGround(), X_xToZ, body, X_xToZ);
    m.pin = SimTK::MobilizedBody::Pin(m.carriage, body);

    // The path's extent plus the pin on every side, so the face never leaves the plate.
    SimTK::Vec2 lo(SimTK::Infinity), hi(-SimTK::Infinity);
    const double T = spec.path.calcCycleDuration();
    for (int i = 0; i < 400; ++i) {
        SimTK::Vec2 p, v;
        spec.path.calcMotion(i * T / 400, p, v);
        for (int k = 0; k < 2; ++k) lo[k] = std::min(lo[k], p[k]), hi[k] = std::max(hi[k], p[k]);
    }
    const double margin = 2 * spec.pinDiameter;
    SurfaceMesh plate = makeRectangleMesh(hi[0] - lo[0] + margin, hi[1] - lo[1] + margin, 2, 2);
    SurfaceMesh face = makeDiscMesh(spec.pinDiameter / 2, spec.pinCells, SimTK::Vec3(0, 0, -1));
    if (spec.pinEndRadius > 0) {  // lift the disc onto the cap z = R - sqrt(R^2 - r^2)
        const double R = spec.pinEndRadius;
        std::vector<SimTK::Vec3> vertices = face.vertices;
        for (SimTK::Vec3& v : vertices) v[2] = R - std::sqrt(std::max(0.0, R * R - v[0] * v[0] - v[1] * v[1]));
        face = buildSurfaceMesh(vertices, face.triangles, "spherical pin end");
    }
    m_damage = std::make_shared<DamageField>(face.getNumElements());
    ElasticFoundationParameters params;
    params.material = spec.material;
    params.thickness = makeUniformThickness(face, spec.pinLength);
    params.damage = m_damage;
    // The plate is centred on the path's centre (0 for every named shape).
    m.contact = std::make_unique<ElasticFoundationContact>(m.forces, m.plate, std::move(plate), m.pin,
                                                           std::move(face), std::move(params));
    m.system.realizeTopology();
}

PinOnPlateRig::~PinOnPlateRig() = default;

const ElasticFoundationContact& PinOnPlateRig::getContact() const { return *m_model->contact; }

double PinOnPlateRig::calcLoad(double t) const {
    return m_spec.load + m_spec.loadAmplitude * std::sin(2 * SimTK::Pi * t / getCycleDuration());
}

void PinOnPlateRig::setMotion(SimTK::State& s) const {
    const Model& m = *m_model;
    const double t = s.getTime(), w = 2 * SimTK::Pi / getCycleDuration();
    SimTK::Vec2 p, v;
    // The plate moves under the pin; the slip on the pin is the plate's velocity.
    m_spec.path.calcMotion(t, p, v);
    m.plate.setQToFitTranslation(s, SimTK::Vec3(p[0], p[1], 0));
    m.plate.setUToFitLinearVelocity(s, SimTK::Vec3(v[0], v[1], 0));
    const PeriodicSpline* rotation = m_spec.path.rotation.get();
    m.pin.setOneQ(s, 0, rotation ? rotation->calcValue(t) : m_spec.pinRotationAmplitude * std::sin(w * t));
    m.pin.setOneU(s, 0, rotation ? rotation->calcFirstDerivative(t) : m_spec.pinRotationAmplitude * w * std::cos(w * t));
    m.carriage.setOneU(s, 0, 0);
}

void PinOnPlateRig::solveEquilibrium(SimTK::State& s) const {
    const Model& m = *m_model;
    const double F = calcLoad(s.getTime());
    // Load carried by the contact at pin height z (its face above the plate).
    const auto excess = [&](double z) {
        m.carriage.setOneQ(s, 0, z);
        m.system.realize(s, SimTK::Stage::Velocity);
        return m.contact->getContactReport(s).total.forceOnLayerInG[2] - F;
    };
    RootOptions options;
    options.absTolerance = 1e-15;  // m
    const double z = findRoot(excess, -0.99 * m_spec.pinLength, 0,
                              "pin-on-plate static equilibrium", options);
    m.carriage.setOneQ(s, 0, z);
    m.system.realize(s, SimTK::Stage::Velocity);
}

SimTK::State PinOnPlateRig::findStaticPose() {
    SimTK::State s = m_model->system.getDefaultState();
    setMotion(s);
    solveEquilibrium(s);
    return s;
}

std::vector<SimTK::State> PinOnPlateRig::simulateCycle(const SimTK::State& start, int numFrames) {
    return solveCycleFrames(start, numFrames, getCycleDuration(), [this](SimTK::State& s) {
        setMotion(s);
        solveEquilibrium(s);
    });
}

std::vector<FrameOutput> PinOnPlateRig::calcFrameOutputs(const SimTK::State& s) const {
    const Model& m = *m_model;
    const SimTK::Vec3 p = m.plate.getBodyOriginLocation(s);
    return {{"plate_x_mm", millimetresFromMetres(p[0])},
            {"plate_y_mm", millimetresFromMetres(p[1])},
            {"pin_height_mm", millimetresFromMetres(m.carriage.getOneQ(s, 0))},
            {"pin_rotation_deg", m.pin.getOneQ(s, 0) * 180 / SimTK::Pi},
            {"load_N", calcLoad(s.getTime())}};
}

}  // namespace kneewear
