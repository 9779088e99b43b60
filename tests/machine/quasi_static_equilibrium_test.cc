// Quasi-static forward analysis on a case with a closed form: a rigid sphere
// on a vertical slider, loaded by a periodic force, on a linear layer.
// Equilibrium: F(t) = (K/h) pi delta^2 (R - delta/3) (sphere_indenter.h);
// the slider's velocity is d delta/dt = (dF/dt) / (dF/d delta).
#include "machine/quasi_static_equilibrium.h"

#include <gtest/gtest.h>

#include <functional>

#include <cmath>

#include "numerics/root_finding.h"
#include "indenter/sphere_indenter.h"
#include "machine/restraint_spring.h"
#include "machine/waveform_axis.h"
#include "mesh/layer_thickness.h"
#include "mesh/mesh_generators.h"

namespace kneewear {
namespace {

constexpr double kRadius = 0.02, kThickness = 0.006, kMeanLoad = 1000, kSwing = 400;  // m, m, N, N

double calcLoad(double t) { return kMeanLoad + kSwing * std::sin(2 * SimTK::Pi * t); }

// f over a 1 s cycle, sampled 200 times.
PeriodicSpline sampleCycle(const std::function<double(double)>& f) {
    std::vector<double> t, v;
    for (int i = 0; i < 200; ++i) {
        t.push_back(i / 200.0);
        v.push_back(f(t.back()));
    }
    return PeriodicSpline(t, v, 1.0);
}

// A sphere of kRadius on `sphere`, its centre at z = R + q along the
// slider's axis, on a flat linear layer of kThickness (60 x 60, 30 mm square).
std::unique_ptr<ElasticFoundationContact> makeSphereOnLayer(SimTK::GeneralForceSubsystem& forces,
                                                            const SimTK::MobilizedBody& sphere,
                                                            SimTK::MobilizedBody& ground) {
    SurfaceMesh layer = makeRectangleMesh(0.03, 0.03, 60, 60);
    ElasticFoundationParameters params;
    params.material = FoundationMaterial::linearUhmwpe();
    params.thickness = makeUniformThickness(layer, kThickness);
    return std::make_unique<ElasticFoundationContact>(forces, sphere, makeIcosphereMesh(kRadius, 6), ground,
                                                      std::move(layer), std::move(params));
}

// A vertical slider on `parent` whose q is minus the indentation of a sphere
// of kRadius resting on the plane z = 0 (height kRadius; height 0: the
// plane's own slider).
SimTK::MobilizedBody::Slider makeVerticalSlider(SimTK::MobilizedBody& parent, double height = kRadius) {
    const SimTK::Transform X_z(SimTK::Rotation(SimTK::UnitVec3(0, 0, 1), SimTK::XAxis));
    return SimTK::MobilizedBody::Slider(parent, SimTK::Transform(X_z.R(), SimTK::Vec3(0, 0, height)),
                                        SimTK::Body::Rigid(SimTK::MassProperties(1, SimTK::Vec3(0), SimTK::UnitInertia(1))),
                                        X_z);
}

// What every sphere rig below has: a system, its contact (the sphere of
// makeSphereOnLayer on `layer`) and the solver of `unknowns`.
struct SphereRig {
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter{system};
    SimTK::GeneralForceSubsystem forces{system};
    std::unique_ptr<ElasticFoundationContact> contact;
    std::unique_ptr<QuasiStaticEquilibrium> equilibrium;

    void finish(const SimTK::MobilizedBody& sphere, SimTK::MobilizedBody& layer, std::vector<EquilibriumAxis> unknowns,
                EquilibriumSettings settings) {
        contact = makeSphereOnLayer(forces, sphere, layer);
        system.realizeTopology();
        equilibrium = std::make_unique<QuasiStaticEquilibrium>(system, *contact, std::move(unknowns), std::move(settings));
    }
};

struct LoadedSphere : SphereRig {
    SimTK::MobilizedBody::Slider slider;

    /// maxSpeed (m/s): the slider's trust region is maxSpeed T / n per frame.
    /// loadInEnergy false: the solver is not told of the load, so to it the
    /// load is a non-conservative force, and V is not the residual's potential.
    /// meanLoad (N): the load is meanLoad + kSwing sin(2 pi t), pushing down.
    explicit LoadedSphere(double maxSpeed = 0.05, bool loadInEnergy = true, double meanLoad = kMeanLoad) {
        slider = makeVerticalSlider(matter.updGround());
        const auto calcLoadAt = [meanLoad](double time) { return calcLoad(time) - kMeanLoad + meanLoad; };
        const PeriodicSpline load = sampleCycle([&](double t) { return -calcLoadAt(t); });
        WaveformMobilityForce(forces, slider, 0, load);
        EquilibriumAxis z{slider, "z", false, maxSpeed, {}};
        if (loadInEnergy) z.calcAppliedLoad = [load](const SimTK::State& s) { return load.calcValue(s.getTime()); };
        EquilibriumSettings settings;
        settings.calcForceScale = [calcLoadAt](const SimTK::State& s) { return calcLoadAt(s.getTime()); };
        settings.seatAxis = 0;
        finish(slider, matter.updGround(), {z}, settings);
    }
};

// `rig`'s cycle of n frames from its static pose, and the contact
// evaluations a frame it took (the static pose's not counted).
struct CountedCycle {
    std::vector<SimTK::State> frames;
    double evaluationsPerFrame;
};
CountedCycle simulateCounting(SphereRig& rig, int n) {
    const SimTK::State start = rig.equilibrium->findStaticPose();
    const long before = rig.contact->getNumEvaluations();
    CountedCycle c{rig.equilibrium->simulateCycle(start, n, 1.0), 0};
    c.evaluationsPerFrame = double(rig.contact->getNumEvaluations() - before) / n;
    return c;
}

double calcClosedFormIndentation(double load) {
    const double K = calcConfinedModulus(FoundationMaterial::linearUhmwpe().youngsModulus,
                                         FoundationMaterial::linearUhmwpe().poissonsRatio);
    return findRoot([&](double d) { return calcSphereOnLayerForce(K, kThickness, kRadius, d) - load; }, 0,
                    0.9 * kThickness, "closed form");
}

// Runs `rig`'s cycle of n frames from its static pose and checks each frame
// against `reference` (frames of the same cycle): in equilibrium within what
// the solver accepts (1e-4 of the load, or 1e-3 where no step lowers the
// residual; 1e-3 of the load is 0.1 um here) and at the same pose. Returns
// the contact evaluations per frame.
double simulateCycleLike(LoadedSphere& rig, int n, const LoadedSphere& referenceRig,
                         const std::vector<SimTK::State>& reference) {
    const auto [frames, evaluationsPerFrame] = simulateCounting(rig, n);
    for (int i = 0; i < n; ++i) {
        EXPECT_NEAR(rig.equilibrium->calcResiduals(frames[i])[0] / calcLoad(frames[i].getTime()), 0, 1e-3);
        EXPECT_NEAR(rig.slider.getOneQ(frames[i], 0), referenceRig.slider.getOneQ(reference[i], 0), 2e-7)
            << "frame " << i;
    }
    return evaluationsPerFrame;
}

// The slider's fastest rate over `frames` (m/s).
double calcFastestRate(const LoadedSphere& rig, const std::vector<SimTK::State>& frames) {
    double fastest = 0;
    for (const SimTK::State& s : frames) fastest = std::max(fastest, std::abs(rig.slider.getOneU(s, 0)));
    return fastest;
}

// The sphere of LoadedSphere on a lateral slider x as well, free (the flat
// layer gives it no stiffness) within a play of +-kPlay, and walled in
// beyond it by a restraint of kWall: flat-on-flat condyles' ML between the
// eminence's sides. The play (0.4 mm) is narrower than a Newton step's
// 0.5 mm cap, as the flat-on-flat variant's is (0.6 mm between walls that
// slope). A lateral load kSideLoad sin(2 pi t) drives it from wall
// to wall twice a cycle; its equilibrium is x = sign(f) (kPlay + |f| / kWall).
constexpr double kPlay = 2e-4, kWall = 1e6, kSideLoad = 10;  // m, N/m, N

double calcSideLoad(double t) { return kSideLoad * std::sin(2 * SimTK::Pi * t); }

struct SphereInAPlay : SphereRig {
    SimTK::MobilizedBody::Slider x, z;

    /// wall (N/m): the restraint's stiffness beyond the play.
    explicit SphereInAPlay(double wall = kWall) {
        x = SimTK::MobilizedBody::Slider(  // along ground x
            matter.updGround(), SimTK::Body::Rigid(SimTK::MassProperties(1, SimTK::Vec3(0), SimTK::UnitInertia(1))));
        z = makeVerticalSlider(x);
        WaveformMobilityForce(forces, z, 0, sampleCycle([](double t) { return -calcLoad(t); }));
        WaveformMobilityForce(forces, x, 0, sampleCycle(calcSideLoad));
        RestraintSpring(forces, x, {wall, kPlay});
        EquilibriumAxis side_{x, "x", false, 0.05, [](const SimTK::State& s) { return calcSideLoad(s.getTime()); }};
        EquilibriumAxis down_{z, "z", false, 0.05, [](const SimTK::State& s) { return -calcLoad(s.getTime()); }};
        EquilibriumSettings settings;
        settings.calcForceScale = [](const SimTK::State& s) { return calcLoad(s.getTime()); };
        settings.seatAxis = 1;
        finish(z, matter.updGround(), {side_, down_}, settings);
    }
};

// LoadedSphere's sphere under a constant kMeanLoad on a layer that is
// itself on a vertical slider, prescribed to sink by kDrop (1 - cos 2 pi t)
// / 2 and rise again: between frames a quarter cycle apart the layer moves
// 1 mm, three times the indentation, so a frame that starts from the last
// pose starts with the sphere 0.7 mm clear of the layer, as a J-curve
// femur's shorter posterior radius comes round at 12 frames a cycle.
constexpr double kDrop = 2e-3;  // m

double calcLayerHeight(double t) { return -0.5 * kDrop * (1 - std::cos(2 * SimTK::Pi * t)); }

struct SphereOnASinkingLayer : SphereRig {
    SimTK::MobilizedBody::Slider sphere, layer;

    SphereOnASinkingLayer() {
        sphere = makeVerticalSlider(matter.updGround());
        layer = makeVerticalSlider(matter.updGround(), 0);
        WaveformMotion(layer, sampleCycle(calcLayerHeight));
        WaveformMobilityForce(forces, sphere, 0, sampleCycle([](double) { return -kMeanLoad; }));
        EquilibriumAxis z{sphere, "z", false, 0.05, [](const SimTK::State&) { return -kMeanLoad; }};
        EquilibriumSettings settings;
        settings.calcForceScale = [](const SimTK::State&) { return kMeanLoad; };
        settings.seatAxis = 0;
        finish(sphere, layer, {z}, settings);
    }
};

}  // namespace

TEST(QuasiStaticEquilibrium, FramesFollowTheClosedFormPositionAndVelocity) {
    LoadedSphere rig;
    const int n = 40;
    const std::vector<SimTK::State> frames = rig.equilibrium->simulateCycle(rig.equilibrium->findStaticPose(), n, 1.0);
    ASSERT_EQ(frames.size(), size_t(n));
    double maxSpeed = 0;
    for (const SimTK::State& s : frames) {
        const double t = s.getTime();
        // Equilibrium: the contact carries the load (1e-4 of it).
        EXPECT_NEAR(rig.equilibrium->calcResiduals(s)[0] / calcLoad(t), 0, 1e-4) << "t = " << t;
        // Position: faceting of the 60 x 60 layer and the icosphere costs ~1 %.
        const double delta = -rig.slider.getOneQ(s, 0), expected = calcClosedFormIndentation(calcLoad(t));
        EXPECT_NEAR(delta / expected, 1, 0.02) << "t = " << t;
        // Velocity of the unknown axis, from the frames' central difference.
        const double h = 1e-4;
        const double rate = (calcClosedFormIndentation(calcLoad(t + h)) - calcClosedFormIndentation(calcLoad(t - h))) / (2 * h);
        maxSpeed = std::max(maxSpeed, std::abs(rate));
        EXPECT_NEAR(-rig.slider.getOneU(s, 0), rate, 0.03 * 2 * SimTK::Pi * kSwing / kMeanLoad * expected + 1e-6)
            << "t = " << t;
        EXPECT_GE(s.getSystemStage(), SimTK::Stage::Velocity);
    }
    EXPECT_GT(maxSpeed, 1e-4);  // m/s: the slider does move
}

// Where the equilibrium moves further in a frame than the trust region
// allows (here up to 3x: 20 frames, maxSpeed 1/3 of the fastest indentation
// rate), the solve held at the region's edge gives up after three iterations
// and the halved time steps reach it, to the same poses as an unbounded run,
// for a few evaluations a frame (creeping along the edge for 60 iterations
// and relaxing took tens to hundreds: low-conformity inserts on the ISO
// station at toe-off, IE snapping across its free zone).
TEST(QuasiStaticEquilibrium, AFrameBeyondItsTrustRegionIsReachedByHalvingTheStep) {
    const int n = 20;
    LoadedSphere free;
    const std::vector<SimTK::State> reference = free.equilibrium->simulateCycle(free.equilibrium->findStaticPose(), n, 1.0);
    LoadedSphere held(calcFastestRate(free, reference) / 3);
    // Each frame at most 3x as far as its region: two halvings, each half
    // a solve of a few iterations.
    simulateCycleLike(held, n, free, reference);
}

// The same frames, given the cycle before: its pose at a frame is an
// equilibrium the halvings reached, so the trust region spans one frame's
// around it too, and the frame starts there instead of being halved again
// every simulation (low conformity with the ISO in-vivo-like loads at 12
// frames: 800 -> 98 contact evaluations a simulation).
TEST(QuasiStaticEquilibrium, AFrameTheCycleBeforeReachedBeyondItsTrustRegionIsNotHalvedAgain) {
    const int n = 20;
    LoadedSphere free;
    const std::vector<SimTK::State> reference = free.equilibrium->simulateCycle(free.equilibrium->findStaticPose(), n, 1.0);
    LoadedSphere held(calcFastestRate(free, reference) / 3);
    const SimTK::State start = held.equilibrium->findStaticPose();
    CyclePoses poses;
    long before = held.contact->getNumEvaluations();
    held.equilibrium->simulateCycle(start, n, 1.0, nullptr, &poses);
    const long halved = held.contact->getNumEvaluations() - before;
    before = held.contact->getNumEvaluations();
    const std::vector<SimTK::State> second = held.equilibrium->simulateCycle(start, n, 1.0, &poses);
    const long warm = held.contact->getNumEvaluations() - before;
    for (int i = 0; i < n; ++i)
        EXPECT_NEAR(held.slider.getOneQ(second[i], 0), free.slider.getOneQ(reference[i], 0), 2e-7) << "frame " << i;
    EXPECT_GT(halved, 4 * n);  // the first cycle halved its frames
    EXPECT_LT(warm, halved / 4);  // about one evaluation a frame (190 when the region is the last frame's only)
}

// Far from equilibrium a step must lower V, unless no step does even at a
// damping of 0.1: then the residual decides. Here V misses the load (for the
// solver it is a non-conservative force), so V falls only as the sphere
// rises, and frames 1/4 cycle apart start with residuals up to 40 % of the
// load: every frame where the load grows would stall far out. The poses are
// those of the solve that knows the load.
TEST(QuasiStaticEquilibrium, WhereTheEnergyIsNotThePotentialOfTheForcesTheResidualDecides) {
    const int n = 4;
    LoadedSphere knows;
    const std::vector<SimTK::State> reference = knows.equilibrium->simulateCycle(knows.equilibrium->findStaticPose(), n, 1.0);
    LoadedSphere blind(0.05, false);
    // (The halved time steps get there too, for about ten times the
    // evaluations: EquilibriumBudget.)
    simulateCycleLike(blind, n, knows, reference);
}

// A neutral axis whose equilibrium is at a wall beyond its play: the
// Newton step along it (the damping's, there being no stiffness) overshoots
// into the wall, and the halvings land in the flat, where nothing changes.
// The trial inside the wall becomes the next iterate, and from there K
// (the wall's) returns it to the wall's surface: each frame at the closed
// form (EquilibriumBudget.ANeutralAxisToItsWall counts the evaluations;
// without that iterate the solves that cross the play stall, start again
// from the last frame and relax, three times as many).
TEST(QuasiStaticEquilibrium, ANeutralAxisReachesTheWallBeyondItsPlay) {
    SphereInAPlay rig;
    const int n = 20;
    const std::vector<SimTK::State> frames = simulateCounting(rig, n).frames;
    int walled = 0;
    for (const SimTK::State& s : frames) {
        const double t = s.getTime(), f = calcSideLoad(t);
        const std::vector<double> r = rig.equilibrium->calcResiduals(s);
        EXPECT_NEAR(r[1] / calcLoad(t), 0, 1e-3) << "t = " << t;
        // Within 1e-4 of the load anywhere in the play is an equilibrium too.
        if (std::abs(f) < 1e-4 * calcLoad(t)) continue;
        ++walled;
        // 1e-3 of the load (a stalled solve's tolerance) is 1 um of the wall.
        EXPECT_NEAR(rig.x.getOneQ(s, 0), (f > 0 ? 1 : -1) * (kPlay + std::abs(f) / kWall), 1.5e-6) << "t = " << t;
    }
    EXPECT_EQ(walled, n - 2);  // all but t = 0 and 0.5 s, where the side load vanishes
}

// From the cycle before (the last simulation's poses), each frame starts
// at that cycle's pose there, shifted by the last frame's offset from its
// own: on an unchanged rig that is the equilibrium itself (the same poses,
// for about an evaluation a frame); with walls 2 % stiffer (the analogue of
// a little wear between simulations) it is close, and the frames reach
// that rig's own equilibria in fewer evaluations than its extrapolations,
// which do not foresee the side slider's jumps across its play.
TEST(QuasiStaticEquilibrium, ACycleStartsFromTheCycleBefore) {
    const int n = 20;
    SphereInAPlay rig;
    const SimTK::State start = rig.equilibrium->findStaticPose();
    CyclePoses poses;
    long before = rig.contact->getNumEvaluations();
    const std::vector<SimTK::State> first = rig.equilibrium->simulateCycle(start, n, 1.0, nullptr, &poses);
    const long fresh = rig.contact->getNumEvaluations() - before;
    ASSERT_EQ(poses.numFrames, n);
    ASSERT_EQ(poses.numUnknowns, 2);
    ASSERT_EQ(poses.q.size(), size_t((n + 1) * 2));
    EXPECT_EQ(poses.q[5 * 2 + 0], rig.x.getOneQ(first[5], 0));  // frame-major
    before = rig.contact->getNumEvaluations();
    CyclePoses again;
    const std::vector<SimTK::State> second = rig.equilibrium->simulateCycle(start, n, 1.0, &poses, &again);
    const long warm = rig.contact->getNumEvaluations() - before;
    for (int i = 0; i < n; ++i) {
        EXPECT_NEAR(rig.x.getOneQ(second[i], 0), rig.x.getOneQ(first[i], 0), 1e-12) << "frame " << i;
        EXPECT_NEAR(rig.z.getOneQ(second[i], 0), rig.z.getOneQ(first[i], 0), 1e-12) << "frame " << i;
    }
    EXPECT_LT(warm, fresh / 2);  // a converged start (EquilibriumBudget: one evaluation a frame)
    // Poses of another frame count are not this cycle's start: the extrapolations run.
    const CyclePoses other{n / 2, 2, std::vector<double>((n / 2 + 1) * 2, 0.0)};
    before = rig.contact->getNumEvaluations();
    rig.equilibrium->simulateCycle(start, n, 1.0, &other);
    EXPECT_EQ(rig.contact->getNumEvaluations() - before, fresh);

    SphereInAPlay stiffer(1.02 * kWall);
    const CountedCycle own = simulateCounting(stiffer, n);
    const SimTK::State stifferStart = stiffer.equilibrium->findStaticPose();
    before = stiffer.contact->getNumEvaluations();
    const std::vector<SimTK::State> fromSofter = stiffer.equilibrium->simulateCycle(stifferStart, n, 1.0, &poses);
    const double evaluationsPerFrame = double(stiffer.contact->getNumEvaluations() - before) / n;
    for (int i = 0; i < n; ++i) {
        const double t = fromSofter[i].getTime();
        EXPECT_NEAR(stiffer.equilibrium->calcResiduals(fromSofter[i])[1] / calcLoad(t), 0, 1e-3) << "t = " << t;
        // Within a stalled solve's tolerance of the wall (1 um, as above), in the play or at a wall alike.
        EXPECT_NEAR(stiffer.x.getOneQ(fromSofter[i], 0), stiffer.x.getOneQ(own.frames[i], 0), 1.5e-6) << "t = " << t;
    }
    EXPECT_LT(evaluationsPerFrame, 0.75 * own.evaluationsPerFrame);
}

// The tangent from the static pose (t = 0) on to t = h, the load rising at
// dF/dt = 2 pi 400 N/s: its step is the closed form's d delta = (dF/dt) h /
// (dF/d delta) (faceting: 3 %), and its error against the equilibrium the
// solver reaches at h, relative to the move, falls as h does (O(h^2) on a
// smooth path, delta ~ F^(1/2) for a sphere; the discrete contact's kinks,
// elements entering it, add to that): 3.9, 3.0 and 2.2 % at h = 40, 20 and
// 10 ms. A start held at the last pose is 100 % off at any h.
TEST(QuasiStaticEquilibrium, TheTangentPredictionConvergesAsTheTimeStepFalls) {
    LoadedSphere rig;
    const SimTK::State start = rig.equilibrium->findStaticPose();
    const double q0 = rig.slider.getOneQ(start, 0);
    const double K = calcConfinedModulus(FoundationMaterial::linearUhmwpe().youngsModulus,
                                         FoundationMaterial::linearUhmwpe().poissonsRatio);
    const double delta = calcClosedFormIndentation(kMeanLoad), e = 1e-9;
    const double dFdDelta = (calcSphereOnLayerForce(K, kThickness, kRadius, delta + e) -
                             calcSphereOnLayerForce(K, kThickness, kRadius, delta - e)) / (2 * e);
    std::vector<double> relativeErrors;
    for (int n : {25, 50, 100}) {
        const double h = 1.0 / n;
        const double predicted = rig.equilibrium->calcTangentPrediction(start, h)[0];
        const double closedForm = -2 * SimTK::Pi * kSwing * h / dFdDelta;  // q is minus the indentation
        EXPECT_NEAR((predicted - q0) / closedForm, 1, 0.03) << "h = " << h << " s";
        const double reached = rig.slider.getOneQ(rig.equilibrium->simulateCycle(start, n, 1.0)[1], 0);
        relativeErrors.push_back(std::abs(predicted - reached) / std::abs(reached - q0));
        EXPECT_LT(relativeErrors.back(), 0.05) << "h = " << h << " s";
    }
    EXPECT_LT(relativeErrors[1], 0.85 * relativeErrors[0]);
    EXPECT_LT(relativeErrors[2], 0.85 * relativeErrors[1]);
}

// A prescribed motion: the layer sinking at its fastest (t = 0.25 s) under a
// constant load. The sphere's tangent step is the layer's own, to first
// order (the contact's K_G delta: the layer's displacement relative to the
// sphere; the indentation's load unchanged), and the layer's motion has no
// second-order term there: within 0.1 % of it.
TEST(QuasiStaticEquilibrium, TheTangentPredictionFollowsAPrescribedMotion) {
    SphereOnASinkingLayer rig;
    const SimTK::State e = rig.equilibrium->simulateCycle(rig.equilibrium->findStaticPose(), 4, 1.0)[1];
    ASSERT_NEAR(e.getTime(), 0.25, 1e-12);
    for (double h : {0.02, 0.01}) {
        const double layerMove = calcLayerHeight(0.25 + h) - calcLayerHeight(0.25);
        const double sphereMove = rig.equilibrium->calcTangentPrediction(e, 0.25 + h)[0] - rig.sphere.getOneQ(e, 0);
        EXPECT_NEAR(sphereMove / layerMove, 1, 1e-3) << "h = " << h << " s";
    }
}

// A frame that starts with nothing in contact gives Newton no stiffness
// along the load, so no step: the seat axis moves alone to its balance
// first (a 1-D search along the load), and Newton finishes. Each frame at
// the closed-form indentation below the sinking layer
// (EquilibriumBudget.AStartClearOfTheLayer counts the evaluations; without
// the seating the solves stall, and the halved time steps go down until a
// sub-step leaves the sphere in contact).
TEST(QuasiStaticEquilibrium, AStartClearOfTheLayerIsSeatedFirst) {
    SphereOnASinkingLayer rig;
    const int n = 4;
    const std::vector<SimTK::State> frames = simulateCounting(rig, n).frames;
    const double expected = calcClosedFormIndentation(kMeanLoad);
    for (const SimTK::State& s : frames) {
        const double t = s.getTime();
        EXPECT_NEAR(rig.equilibrium->calcResiduals(s)[0] / kMeanLoad, 0, 1e-4) << "t = " << t;
        EXPECT_NEAR(rig.layer.getOneQ(s, 0), calcLayerHeight(t), 1e-12) << "t = " << t;
        // Faceting of the 60 x 60 layer and the icosphere: ~1 %, as above.
        EXPECT_NEAR((rig.layer.getOneQ(s, 0) - rig.sphere.getOneQ(s, 0)) / expected, 1, 0.02) << "t = " << t;
    }
}

// From t = 0.635 s on, 300 N + 400 N sin(2 pi t) pulls: the sphere has no
// equilibrium. The last fallbacks (pseudo-dynamics to rest; a sub-step
// balanced within one element's force) must not pass that off as one: the
// run stops with the error, naming the time, the axis and the contact.
TEST(QuasiStaticEquilibrium, APullWithoutEquilibriumIsAnErrorNotAResult) {
    LoadedSphere pulled(0.05, true, 300);
    const SimTK::State start = pulled.equilibrium->findStaticPose();
    try {
        pulled.equilibrium->simulateCycle(start, 20, 1.0);
        FAIL() << "expected no equilibrium";
    } catch (const std::runtime_error& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("no quasi-static equilibrium at t = 0.63"), std::string::npos) << what;
        EXPECT_NE(what.find("residuals z="), std::string::npos) << what;
        EXPECT_EQ(what.find("nan"), std::string::npos) << what;  // the pose the fallbacks leave is a pose
    }
}

TEST(QuasiStaticEquilibrium, BadSettingsNameTheValue) {
    LoadedSphere rig;
    const auto expectMessage = [](const std::function<void()>& f, const std::string& part) {
        try {
            f();
            FAIL() << "expected std::invalid_argument with '" << part << "'";
        } catch (const std::invalid_argument& e) {
            EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
        }
    };
    expectMessage([&] { QuasiStaticEquilibrium(rig.system, *rig.contact, {{rig.slider, "z", false, 0, {}}}, {}); },
                  "axis 'z' maxSpeed 0.000000 (m/s or rad/s); expected > 0");
    EquilibriumSettings bad;
    bad.seatAxis = 3;
    expectMessage([&] { QuasiStaticEquilibrium(rig.system, *rig.contact, {{rig.slider, "z", false, 0.05, {}}}, bad); },
                  "seatAxis 3; expected -1 or an index below 1");
    expectMessage([&] { rig.equilibrium->simulateCycle(rig.equilibrium->findStaticPose(), 0, 1.0); },
                  "QuasiStaticEquilibrium::simulateCycle: 0");
}

// Contact-evaluation budgets of the cycles above (label perf, kept apart
// from the unit label: `ctest -L perf`). Each bound is twice the evaluations a frame
// this build takes (the constant's comment), so only a 2x regression of the
// solver trips it.
constexpr double kHalvedPerFrame = 9.55, kReachedPerFrame = 1.1, kBlindPerFrame = 7.0, kWallPerFrame = 3.2,
                 kCyclePerFrame = 1.0, kSeatedPerFrame = 6.5;

// The contact evaluations a frame of `rig`'s second cycle, started from its first's poses.
double countFromTheCycleBefore(SphereRig& rig, int n) {
    const SimTK::State start = rig.equilibrium->findStaticPose();
    CyclePoses poses;
    rig.equilibrium->simulateCycle(start, n, 1.0, nullptr, &poses);
    const long before = rig.contact->getNumEvaluations();
    rig.equilibrium->simulateCycle(start, n, 1.0, &poses);
    return double(rig.contact->getNumEvaluations() - before) / n;
}

// LoadedSphere whose trust region is a third of its fastest frame's move.
std::unique_ptr<LoadedSphere> makeHeldSphere(int n) {
    LoadedSphere free;
    const std::vector<SimTK::State> reference = free.equilibrium->simulateCycle(free.equilibrium->findStaticPose(), n, 1.0);
    return std::make_unique<LoadedSphere>(calcFastestRate(free, reference) / 3);
}

TEST(EquilibriumBudget, HalvingToAFrameBeyondItsTrustRegion) {
    EXPECT_LT(simulateCounting(*makeHeldSphere(20), 20).evaluationsPerFrame, 2 * kHalvedPerFrame);
}

TEST(EquilibriumBudget, FromTheCycleBeforeBeyondTheTrustRegion) {
    EXPECT_LT(countFromTheCycleBefore(*makeHeldSphere(20), 20), 2 * kReachedPerFrame);
}

TEST(EquilibriumBudget, WhereTheResidualDecides) {
    LoadedSphere blind(0.05, false);
    EXPECT_LT(simulateCounting(blind, 4).evaluationsPerFrame, 2 * kBlindPerFrame);
}

TEST(EquilibriumBudget, ANeutralAxisToItsWall) {
    SphereInAPlay rig;
    EXPECT_LT(simulateCounting(rig, 20).evaluationsPerFrame, 2 * kWallPerFrame);
}

TEST(EquilibriumBudget, ACycleFromTheCycleBefore) {
    SphereInAPlay rig;
    EXPECT_LT(countFromTheCycleBefore(rig, 20), 2 * kCyclePerFrame);
}

TEST(EquilibriumBudget, AStartClearOfTheLayer) {
    SphereOnASinkingLayer rig;
    EXPECT_LT(simulateCounting(rig, 4).evaluationsPerFrame, 2 * kSeatedPerFrame);
}

}  // namespace kneewear
