// Quasi-static forward analysis for simulator-machine rigs: at every frame
// the motion-controlled axes follow their waveforms and every other 1-dof
// axis (load-controlled, spring-restrained or free) sits where the
// generalized force on it vanishes,
//     r_k(q, t) = [J^T F_bodies + f_mobility]_k = 0     for each unknown axis k,
// contact, restraint springs and applied loads included. Damped Newton on
// the exact stiffness K = -dr/dq with a line search, fallbacks before any
// error, and continuation along the cycle; the algorithm, its tolerances and
// its limitations: docs/solver.md; its validation: machine/README.md.
// Sources: quasi_static_equilibrium.cc (residuals, stiffness, the Newton
// solve), equilibrium_fallbacks.cc (relax, seat, pseudo-dynamics, the
// error), equilibrium_continuation.cc (static pose, frames, predictors);
// the pure kernels in equilibrium_step.h and equilibrium_line_search.h.
//
// Velocities: frames are returned realized to Velocity. Motion axes carry
// their waveforms' exact rates; the unknown axes get the periodic central
// difference of their equilibrium positions, u_i = (q_{i+1} - q_{i-1}) / 2dt,
// so their sliding enters the wear (E4) like the prescribed axes' does.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "common/simbody.h"
#include "contact/elastic_foundation_contact.h"
#include "driver/cycle_poses.h"
#include "machine/equilibrium_settings.h"

namespace kneewear {

/// One unknown (non-motion) 1-dof axis of a rig.
struct EquilibriumAxis {
    SimTK::MobilizedBody mobod;                ///< a 1-dof mobilizer (Slider or Pin)
    std::string name;                          ///< for messages, e.g. "ap"
    bool rotational = false;                   ///< Pin (rad, N m) rather than Slider (m, N)
    /// How fast it may move between frames (m/s or rad/s), > 0: with frames
    /// dt apart a frame may move it maxSpeed dt from its first guess, so the
    /// trust region follows the frame spacing (12 frames a cycle reach as
    /// far in phase as 100 do).
    double maxSpeed = 0.05;
    /// Applied (non-conservative) load on this axis at the state's time (N or
    /// N m), for the energy V; empty when none is applied.
    std::function<double(const SimTK::State&)> calcAppliedLoad;
};

struct EquilibriumSettings {
    std::string owner = "rig";                 ///< names the rig in messages
    /// Force scale at the state's time (N), e.g. the applied axial load;
    /// floored at 10 N. Sets the convergence tolerance and the residual weights.
    std::function<double(const SimTK::State&)> calcForceScale;
    double momentArm = 0.01;                   ///< m: moments are weighed as force scale x this
    /// Before the joint solve of the static pose, this axis alone (index into
    /// the unknowns; -1: none) is seated by a 1-D root search over
    /// [q - seatBelow, q + seatAbove] (m or rad), so the solve starts in contact.
    int seatAxis = -1;
    double seatBelow = 2e-3, seatAbove = 4e-3;
    SolverSettings solver;                     ///< the solver's constants (equilibrium_settings.h)
};

class QuasiStaticEquilibrium {
public:
    /// `system` and `contact` must outlive this object; the system's topology
    /// must be realized. Throws std::invalid_argument on a bad axis or setting.
    QuasiStaticEquilibrium(const SimTK::MultibodySystem& system, const ElasticFoundationContact& contact,
                           std::vector<EquilibriumAxis> unknowns, EquilibriumSettings settings);

    const std::vector<EquilibriumAxis>& getUnknowns() const { return m_unknowns; }

    /// Generalized force residual r_k on each unknown axis (N or N m);
    /// realizes s to Dynamics.
    std::vector<double> calcResiduals(const SimTK::State& s) const;

    /// K = -dr/dq on the unknown axes at s (N/m, N/rad, N m/m, N m/rad; row
    /// = residual, column = axis, in the unknowns' order); realizes s to
    /// Dynamics. The contact's part is Xi^T K_G Xi, with K_G its exact
    /// stiffness (ElasticFoundationContact::calcStiffnessInG) and Xi_k the
    /// motion of the femoral body relative to the insert's per unit q_k. The
    /// rest (the axes turning the contact's wrench as q moves, springs,
    /// applied loads) is the central difference of the residual with the
    /// contact's wrench frozen on the insert body, on a copy of s with the
    /// contact disabled: kinematics only, no ray cast.
    SimTK::Matrix calcStiffness(const SimTK::State& s) const;

    /// The unknowns' q (m or rad) at time t, to first order from the
    /// equilibrium e (r = 0 there): K dq = dr, the least-norm dq in the
    /// residual scales' units, with dr the residuals' change as the
    /// prescribed axes and the applied loads move on to t, the unknowns held:
    /// the contact's part -Xi_k . K_G delta (delta: the femoral body's
    /// displacement relative to the insert's), the rest from the residuals
    /// with the contact's wrench frozen. Kinematics only: no ray cast.
    /// Error O((t - t_e)^2) on a smooth path; blind to contact kinks between.
    std::vector<double> calcTangentPrediction(const SimTK::State& e, double t) const;

    /// Static analysis from the system's default state at time 0 (the
    /// default q as the first guess). Throws std::runtime_error naming the
    /// time, residuals and contact when there is no equilibrium.
    SimTK::State findStaticPose() const;

    /// Quasi-static frames at t_i = t_start + i T / n, i = 0..n-1, from the
    /// equilibrium `start`, realized to Velocity (see the header comment).
    /// `last`: the poses of the cycle before (the same frames and unknowns,
    /// else unused), from which each frame starts; `poses` (if given)
    /// receives this cycle's, the next one's `last` (it may be `last`).
    std::vector<SimTK::State> simulateCycle(const SimTK::State& start, int numFrames, double period,
                                            const CyclePoses* last = nullptr, CyclePoses* poses = nullptr) const;

private:
    // What changes while solving: the last stiffness (for the tangent at the
    // next frame) and a copy of the state with the contact disabled, for the
    // kinematic differences of calcStiffness. One per findStaticPose or
    // simulateCycle call, so a resumed run repeats each cycle exactly.
    struct Workspace {
        SimTK::Matrix stiffness;                  ///< K at stiffnessTime (empty: none)
        double stiffnessTime = SimTK::NaN;        ///< s
        SimTK::State frozen;                      ///< contact disabled
        bool hasFrozen = false;
    };
    // Where a solve may move each unknown: within maxSpeed frameStep of the
    // last frame's pose, whatever the first guess (frameStep (s): the time
    // between frames; Infinity: anywhere).
    struct Bounds {
        std::vector<double> lo, hi;  ///< per unknown (m or rad)
    };
    Bounds calcFrameBounds(const SimTK::State& last, double frameStep) const;
    enum class Outcome {
        Converged,  ///< s holds the equilibrium
        Stalled,    ///< no step lowers the merit (kinks), or maxIterations
        /// An axis held at its bound by its own residual for heldIterations:
        /// the equilibrium has moved further than one frame's trust region
        /// (IE snapping across its free zone); a shorter time step reaches
        /// it, not more iterations or a relaxation.
        Pinned,
    };
    // One Newton iteration's state, carried between iterations of a solve.
    struct NewtonIterate {
        std::vector<double> q, r;  ///< m or rad; N or N m
        double energy = 0;         ///< V (J)
        double mu = 0;             ///< damping
        bool energyDecides = true; ///< far out, a step must lower V
        int wallProbes = 0;        ///< wall trials taken as iterates so far
    };
    /// One Newton solve from s within bounds.
    Outcome solve(SimTK::State& s, const Bounds& bounds, Workspace& ws) const;
    /// One iteration: damped systems on K (at it.q) tried until a line
    /// search improves on it.q; whether one did (it and s then hold it).
    bool iterate(SimTK::State& s, const Bounds& bounds, const std::vector<double>& scale, const SimTK::Matrix& K,
                 NewtonIterate& it) const;
    /// Moves the equilibrium s to time t <= frameTime, the frame's time (t <
    /// frameTime: a sub-step of a halved one); `guess` (q per unknown, or
    /// null) is the first guess. `frameStep`: the cycle's time between
    /// frames, kept when the step is halved (the trust region stays one
    /// frame's: a halved step may still follow a jump of the equilibrium,
    /// e.g. IE snapping across its free zone when the torque reverses).
    /// `guessWasReached`: the guess is the cycle before's pose (shifted), an
    /// equilibrium reached then; the trust region also spans one frame's
    /// region around it (not the halved steps' regions).
    void advance(SimTK::State& s, double t, double frameTime, double frameStep, int depth, Workspace& ws,
                 const std::vector<double>* guess = nullptr, bool guessWasReached = false) const;
    /// advance's fallbacks once Newton failed from the guess and from the
    /// last pose: relax, pseudo-dynamics and the element balance (whether
    /// one reached an acceptable s), else false: halve the time step.
    bool recover(SimTK::State& s, Outcome outcome, double t, double frameTime, int depth, const Bounds& bounds,
                 Workspace& ws) const;
    /// The last fallback, at the deepest halving, where Newton and the
    /// relaxation stall with the stiffness negative along a mode (a worn
    /// low-conformity insert that the in-vivo IE torque turns towards its
    /// ridge): damped pseudo-dynamics to rest, pseudoTransientSteps steps of
    /// pseudo-transient continuation (machine/pseudo_transient.h; Kelley
    /// and Keyes 1998), every step taken; Newton finishes from the result.
    void relaxPseudoTransient(SimTK::State& s, const Bounds& bounds, Workspace& ws) const;
    /// Whether every residual at s is within the largest single element
    /// force in contact (N; times the moment arm for a rotational axis, N m):
    /// as balanced as the mesh resolves.
    bool isBalancedToOneElement(const SimTK::State& s) const;
    void seat(SimTK::State& s) const;
    /// Residual scale per unknown: the force scale (N), times the moment arm
    /// for a rotational axis (N m).
    std::vector<double> calcResidualScales(const SimTK::State& s) const;
    /// Step scale and step cap per unknown (m or rad; SolverSettings).
    std::vector<double> getStepScales() const;
    std::vector<double> getStepCaps() const;
    /// V: the system's potential energy minus each applied load times its q (J).
    double calcEnergy(const SimTK::State& s) const;
    /// The fallback where Newton stalls on the kinks of a worn or flat
    /// surface: Gauss-Seidel sweeps of 1-D bracketed root searches (TOMS
    /// 748, which kinks do not stop), each axis moved along its generalized
    /// force to where its own residual changes sign, the others held; up to
    /// maxSweeps sweeps or until converged. An axis whose residual keeps its
    /// sign within the relaxation reach (neutral, or running away) stays;
    /// Newton finishes from the result. No energy test: the contact's
    /// generalized force is not exactly minus the gradient of its strain
    /// energy in sliding (the layer pushes along its own normal).
    void relax(SimTK::State& s, int maxSweeps) const;
    /// One axis of relax: unknown k alone, the others held, along its
    /// generalized force to where its residual changes sign, searched up to
    /// `below` under its q or `above` over it (m or rad). Whether it moved.
    bool balanceAxis(SimTK::State& s, int k, const std::vector<double>& scale, double below, double above) const;
    /// calcStiffness with the workspace's frozen state.
    SimTK::Matrix calcStiffness(const SimTK::State& s, Workspace& ws) const;
    /// Residuals at the frozen state's q with the contact replaced by the
    /// wrench W_B (moment about B's origin; force; in B) fixed on the layer
    /// body B, and its opposite on A: kinematics only.
    std::vector<double> calcFrozenContactResiduals(SimTK::State& frozen, const SimTK::SpatialVec& W_B) const;
    /// Xi_k for each unknown k at s (calcStiffness): the femoral body's
    /// motion relative to the insert's per unit u_k, in G about G's origin.
    std::vector<SimTK::Vec6> calcRelativeMotions(const SimTK::State& s) const;
    /// The contact's wrench on the insert body at s, about its origin, in its frame.
    SimTK::SpatialVec calcContactWrenchOnBInB(const SimTK::State& s) const;
    /// calcTangentPrediction with K given (the solve's last, near e).
    std::vector<double> calcTangentPrediction(const SimTK::State& e, double t, const SimTK::Matrix& K,
                                              Workspace& ws) const;
    /// The workspace's frozen state (made on first use) at s's time, q and u.
    SimTK::State& updFrozenState(const SimTK::State& s, Workspace& ws) const;
    /// The error when no equilibrium is found from s: the residuals, the
    /// axis that runs away (the softest mode of K), each condyle's load.
    [[noreturn]] void throwNoEquilibrium(const SimTK::State& s, Workspace& ws) const;

    const SimTK::MultibodySystem& m_system;
    const ElasticFoundationContact& m_contact;
    std::vector<EquilibriumAxis> m_unknowns;
    EquilibriumSettings m_settings;
};

}  // namespace kneewear
