#include "contact/elastic_foundation_contact.h"
#include "damage/damage_field.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>
#include <random>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>

#include "indenter/sphere_indenter.h"
#include "mesh/implant_geometry.h"
#include "mesh/layer_thickness.h"
#include "mesh/mesh_generators.h"

// Every allocation in this test binary is counted, on any thread.
namespace {
std::atomic<long> g_allocations{0};
}  // namespace
void* operator new(std::size_t n) {
    ++g_allocations;
    if (void* p = std::malloc(n ? n : 1)) return p;
    throw std::bad_alloc();
}
void* operator new(std::size_t n, std::align_val_t a) {
    ++g_allocations;
    const std::size_t align = static_cast<std::size_t>(a);
    if (void* p = std::aligned_alloc(align, (n + align - 1) / align * align)) return p;
    throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }

namespace kneewear {
namespace {

// Rigid surface on a free body A; layer on ground, or on a second free body B.
struct FreeBodiesRig {
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter{system};
    SimTK::GeneralForceSubsystem forces{system};
    SimTK::MobilizedBody::Free rigid, layerBody;
    std::unique_ptr<ElasticFoundationContact> contact;

    // The counterface: a mesh or an analytic shape, in A.
    template <class Rigid>
    FreeBodiesRig(Rigid rigidInA, SurfaceMesh layerInB, ElasticFoundationParameters p, bool layerOnFreeBody = false) {
        const SimTK::Body::Rigid body(SimTK::MassProperties(1, SimTK::Vec3(0), SimTK::UnitInertia(1)));
        rigid = SimTK::MobilizedBody::Free(matter.updGround(), body);
        if (layerOnFreeBody) layerBody = SimTK::MobilizedBody::Free(matter.updGround(), body);
        const SimTK::MobilizedBody B =
            layerOnFreeBody ? SimTK::MobilizedBody(layerBody) : SimTK::MobilizedBody(matter.updGround());
        contact = std::make_unique<ElasticFoundationContact>(forces, rigid, std::move(rigidInA), B,
                                                             std::move(layerInB), std::move(p));
        system.realizeTopology();
    }
    SimTK::State makeState(const SimTK::Transform& X_GA, const SimTK::SpatialVec& V_GA = SimTK::SpatialVec(SimTK::Vec3(0), SimTK::Vec3(0))) {
        SimTK::State s = system.getDefaultState();
        rigid.setQToFitTransform(s, X_GA);
        rigid.setUToFitVelocity(s, V_GA);
        system.realize(s, SimTK::Stage::Dynamics);
        return s;
    }
};

SurfaceMesh makeFlipped(const SurfaceMesh& m) {
    MeshBuildOptions flip;
    flip.flipNormals = true;
    return buildSurfaceMesh(m.vertices, m.triangles, m.source + " (flipped)", flip);
}

ElasticFoundationParameters makeParams(const SurfaceMesh& layer, double h,
                                       FoundationMaterial material = FoundationMaterial::linearUhmwpe()) {
    ElasticFoundationParameters p;
    p.material = material;
    p.thickness = makeUniformThickness(layer, h);
    return p;
}

// The default implant's insert: nonlinear UHMWPE, as thick as to its backing.
ElasticFoundationParameters makeImplantParams(const ImplantMeshes& implant) {
    ElasticFoundationParameters p;
    p.material = FoundationMaterial::nonlinearUhmwpe();
    p.thickness = calcThicknessToBacking(implant.insertSurface, implant.insertBacking);
    return p;
}

const double kK = calcConfinedModulus(463e6, 0.46);

// The fast path's report must equal the reference search's to the bit.
void expectSameReport(const ContactReport& cached, const ContactReport& fresh, const std::string& where) {
    ASSERT_EQ(cached.proximity.size(), fresh.proximity.size()) << where;
    for (size_t k = 0; k < fresh.proximity.size(); ++k) {
        const ElementContact &a = cached.proximity[k], &b = fresh.proximity[k];
        ASSERT_EQ(a.element, b.element) << where;
        ASSERT_EQ(a.triangle, b.triangle) << where;
        ASSERT_EQ(a.deflection, b.deflection) << where;
        ASSERT_EQ(a.pressure, b.pressure) << where;
        ASSERT_EQ(a.forceOnLayerInG, b.forceOnLayerInG) << where;
        ASSERT_EQ(a.slipVelocityInB, b.slipVelocityInB) << where;
        ASSERT_EQ(a.strainEnergy, b.strainEnergy) << where;
    }
    ASSERT_EQ(cached.total.forceOnLayerInG, fresh.total.forceOnLayerInG) << where;
    ASSERT_EQ(cached.total.momentOnLayerInG, fresh.total.momentOnLayerInG) << where;
    ASSERT_EQ(cached.total.strainEnergy, fresh.total.strainEnergy) << where;
}

}  // namespace

TEST(ElasticFoundationContact, FlatPunchGivesE1Exactly) {
    // Rigid plane (normal -z) pressed d into a uniform layer: every element
    // sees p = K d / h (E1) and the force is p times the layer area.
    const double h = 0.006, d = 5e-5;
    const SurfaceMesh layer = makeRectangleMesh(0.01, 0.01, 10, 10);
    FreeBodiesRig rig(makeFlipped(makeRectangleMesh(0.02, 0.02, 4, 4)), layer, makeParams(layer, h));
    const SimTK::State s = rig.makeState(SimTK::Transform(SimTK::Vec3(0, 0, -d)));
    const ContactReport& r = rig.contact->getContactReport(s);
    ASSERT_EQ(r.proximity.size(), 200u);
    for (const ElementContact& c : r.proximity) {
        EXPECT_NEAR(c.deflection, d, 1e-18);
        EXPECT_NEAR(c.pressure, kK * d / h, 1e-9 * kK * d / h);
    }
    EXPECT_NEAR(r.total.forceOnLayerInG[2], -kK * d / h * 1e-4, 1e-9);
    EXPECT_NEAR(r.total.contactArea, 1e-4, 1e-15);
    EXPECT_EQ(r.total.numInContact, 200);
    EXPECT_NEAR(r.total.centreOfPressureInG[0], 0, 1e-15);
    EXPECT_NEAR(r.total.meanPressure, r.total.peakPressure, 1e-6);
}

TEST(ElasticFoundationContact, DamageOffsetFollowsE2AndCommitsRefresh) {
    const double h = 0.006, d = 5e-5;
    const SurfaceMesh layer = makeRectangleMesh(0.01, 0.01, 5, 5);
    auto damage = std::make_shared<DamageField>(layer.getNumElements());
    ElasticFoundationParameters p = makeParams(layer, h);
    p.damage = damage;
    FreeBodiesRig rig(makeFlipped(makeRectangleMesh(0.02, 0.02, 2, 2)), layer, p);
    const SimTK::State s = rig.makeState(SimTK::Transform(SimTK::Vec3(0, 0, -d)));
    EXPECT_NEAR(rig.contact->getContactReport(s).proximity[7].pressure, kK * d / h, 1e-3);

    // Offsets from 0 to 1.5 d: E2 per element; none where delta >= d.
    DamageState next(layer.getNumElements());
    for (int e = 0; e < layer.getNumElements(); ++e) {
        next.wearDepth[e] = 1e-6 * e;
        next.creepDepth[e] = 0.5e-6 * e;
    }
    damage->commit(next);
    const ContactReport& r = rig.contact->getContactReport(s);  // same state: refreshed by revision
    EXPECT_EQ(r.damageRevision, damage->getRevision());
    int zero = 0;
    for (const ElementContact& c : r.proximity) {
        const double delta = 1.5e-6 * c.element;
        const double expected = delta >= d ? 0 : kK * (d - delta) / (h - delta);
        EXPECT_NEAR(c.pressure, expected, 1e-9 * kK * d / h) << c.element;
        zero += c.pressure == 0;
    }
    EXPECT_EQ(r.total.numInContact, 34);  // delta_e < d for e <= 33
    EXPECT_EQ(zero, static_cast<int>(r.proximity.size()) - 34);
}

TEST(ElasticFoundationContact, AWornElementIsListedWithinReachOfItsWornSurface) {
    // A rigid plane d = 50 um into the unworn surface, element e worn by
    // delta_e = 1.5 e um, reach 12 um: a ray ends reach past its worn
    // surface, so e is listed iff d - delta_e > -reach (e <= 41), in contact
    // iff delta_e < d (e <= 33); the uncached search agrees to the bit.
    const double h = 0.006, d = 5e-5, reach = 1.2e-5;
    const SurfaceMesh layer = makeRectangleMesh(0.01, 0.01, 5, 5);
    auto damage = std::make_shared<DamageField>(layer.getNumElements());
    DamageState worn(layer.getNumElements());
    for (int e = 0; e < layer.getNumElements(); ++e) worn.wearDepth[e] = 1.5e-6 * e;
    damage->commit(worn);
    ElasticFoundationParameters p = makeParams(layer, h);
    p.damage = damage;
    p.reach = reach;
    FreeBodiesRig rig(makeFlipped(makeRectangleMesh(0.02, 0.02, 2, 2)), layer, p);
    const SimTK::State s = rig.makeState(SimTK::Transform(SimTK::Vec3(0, 0, -d)));
    const ContactReport& r = rig.contact->getContactReport(s);
    ASSERT_EQ(r.proximity.size(), 42u);
    for (int e = 0; e < 42; ++e) {
        const ElementContact& c = r.proximity[e];
        EXPECT_EQ(c.element, e);
        EXPECT_NEAR(c.deflection, d, 1e-18);
        EXPECT_EQ(c.isInContact(), e <= 33) << e;
    }
    EXPECT_EQ(r.total.numInContact, 34);
    expectSameReport(r, rig.contact->calcContactReportUncached(s), "worn plate");
}

TEST(ElasticFoundationContact, CandidatesGatheredBeforeTheDamageChangedAreGatheredAfresh) {
    // Worn segments are shorter: lists gathered on a worn insert lack the
    // triangles an unworn one's rays reach. At one pose, through a wear of
    // 0.1 mm and back to none, every report equals the uncached search and
    // each change of the damage gathers afresh.
    const ImplantMeshes implant = makeCruciateRetainingImplant(CruciateRetainingImplantSpec{});
    const double H = CruciateRetainingImplantSpec{}.calcFlexionAxisHeight();
    auto damage = std::make_shared<DamageField>(implant.insertSurface.getNumElements());
    ElasticFoundationParameters p = makeImplantParams(implant);
    p.numThreads = 1;
    p.damage = damage;
    FreeBodiesRig rig(implant.femoral, implant.insertSurface, p);
    SimTK::State s = rig.system.getDefaultState();
    rig.rigid.setQToFitTransform(s, SimTK::Transform(SimTK::Rotation(-0.2, SimTK::YAxis),
                                                     SimTK::Vec3(0, 0, H - 1.5e-4)));
    rig.system.realize(s, SimTK::Stage::Velocity);
    DamageState state(implant.insertSurface.getNumElements());
    int inContact = -1;
    for (double depth : {0.0, 1e-4, 0.0}) {
        std::fill(state.wearDepth.begin(), state.wearDepth.end(), depth);
        damage->commit(state);
        const long before = rig.contact->getNumSubtreeSearches();
        const ContactReport& cached = rig.contact->getContactReport(s);
        EXPECT_GT(rig.contact->getNumSubtreeSearches(), before) << depth;
        expectSameReport(cached, rig.contact->calcContactReportUncached(s), "wear " + std::to_string(depth));
        if (depth > 0) {
            EXPECT_LT(cached.total.numInContact, inContact);
        }
        inContact = cached.total.numInContact;
        EXPECT_GT(inContact, 20) << depth;
    }
}

TEST(ElasticFoundationContact, SphereMatchesClosedFormUnderRefinement) {
    // Elastic foundation under a rigid sphere, springs along the layer normal:
    // F = (K/h) pi delta^2 (R - delta/3) (integral of E1 over the cap).
    const double delta = 2e-4;
    double previous = 1;
    const struct {
        int cells;
        double tolerance;
    } levels[] = {{15, 0.10}, {30, 0.03}, {60, 0.01}, {120, 0.005}};
    for (const auto& level : levels) {
        SphereIndenterSpec spec;
        spec.layerCells = level.cells;
        spec.sphereLevels = 7;
        const SphereIndenter rig(spec);
        const double F = -rig.getContact().getContactReport(rig.makeState(delta)).total.forceOnLayerInG[2];
        const double exact = calcSphereOnLayerForce(kK, spec.layerThickness, spec.sphereRadius, delta);
        const double error = std::abs(F / exact - 1);
        EXPECT_LT(error, level.tolerance) << level.cells << " cells: " << F << " N vs " << exact;
        EXPECT_LT(error, previous) << level.cells;
        previous = error;
    }
}

TEST(ElasticFoundationContact, NonlinearSphereMatchesQuadrature) {
    // Nonlinear law: F = integral_0^a p(d(r)/h) 2 pi r dr, d(r) = delta - R + sqrt(R^2 - r^2).
    SphereIndenterSpec spec;
    spec.layerCells = 120;
    spec.sphereLevels = 7;
    spec.material = FoundationMaterial::nonlinearUhmwpe();
    const double delta = 3e-4, R = spec.sphereRadius, h = spec.layerThickness;
    const SphereIndenter rig(spec);
    const double F = -rig.getContact().getContactReport(rig.makeState(delta)).total.forceOnLayerInG[2];
    const double a = std::sqrt(delta * (2 * R - delta));
    const int n = 20000;
    double exact = 0;
    for (int i = 0; i < n; ++i) {
        const double r = a * (i + 0.5) / n;
        exact += calcPressureFromLayerStrain(spec.material, (delta - R + std::sqrt(R * R - r * r)) / h) *
                 2 * SimTK::Pi * r * a / n;
    }
    EXPECT_NEAR(F / exact, 1, 0.005);
}

TEST(ElasticFoundationContact, ElementForcesSumToEqualAndOppositeBodyForces) {
    // Layer on a free body at a general pose; sphere tilted and offset into it.
    const SurfaceMesh layer = makeRectangleMesh(0.03, 0.03, 40, 40);
    FreeBodiesRig rig(makeIcosphereMesh(0.02, 5), layer, makeParams(layer, 0.006), true);
    SimTK::State s = rig.system.getDefaultState();
    const SimTK::Transform X_GB(SimTK::Rotation(0.3, SimTK::UnitVec3(1, 2, 3)), SimTK::Vec3(0.1, -0.2, 0.3));
    rig.layerBody.setQToFitTransform(s, X_GB);
    rig.rigid.setQToFitTransform(s, X_GB * SimTK::Transform(SimTK::Rotation(0.7, SimTK::ZAxis),
                                                           SimTK::Vec3(0.003, -0.002, 0.02 - 2e-4)));
    rig.system.realize(s, SimTK::Stage::Dynamics);
    const ContactReport& r = rig.contact->getContactReport(s);
    ASSERT_GT(r.total.numInContact, 50);
    SimTK::Vec3 F(0), M(0);
    for (const ElementContact& c : r.proximity) {
        F += c.forceOnLayerInG;
        M += SimTK::cross(c.contactPointInG, c.forceOnLayerInG);
    }
    const auto& bodyForces = rig.system.getRigidBodyForces(s, SimTK::Stage::Dynamics);
    const SimTK::SpatialVec& onB = bodyForces[rig.layerBody.getMobilizedBodyIndex()];
    const SimTK::SpatialVec& onA = bodyForces[rig.rigid.getMobilizedBodyIndex()];
    const double scale = F.norm();
    EXPECT_GT(scale, 100);
    EXPECT_NEAR((onB[1] - F).norm(), 0, 1e-12 * scale);
    EXPECT_NEAR((onA[1] + F).norm(), 0, 1e-12 * scale);
    // Moments about the ground origin: Simbody reports them about body origins.
    const SimTK::Vec3 M_B = onB[0] + SimTK::cross(rig.layerBody.getBodyOriginLocation(s), onB[1]);
    const SimTK::Vec3 M_A = onA[0] + SimTK::cross(rig.rigid.getBodyOriginLocation(s), onA[1]);
    EXPECT_NEAR((M_B - M).norm(), 0, 1e-12 * scale);
    EXPECT_NEAR((M_A + M_B).norm(), 0, 1e-12 * scale);
}

TEST(ElasticFoundationContact, ForceIsMinusGradientOfStrainEnergy) {
    // Conservative: F_z = -dE/dz, central difference on the sphere height.
    for (const FoundationMaterial& m : {FoundationMaterial::linearUhmwpe(), FoundationMaterial::nonlinearUhmwpe()}) {
        SphereIndenterSpec spec;
        spec.material = m;
        const SphereIndenter rig(spec);
        const double delta = 2e-4, dz = 1e-9;
        const double F = -rig.getContact().getContactReport(rig.makeState(delta)).total.forceOnLayerInG[2];
        const double Eplus = rig.getSystem().calcPotentialEnergy(rig.makeState(delta + dz));
        const double Eminus = rig.getSystem().calcPotentialEnergy(rig.makeState(delta - dz));
        EXPECT_NEAR((Eplus - Eminus) / (2 * dz) / F, 1, 1e-5);
    }
}

// The stiffness against central differences of the wrench on B (about G's
// origin, in G) under small rigid motions of A: rotations theta about G's
// origin, translations eps. Compared in units of a length L (rotations times
// L, moments over L). The wrench is only piecewise smooth (an element enters
// contact, a ray crosses a rigid edge), so each column's step is the largest
// of 1e-8, 1e-9, 1e-10 m of motion at L that keeps every element in contact
// on the same rigid triangle; returns the largest column error over the
// scaled ||K||_F (1 if a column found no such step).
double calcStiffnessError(FreeBodiesRig& rig, const SimTK::Transform& X_GB, const SimTK::Transform& X_GA,
                          double L) {
    SimTK::State s = rig.system.getDefaultState();
    if (rig.layerBody.isInSubsystem()) rig.layerBody.setQToFitTransform(s, X_GB);
    // The wrench at motion xi, and the elements in contact with their triangles.
    auto evaluate = [&](const SimTK::Vec6& xi, std::vector<std::pair<int, int>>* active = nullptr) {
        const SimTK::Vec3 theta(xi[0], xi[1], xi[2]), eps(xi[3], xi[4], xi[5]);
        const SimTK::Rotation R = theta.norm() > 0 ? SimTK::Rotation(theta.norm(), SimTK::UnitVec3(theta))
                                                   : SimTK::Rotation();
        rig.rigid.setQToFitTransform(s, SimTK::Transform(R * X_GA.R(), R * X_GA.p() + eps));
        rig.system.realize(s, SimTK::Stage::Velocity);
        const ContactReport& r = rig.contact->getContactReport(s);
        if (active) {
            active->clear();
            for (const ElementContact& c : r.proximity)
                if (c.isInContact()) active->emplace_back(c.element, c.triangle);
        }
        const ContactSummary& total = r.total;
        return SimTK::Vec6(total.momentOnLayerInG[0], total.momentOnLayerInG[1], total.momentOnLayerInG[2],
                           total.forceOnLayerInG[0], total.forceOnLayerInG[1], total.forceOnLayerInG[2]);
    };
    std::vector<std::pair<int, int>> active0, plus, minus;
    evaluate(SimTK::Vec6(0), &active0);
    EXPECT_GT(active0.size(), 50u);
    const SimTK::Mat66 K = rig.contact->calcStiffnessInG(s);
    auto unit = [&](int i, int j) { return (i < 3 ? 1 / L : 1.0) * (j < 3 ? 1 / L : 1.0); };
    double norm = 0;
    for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 6; ++j) norm += SimTK::square(K(i, j) * unit(i, j));
    norm = std::sqrt(norm);
    double worst = 0;
    for (int j = 0; j < 6; ++j) {
        double error = 1;
        for (const double h : {1e-8, 1e-9, 1e-10}) {
            SimTK::Vec6 xi(0);
            xi[j] = j < 3 ? h / L : h;
            const SimTK::Vec6 column = (evaluate(xi, &plus) - evaluate(-xi, &minus)) / (2 * xi[j]);
            if (plus != active0 || minus != active0) continue;
            error = 0;
            for (int i = 0; i < 6; ++i) error += SimTK::square((column[i] - K(i, j)) * unit(i, j));
            error = std::sqrt(error) / norm;
            break;
        }
        worst = std::max(worst, error);
    }
    return worst;
}

TEST(ElasticFoundationContact, StiffnessMatchesCentralDifferencesOnSphereAndCylinder) {
    // Layer on a free body at a general pose; every law, worn and unworn.
    const SimTK::Transform X_GB(SimTK::Rotation(0.3, SimTK::UnitVec3(1, 2, 3)), SimTK::Vec3(0.1, -0.2, 0.3));
    const SurfaceMesh plate = makeRectangleMesh(0.04, 0.04, 60, 60);
    for (const FoundationMaterial& material : {FoundationMaterial::linearUhmwpe(), FoundationMaterial::nonlinearUhmwpe()})
        for (const bool worn : {false, true}) {
            ElasticFoundationParameters p = makeParams(plate, 0.006, material);
            if (worn) {  // depths up to 0.1 mm in a ramp: some elements lose contact
                auto damage = std::make_shared<DamageField>(plate.getNumElements());
                DamageState next(plate.getNumElements());
                for (int e = 0; e < plate.getNumElements(); ++e) next.wearDepth[e] = 1e-4 * e / plate.getNumElements();
                damage->commit(next);
                p.damage = damage;
            }
            FreeBodiesRig sphere(makeIcosphereMesh(0.02, 5), plate, p, true);
            const SimTK::Transform X_BA(SimTK::Rotation(0.7, SimTK::UnitVec3(0.2, -0.1, 1)),
                                        SimTK::Vec3(0.003, -0.002, 0.02 - 3e-4));
            EXPECT_LT(calcStiffnessError(sphere, X_GB, X_GB * X_BA, 0.02), 1e-5) << worn;
            // A cylinder lying across the plate, axis along B's y, at an angle.
            FreeBodiesRig cylinder(makeCylinderMesh(0.03, 0.03, 720, 30), plate, p, true);
            const SimTK::Transform X_BC(SimTK::Rotation(0.1, SimTK::ZAxis) * SimTK::Rotation(0.2, SimTK::YAxis),
                                        SimTK::Vec3(0.001, 0.002, 0.03 - 2e-4));
            EXPECT_LT(calcStiffnessError(cylinder, X_GB, X_GB * X_BC, 0.03), 1e-5) << worn;
        }
}

TEST(ElasticFoundationContact, StiffnessMatchesCentralDifferencesOnAnalyticShapes) {
    // The same formula, with the shape's exact normal at the entry point: a
    // curved surface only adds terms of second order in the motion.
    const SimTK::Transform X_GB(SimTK::Rotation(0.3, SimTK::UnitVec3(1, 2, 3)), SimTK::Vec3(0.1, -0.2, 0.3));
    const SurfaceMesh plate = makeRectangleMesh(0.04, 0.04, 60, 60);
    const ElasticFoundationParameters p = makeParams(plate, 0.006, FoundationMaterial::nonlinearUhmwpe());
    FreeBodiesRig sphere(RigidShape::makeSphere(SimTK::Vec3(0), 0.02), plate, p, true);
    const SimTK::Transform X_BA(SimTK::Rotation(0.7, SimTK::UnitVec3(0.2, -0.1, 1)), SimTK::Vec3(0.003, -0.002, 0.02 - 3e-4));
    EXPECT_LT(calcStiffnessError(sphere, X_GB, X_GB * X_BA, 0.02), 1e-5);
    FreeBodiesRig cylinder(RigidShape::makeCylinder(SimTK::Vec3(0), SimTK::UnitVec3(0, 1, 0), 0.03), plate, p, true);
    const SimTK::Transform X_BC(SimTK::Rotation(0.1, SimTK::ZAxis) * SimTK::Rotation(0.2, SimTK::YAxis),
                                SimTK::Vec3(0.001, 0.002, 0.03 - 2e-4));
    EXPECT_LT(calcStiffnessError(cylinder, X_GB, X_GB * X_BC, 0.03), 1e-5);
}

TEST(ElasticFoundationContact, AnAnalyticSphereGivesTheClosedFormAndMeshedSpheresConvergeToIt) {
    // F = (K/h) pi delta^2 (R - delta/3) on a 60 mm plate of 0.25 mm cells:
    // the shape leaves only the layer's cells; icospheres of 20 4^L facets
    // approach the shape's force as L grows.
    const double R = 0.02, h = 0.006, delta = 2e-4;
    const SurfaceMesh plate = makeRectangleMesh(0.02, 0.02, 80, 80);
    const ElasticFoundationParameters p = makeParams(plate, h);
    const SimTK::Transform X_GA(SimTK::Vec3(0, 0, R - delta));
    FreeBodiesRig shape(RigidShape::makeSphere(SimTK::Vec3(0), R), plate, p);
    const double F = -shape.contact->getContactReport(shape.makeState(X_GA)).total.forceOnLayerInG[2];
    EXPECT_NEAR(F / calcSphereOnLayerForce(kK, h, R, delta), 1, 0.005);
    EXPECT_EQ(shape.contact->getRigidShape()->kind, RigidShape::Kind::Sphere);
    double previous = SimTK::Infinity;
    for (const int levels : {4, 5, 6, 7}) {
        FreeBodiesRig mesh(makeIcosphereMesh(R, levels), plate, p);
        const double error = std::abs(-mesh.contact->getContactReport(mesh.makeState(X_GA)).total.forceOnLayerInG[2] / F - 1);
        EXPECT_LT(error, previous) << levels;
        previous = error;
    }
    EXPECT_LT(previous, 0.01);
}

TEST(ElasticFoundationContact, AnAnalyticCylinderOnAPlateGivesItsClosedForm) {
    // Across a plate W wide, springs along its normal: F = W (K/h) 2 [(delta - R) a + (a sqrt(R^2 - a^2) + R^2 asin(a/R)) / 2],
    // a^2 = 2 R delta - delta^2 (the integral of E1 over the cylinder's cap).
    const double R = 0.03, h = 0.006, delta = 1e-4, W = 0.02;
    const SurfaceMesh plate = makeRectangleMesh(0.02, W, 200, 20);
    FreeBodiesRig cylinder(RigidShape::makeCylinder(SimTK::Vec3(0), SimTK::UnitVec3(0, 1, 0), R), plate, makeParams(plate, h));
    const double F = -cylinder.contact->getContactReport(cylinder.makeState(SimTK::Transform(SimTK::Vec3(0, 0, R - delta))))
                          .total.forceOnLayerInG[2];
    const double a = std::sqrt(2 * R * delta - delta * delta);
    const double exact = W * kK / h * 2 * ((delta - R) * a + (a * std::sqrt(R * R - a * a) + R * R * std::asin(a / R)) / 2);
    EXPECT_NEAR(F / exact, 1, 0.005);
}

TEST(ElasticFoundationContact, AnAnalyticHeadInASphericalLinerMatchesQuadrature) {
    // A hip: a liner (the inside of a hemisphere of radius Rc, normals to its
    // centre, h thick) and a head of radius Rh = Rc - c moved e towards the
    // pole. The ray from the liner point at angle theta from the pole meets
    // the head at s = e cos(theta) + sqrt(Rh^2 - e^2 sin^2(theta)) from the
    // centre: d = s - Rc, F_z = -2 pi Rc^2 integral p(d / h) cos sin dtheta
    // (linear p = K d / h), by the midpoint rule on 20,000 intervals. The
    // liner's facets sag inside the sphere (their centroids, where the rays
    // start, lie at a mean radius Rf < Rc: 0.7 um at 0.24 mm facets, a few
    // per cent of d), so d takes Rf.
    const double Rc = 0.014, c = 0.1e-3, e = 0.13e-3, h = 0.006;
    const SurfaceMesh sphere = makeIcosphereMesh(Rc, 6);
    std::vector<std::array<int, 3>> lower;
    for (int t = 0; t < sphere.getNumElements(); ++t)
        if (sphere.centroids[t][2] < 0) lower.push_back(sphere.triangles[t]);
    MeshBuildOptions inward;
    inward.flipNormals = true;
    const SurfaceMesh liner = buildSurfaceMesh(sphere.vertices, lower, "liner", inward);
    double Rf = 0;
    for (const SimTK::Vec3& x : liner.centroids) Rf += x.norm() / liner.getNumElements();
    FreeBodiesRig hip(RigidShape::makeSphere(SimTK::Vec3(0), Rc - c), liner, makeParams(liner, h));
    const double F = hip.contact->getContactReport(hip.makeState(SimTK::Transform(SimTK::Vec3(0, 0, -e)))).total.forceOnLayerInG[2];
    const int n = 20000;
    double exact = 0;
    for (int i = 0; i < n; ++i) {
        const double theta = (i + 0.5) * SimTK::Pi / 2 / n;
        const double d = e * std::cos(theta) + std::sqrt(SimTK::square(Rc - c) - SimTK::square(e * std::sin(theta))) - Rf;
        if (d > 0) exact -= 2 * SimTK::Pi * Rc * Rc * kK * d / h * std::cos(theta) * std::sin(theta) * SimTK::Pi / 2 / n;
    }
    EXPECT_NEAR(F / exact, 1, 1e-3) << F << " N against " << exact << " N";  // measured: 5e-5
}

TEST(ElasticFoundationContact, StiffnessMatchesCentralDifferencesOnTheImplant) {
    // The default implant's femur on its insert (thickness to the backing) at
    // 30 deg of flexion with some AP, ML and IE offset; unworn, then worn by
    // a quarter of each element's deflection.
    const ImplantMeshes implant = makeCruciateRetainingImplant(CruciateRetainingImplantSpec{});
    const double H = CruciateRetainingImplantSpec{}.calcFlexionAxisHeight();
    ElasticFoundationParameters p = makeImplantParams(implant);
    auto damage = std::make_shared<DamageField>(implant.insertSurface.getNumElements());
    p.damage = damage;
    FreeBodiesRig rig(implant.femoral, implant.insertSurface, p, true);
    const SimTK::Transform X_GB(SimTK::Rotation(-0.2, SimTK::ZAxis), SimTK::Vec3(0.01, 0.02, -0.03));
    const SimTK::Transform X_BA(SimTK::Rotation(0.05, SimTK::ZAxis) * SimTK::Rotation(-0.52, SimTK::YAxis),
                                SimTK::Vec3(0.002, 0.001, H - 1.5e-4));
    EXPECT_LT(calcStiffnessError(rig, X_GB, X_GB * X_BA, 0.03), 1e-5);

    SimTK::State s = rig.system.getDefaultState();
    rig.layerBody.setQToFitTransform(s, X_GB);
    rig.rigid.setQToFitTransform(s, X_GB * X_BA);
    rig.system.realize(s, SimTK::Stage::Velocity);
    DamageState worn(implant.insertSurface.getNumElements());
    for (const ElementContact& c : rig.contact->getContactReport(s).proximity)
        worn.wearDepth[c.element] = std::max(0.0, 0.25 * c.deflection);
    damage->commit(worn);
    EXPECT_LT(calcStiffnessError(rig, X_GB, X_GB * X_BA, 0.03), 1e-5);
}

TEST(ElasticFoundationContact, SpinningCylinderSlipsAtOmegaR) {
    // Cylinder of radius R spinning at omega about its own axis (y) over a
    // plate: the rigid surface slides over every contact point at omega R
    // (to within the facets: 2 (1 - cos(pi / 3600)) < 1e-6).
    const double R = 0.04, omega = 2 * SimTK::Pi, d = 1e-4;
    const SurfaceMesh plate = makeRectangleMesh(0.04, 0.02, 400, 1);
    FreeBodiesRig rig(makeCylinderMesh(R, 0.03, 3600, 1), plate, makeParams(plate, 0.01));
    const SimTK::State s = rig.makeState(SimTK::Transform(SimTK::Vec3(0, 0, R - d)),
                                         SimTK::SpatialVec(SimTK::Vec3(0, omega, 0), SimTK::Vec3(0)));
    const ContactReport& r = rig.contact->getContactReport(s);
    ASSERT_GT(r.total.numInContact, 20);
    for (const ElementContact& c : r.proximity) {
        if (!c.isInContact()) continue;
        EXPECT_NEAR(c.slipVelocityInB.norm() / (omega * R), 1, 1e-6);
        EXPECT_LT(c.slipVelocityInB[0], 0);  // spinning +y: the bottom moves towards -x
        EXPECT_LT(std::abs(c.slipVelocityInB[1]), 1e-9);  // no motion along the axis
    }
}

TEST(ElasticFoundationContact, CachedSearchOnAnyThreadsEqualsUncachedSearch) {
    // The broad phase, warm starts and threads must not change a single bit.
    const SurfaceMesh layer = makeRectangleMesh(0.03, 0.03, 50, 50);
    for (int threads : {1, 2, 3}) {
        ElasticFoundationParameters p = makeParams(layer, 0.006, FoundationMaterial::nonlinearUhmwpe());
        p.numThreads = threads;
        FreeBodiesRig rig(makeIcosphereMesh(0.02, 5), layer, p);
        std::mt19937 rng(3);
        std::uniform_real_distribution<double> u(-1, 1);
        SimTK::State s = rig.system.getDefaultState();
        int compared = 0;
        for (int i = 0; i < 40; ++i) {
            // A small random walk, so warm-start hints are mostly, not always, right.
            const SimTK::Transform X(SimTK::Rotation(0.05 * u(rng), SimTK::UnitVec3(u(rng), u(rng), 1)),
                                     SimTK::Vec3(0.004 * u(rng), 0.004 * u(rng), 0.02 - 3e-4 * (1 + u(rng))));
            rig.rigid.setQToFitTransform(s, X);
            rig.rigid.setUToFitVelocity(s, SimTK::SpatialVec(SimTK::Vec3(u(rng), u(rng), u(rng)),
                                                              SimTK::Vec3(u(rng), u(rng), u(rng))));
            rig.system.realize(s, SimTK::Stage::Dynamics);
            const ContactReport& cached = rig.contact->getContactReport(s);
            expectSameReport(cached, rig.contact->calcContactReportUncached(s), std::to_string(threads) + " threads");
            compared += cached.total.numInContact;
        }
        // About 200 elements in contact per state: enough that the search
        // runs on the threads (64 elements in reach or more).
        EXPECT_GT(compared, 40 * 150);
    }
}

TEST(ElasticFoundationContact, ReusedCandidatesEqualTheUncachedSearchOnTheImplant) {
    // The femur rolls over the insert as a solver moves it: flexion steps of
    // 0.3 deg (about 0.15 mm at the condyles, more than the candidates'
    // 0.05 mm margin), each followed by Newton-sized nudges of 1 to 40 um and
    // 0.01 to 0.5 mrad, some within the margin, some beyond it. On the
    // unworn insert (one thread and two) and on one worn by 0 to 0.1 mm, a
    // different depth on neighbouring elements (the rays end past it).
    const ImplantMeshes implant = makeCruciateRetainingImplant(CruciateRetainingImplantSpec{});
    const double H = CruciateRetainingImplantSpec{}.calcFlexionAxisHeight();
    for (const auto& [threads, worn] : {std::pair{1, false}, std::pair{2, false}, std::pair{1, true}}) {
        ElasticFoundationParameters p = makeImplantParams(implant);
        p.numThreads = threads;
        if (worn) {
            DamageState worn(implant.insertSurface.getNumElements());
            for (int e = 0; e < worn.getNumElements(); ++e) worn.wearDepth[e] = 5e-5 * (e % 3);
            auto damage = std::make_shared<DamageField>(worn.getNumElements());
            damage->commit(worn);
            p.damage = damage;
        }
        FreeBodiesRig rig(implant.femoral, implant.insertSurface, p);
        std::mt19937 rng(5);
        std::uniform_real_distribution<double> u(-1, 1);
        SimTK::State s = rig.system.getDefaultState();
        int inContact = 0;
        for (int frame = 0; frame < 12; ++frame) {
            const double flexion = 0.2 + 0.3 * SimTK::Pi / 180 * frame;
            for (int nudge = 0; nudge < 6; ++nudge) {
                const double size = nudge == 0 ? 0 : std::pow(40.0, nudge / 5.0) * 1e-6;  // 1 .. 40 um
                const SimTK::Rotation R(SimTK::BodyRotationSequence, -flexion, SimTK::YAxis,
                                        12.5 * size * u(rng), SimTK::XAxis, 12.5 * size * u(rng), SimTK::ZAxis);
                const SimTK::Vec3 p_BA(size * u(rng), size * u(rng), H - 1.5e-4 + size * u(rng));
                rig.rigid.setQToFitTransform(s, SimTK::Transform(R, p_BA));
                rig.system.realize(s, SimTK::Stage::Velocity);
                const ContactReport& cached = rig.contact->getContactReport(s);
                expectSameReport(cached, rig.contact->calcContactReportUncached(s),
                                 "frame " + std::to_string(frame) + ", nudge " + std::to_string(nudge));
                inContact += cached.total.numInContact;
            }
        }
        EXPECT_GT(inContact, 12 * 6 * (worn ? 50 : 100));
        // Both paths ran, and most subtrees were reused.
        EXPECT_GT(rig.contact->getNumSubtreeSearches(), 12);
        EXPECT_GT(rig.contact->getNumSubtreeReuses(), rig.contact->getNumSubtreeSearches());
    }
}

TEST(ElasticFoundationContact, AStepBackFindsTheListsBeforeValid) {
    // A line search that halves a failed step back towards its start: the
    // start's lists (kept beside the failed trial's) serve again without a
    // search afresh, and so do the trial's after it; a pose away from both
    // searches afresh. Every report equals the uncached search.
    const ImplantMeshes implant = makeCruciateRetainingImplant(CruciateRetainingImplantSpec{});
    const double H = CruciateRetainingImplantSpec{}.calcFlexionAxisHeight();
    ElasticFoundationParameters p = makeImplantParams(implant);
    p.numThreads = 1;
    FreeBodiesRig rig(implant.femoral, implant.insertSurface, p);
    SimTK::State s = rig.system.getDefaultState();
    auto searchAt = [&](double ml, const std::string& what) {  // ml: m along the insert's x
        rig.rigid.setQToFitTransform(s, SimTK::Transform(SimTK::Rotation(-0.2, SimTK::YAxis),
                                                         SimTK::Vec3(ml, 0, H - 1.5e-4)));
        rig.system.realize(s, SimTK::Stage::Velocity);
        const long before = rig.contact->getNumSubtreeSearches();
        const ContactReport& cached = rig.contact->getContactReport(s);
        expectSameReport(cached, rig.contact->calcContactReportUncached(s), what);
        EXPECT_GT(cached.total.numInContact, 100) << what;
        return rig.contact->getNumSubtreeSearches() - before;
    };
    EXPECT_GT(searchAt(0, "start"), 0);
    EXPECT_GT(searchAt(3e-4, "the failed trial, 0.3 mm on"), 0);
    EXPECT_EQ(searchAt(1e-5, "back to 10 um from the start"), 0);
    EXPECT_EQ(searchAt(3.1e-4, "10 um from the trial"), 0);
    EXPECT_GT(searchAt(1.5e-4, "halfway, 0.15 mm from both"), 0);
}

TEST(ElasticFoundationContact, CopiesOfAStateShareCandidatesAndSearchConcurrently) {
    // Copies share their candidate lists until one gathers afresh. Two
    // copies of a state that has gathered walk apart on two threads at once,
    // each within and beyond the margin, while the original re-evaluates:
    // every report equals the uncached search (under TSan: without a race).
    // The copies are copies of copies (the initializer list's): there
    // Simbody calls the first report realized after q has changed, and the
    // element must notice by itself.
    const SurfaceMesh layer = makeRectangleMesh(0.03, 0.03, 50, 50);
    ElasticFoundationParameters p = makeParams(layer, 0.006, FoundationMaterial::nonlinearUhmwpe());
    p.numThreads = 1;
    FreeBodiesRig rig(makeIcosphereMesh(0.02, 5), layer, p);
    auto pose = [](double x, double z) { return SimTK::Transform(SimTK::Vec3(x, 0, 0.02 - 3e-4 - z)); };
    SimTK::State s = rig.makeState(pose(0, 0));
    rig.contact->getContactReport(s);
    std::vector<SimTK::State> copies{s, s};
    std::atomic<int> mismatches{0};
    auto walk = [&](int which) {
        SimTK::State& c = copies[which];
        for (int i = 1; i <= 30; ++i) {
            const double sign = which == 0 ? 1 : -1;
            rig.rigid.setQToFitTransform(c, pose(sign * 2e-5 * i, 1e-6 * (i % 3)));
            rig.system.realize(c, SimTK::Stage::Velocity);
            const ContactReport& cached = rig.contact->getContactReport(c);
            const ContactReport fresh = rig.contact->calcContactReportUncached(c);
            if (cached.proximity.size() != fresh.proximity.size() ||
                cached.total.forceOnLayerInG != fresh.total.forceOnLayerInG)
                ++mismatches;
        }
    };
    std::thread first(walk, 0), second(walk, 1);
    first.join();
    second.join();
    EXPECT_EQ(mismatches, 0);
    rig.rigid.setQToFitTransform(s, pose(1e-6, 0));
    rig.system.realize(s, SimTK::Stage::Velocity);
    expectSameReport(rig.contact->getContactReport(s), rig.contact->calcContactReportUncached(s), "original");
    EXPECT_GT(rig.contact->getContactReport(s).total.numInContact, 100);
}

TEST(ElasticFoundationContact, AWarmEvaluationAllocatesNothing) {
    // Once its buffers have grown to the contact, an evaluation (search,
    // per-element physics on the threads, sums per region) allocates nothing.
    const SurfaceMesh layer = makeRectangleMesh(0.03, 0.03, 50, 50);
    for (int threads : {1, 2}) {
        ElasticFoundationParameters p = makeParams(layer, 0.006, FoundationMaterial::nonlinearUhmwpe());
        p.numThreads = threads;
        p.regions = ContactRegions::splitByPlane(layer, SimTK::Vec3(0), SimTK::UnitVec3(1, 0, 0), "medial", "lateral");
        p.damage = std::make_shared<DamageField>(layer.getNumElements());
        FreeBodiesRig rig(makeIcosphereMesh(0.02, 5), layer, p);
        SimTK::State s = rig.system.getDefaultState();
        auto moveTo = [&](int i) {  // two poses 1 nm apart
            rig.rigid.setQToFitTransform(s, SimTK::Transform(SimTK::Vec3(0.001, 0, 0.02 - 4e-4 - 1e-9 * (i % 2))));
            rig.system.realize(s, SimTK::Stage::Velocity);
        };
        for (int i = 0; i < 4; ++i) {
            moveTo(i);
            rig.contact->getContactReport(s);
        }
        moveTo(5);
        const long before = g_allocations;
        const ContactReport& r = rig.contact->getContactReport(s);
        EXPECT_EQ(g_allocations - before, 0) << threads << " threads";
        EXPECT_GT(r.total.numInContact, 200);  // large enough for the threads
        EXPECT_GT(r.regions[0].numInContact, 0);
        EXPECT_GT(r.regions[1].numInContact, 0);
    }
}

TEST(ElasticFoundationContact, DampingAndFriction) {
    // Punch approaching at v_n and sliding at v_t over a uniform layer:
    // p = K d/h (1 + c v_n), friction per element mu p A tanh(|v_t|/v_s) along v_t.
    const double h = 0.006, d = 5e-5, c = 2.0, mu = 0.1, vs = 1e-3;
    const SurfaceMesh layer = makeRectangleMesh(0.01, 0.01, 4, 4);
    ElasticFoundationParameters p = makeParams(layer, h);
    p.dampingCoefficient = c;
    p.frictionCoefficient = mu;
    p.frictionTransitionSpeed = vs;
    FreeBodiesRig rig(makeFlipped(makeRectangleMesh(0.02, 0.02, 2, 2)), layer, p);
    const SimTK::Vec3 v(0.002, 0, -0.05);
    const SimTK::State s = rig.makeState(SimTK::Transform(SimTK::Vec3(0, 0, -d)),
                                         SimTK::SpatialVec(SimTK::Vec3(0), v));
    const ContactReport& r = rig.contact->getContactReport(s);
    const double pExpected = kK * d / h * (1 + c * 0.05);
    const double N = pExpected * 1e-4;
    EXPECT_NEAR(r.total.forceOnLayerInG[2], -N, 1e-9 * N);
    EXPECT_NEAR(r.total.forceOnLayerInG[0], mu * N * std::tanh(0.002 / vs), 1e-9 * N);
    EXPECT_NEAR(r.total.forceOnLayerInG[1], 0, 1e-9 * N);
    EXPECT_NEAR(r.proximity[0].slipVelocityInB[0], 0.002, 1e-15);
}

TEST(ElasticFoundationContact, RegionsSplitTheTotals) {
    const double h = 0.006, d = 5e-5;
    const SurfaceMesh layer = makeRectangleMesh(0.02, 0.01, 20, 10);
    ElasticFoundationParameters p = makeParams(layer, h);
    p.regions = ContactRegions::splitByPlane(layer, SimTK::Vec3(0), SimTK::UnitVec3(1, 0, 0), "medial", "lateral");
    // Punch tilted about y (z = -d - 0.002 x): more load on the +x (lateral) side.
    FreeBodiesRig rig(makeFlipped(makeRectangleMesh(0.04, 0.04, 2, 2)), layer, p);
    const SimTK::State s = rig.makeState(SimTK::Transform(SimTK::Rotation(0.002, SimTK::YAxis), SimTK::Vec3(0, 0, -d)));
    const ContactReport& r = rig.contact->getContactReport(s);
    ASSERT_EQ(r.regions.size(), 2u);
    const SimTK::Vec3 sum = r.regions[0].forceOnLayerInG + r.regions[1].forceOnLayerInG;
    EXPECT_NEAR((sum - r.total.forceOnLayerInG).norm(), 0, 1e-9 * r.total.forceOnLayerInG.norm());
    EXPECT_EQ(r.regions[0].numInContact + r.regions[1].numInContact, r.total.numInContact);
    EXPECT_GT(-r.regions[1].forceOnLayerInG[2], -r.regions[0].forceOnLayerInG[2]);
    EXPECT_LT(r.regions[0].centreOfPressureInG[0], 0);
    EXPECT_GT(r.regions[1].centreOfPressureInG[0], 0);
    EXPECT_GT(r.total.centreOfPressureInG[0], 0);
}

TEST(ElasticFoundationContact, InvalidParametersNameTheField) {
    const SurfaceMesh layer = makeRectangleMesh(0.01, 0.01, 2, 2);
    const SurfaceMesh punch = makeFlipped(layer);
    auto expectMessage = [&](ElasticFoundationParameters p, const std::string& part) {
        try {
            FreeBodiesRig rig(punch, layer, p);
            FAIL() << "expected invalid_argument for " << part;
        } catch (const std::invalid_argument& e) {
            EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
        }
    };
    ElasticFoundationParameters p = makeParams(layer, 0.006);
    p.thickness.pop_back();
    expectMessage(p, "parameters.thickness has 7 values");
    p = makeParams(layer, 0.006);
    p.thickness[3] = 0;
    expectMessage(p, "parameters.thickness[3]");
    p = makeParams(layer, 0.006);
    p.reach = 0;
    expectMessage(p, "parameters.reach");
    p = makeParams(layer, 0.006);
    p.numThreads = -1;
    expectMessage(p, "parameters.numThreads = -1");
    p = makeParams(layer, 0.006);
    p.regions = {{"a"}, std::vector<int>(8, 1)};
    expectMessage(p, "label 1");
    p = makeParams(layer, 0.006);
    p.damage = std::make_shared<DamageField>(3);
    expectMessage(p, "parameters.damage has 3 elements");
    p = makeParams(layer, 0.006);
    p.material.poissonsRatio = -0.1;
    expectMessage(p, "poissonsRatio");
}

}  // namespace kneewear
