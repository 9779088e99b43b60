// Quasi-static forward analysis for simulator-machine rigs: at every frame
// the motion-controlled axes follow their waveforms and every other 1-dof
// axis (load-controlled, spring-restrained or free) sits where the
// generalized force on it vanishes,
//     r_k(q, t) = [J^T F_bodies + f_mobility]_k = 0     for each unknown axis k,
// contact, restraint springs and applied loads included.
//
// Solver: Levenberg-Marquardt on the stiffness K = -dr/dq, each step the
// least-norm solution in units of the residual scales and of 1 mm or 0.02 rad
// (a neutral axis, about without stiffness, gets the damping floor's step),
// shortened up to three times before the damping grows: halved, or far out
// (below) to where V's slope along the step, interpolated between the start
// and the failed trial, vanishes (within 1/4 to 1/2 of the trial). Where a
// neutral axis's step runs to its cap and so cuts the whole step short, the
// damping grows instead: before a step cut to under half is
// tried, and at once after such a step failed (the damping shortens that
// axis's step first, the halvings every axis's alike). K is exact
// (calcStiffness): the contact's part from its analytic stiffness, the rest
// from kinematics, fresh at every iteration for about one contact evaluation.
// (The round-1 solver, kept for comparison as
// EquilibriumJacobian::Differences, reused a Broyden-updated K across frames
// and fell back to forward, then central differences.) Far from equilibrium
// (residual above 10 % of the force scale) a step is accepted only if it
// lowers the potential energy at frozen time, V = sum of the system's
// potential energies (layer strain energy, springs) - sum_k f_k(t) q_k
// (applied loads): energy descent heads for a stable equilibrium where a
// residual descent can climb to an unstable one. There a step along which
// V rises to first order (r . dx <= 0) is damped further before it is
// tried. Close in, the residual norm decides (the ray-cast contact force is
// V's gradient only up to the angle between the layer and rigid normals),
// and far out too once no step lowers V even at a damping of 0.1 (there the
// force is not V's gradient: steep walls of a J-curve femur). Converged when
// every force residual is below 1e-4 of the force scale and every moment
// below that times the moment arm (a weighted norm); a solve that stalls (no step lowers the
// residual: the kinks of a worn or flat surface) is accepted within 1e-3.
// Within that, a failed full step, or one that moves no axis by more than a
// billionth of its scale, ends the solve: shorter steps land on the same kinks.
// A neutral axis (no stiffness: flat-on-flat ML in its play) whose
// equilibrium is at a wall: where its step overshoots into the wall (its
// residual reversed and grew) and every halving fails, that trial is the
// next iterate, from which the exact K, the wall's, leads back to the
// wall's surface (only where that axis is the one neutral axis; twice a
// solve at most).
// Within a cycle each frame starts from an extrapolation of the frames
// before (per axis constant, linear or quadratic: whichever would have
// predicted the last frame best, or the tangent), or, given the poses of the
// cycle before (CyclePoses: the last simulation's, on a surface that has
// worn a little since), from that cycle's pose at this frame shifted by how
// far the last frame lies from its own, inside a trust region per axis centred on
// the last frame (its maximum speed times the time between frames; for a
// start from the cycle before, widened to span as much around that start,
// which the equilibrium reached then). A start
// with nothing in contact (the femur clear of the insert: a J-curve's
// shorter posterior radius coming round between frames far apart) gives
// Newton no stiffness along the load: the seat axis first moves alone to
// its own balance (relax's 1-D search, within the seat range and the
// frame's trust region).
// Where Newton stalls close in, the axes are moved one by one to their own
// balance (relax) and Newton tries again; where it stops far away, or an axis
// is held at the trust region's edge by its own residual (the equilibrium
// moved further than a frame allows), the time step is halved (up to 8
// times): the solution follows one equilibrium branch. At the deepest
// halving (exact K only) two last fallbacks come before the error: damped
// pseudo-dynamics to rest (relaxPseudoTransient), then, for a sub-step
// between frames only, a balance within one element's force (the largest
// element force in contact, times the moment arm for moments: as close as
// the mesh resolves, the worn low-conformity insert next to IE's
// instability). A frame itself is always converged as above.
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
#include "driver/rig.h"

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

/// How the solver gets the stiffness K = -dr/dq.
enum class EquilibriumJacobian {
    Exact,        ///< calcStiffness at every iteration (default)
    Differences,  ///< Broyden updates, forward then central differences (the round-1 solver)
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
    EquilibriumJacobian jacobian = EquilibriumJacobian::Exact;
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
    // Where a solve may move each unknown: within maxSpeed frameStep of the
    // last frame's pose, whatever the first guess (frameStep (s): the time
    // between frames; Infinity: anywhere).
    struct Bounds {
        std::vector<double> lo, hi;  ///< per unknown (m or rad)
    };
    Bounds calcFrameBounds(const SimTK::State& last, double frameStep) const;
    enum class Outcome {
        Converged,  ///< s holds the equilibrium
        Stalled,    ///< no step lowers the merit (kinks), or 60 iterations
        /// An axis held at its bound by its own residual for three
        /// iterations: the equilibrium has moved further than one frame's
        /// trust region (IE snapping across its free zone); a shorter time
        /// step reaches it, not more iterations or a relaxation.
        Pinned,
    };
    /// A solve within a cycle. The differences solver first reuses the last
    /// Jacobian, then retries from the start with a fresh one; the exact one
    /// computes K afresh at every iteration anyway.
    Outcome solve(SimTK::State& s, const Bounds& bounds) const;
    /// One Newton solve from s; `reuseJacobian` (differences solver only):
    /// start from m_jacobian, else compute one (the static pose: no frame
    /// before it).
    Outcome solve(SimTK::State& s, const Bounds& bounds, bool reuseJacobian) const;
    /// Moves the equilibrium s to time t <= frameTime, the frame's time (t <
    /// frameTime: a sub-step of a halved one); `guess` (q per unknown, or
    /// null) is the first guess. `frameStep`: the cycle's time between
    /// frames, kept when the step is halved (the trust region stays one
    /// frame's: a halved step may still follow a jump of the equilibrium,
    /// e.g. IE snapping across its free zone when the torque reverses).
    /// `guessWasReached`: the guess is the cycle before's pose (shifted), an
    /// equilibrium reached then; the trust region also spans one frame's
    /// region around it (not the halved steps' regions).
    void advance(SimTK::State& s, double t, double frameTime, double frameStep, int depth,
                 const std::vector<double>* guess = nullptr, bool guessWasReached = false) const;
    /// The last fallback, at the deepest halving, where Newton and the
    /// relaxation stall with the stiffness negative along a mode (a worn
    /// low-conformity insert that the in-vivo IE torque turns towards its
    /// ridge): damped pseudo-dynamics to rest, 20 steps of pseudo-transient
    /// continuation (machine/pseudo_transient.h; Kelley and Keyes 1998):
    /// (A + mu I) dx = r in the residual scales and steps of 1 mm or
    /// 0.02 rad, every step taken, mu at least twice the most negative
    /// eigenvalue of A's symmetric part (so the step follows the force along
    /// an unstable mode, not Newton's way towards its saddle) and scaled by
    /// the residual's fall (switched evolution relaxation). No energy test:
    /// where this runs, no step lowered V (the layer pushes along its own
    /// normal: the contact's force is not exactly -grad V). Newton finishes
    /// from the result.
    void relaxPseudoTransient(SimTK::State& s, const Bounds& bounds) const;
    /// Whether every residual at s is within the largest single element
    /// force in contact (N; times the moment arm for a rotational axis, N m):
    /// as balanced as the mesh resolves.
    bool isBalancedToOneElement(const SimTK::State& s) const;
    void seat(SimTK::State& s) const;
    /// Residual scale per unknown: the force scale (N), times the moment arm
    /// for a rotational axis (N m).
    std::vector<double> calcResidualScales(const SimTK::State& s) const;
    /// V: the system's potential energy minus each applied load times its q (J).
    double calcEnergy(const SimTK::State& s) const;
    /// The fallback where Newton stalls on the kinks of a worn or flat
    /// surface: Gauss-Seidel sweeps of 1-D bracketed root searches (TOMS
    /// 748, which kinks do not stop), each axis moved along its generalized
    /// force to where its own residual changes sign, the others held; up to
    /// maxSweeps sweeps or until converged. An axis whose residual keeps its sign
    /// within 2 mm or 0.05 rad (neutral, or running away) stays; Newton
    /// finishes from the result. No energy test: the contact's generalized
    /// force is not exactly minus the gradient of its strain energy in
    /// sliding (the layer pushes along its own normal, calcContactStiffnessInG).
    void relax(SimTK::State& s, int maxSweeps) const;
    /// One axis of relax: unknown k alone, the others held, along its
    /// generalized force to where its residual changes sign, searched up to
    /// `below` under its q or `above` over it (m or rad). Whether it moved.
    bool balanceAxis(SimTK::State& s, int k, const std::vector<double>& scale, double below, double above) const;
    /// Residuals at m_frozenState's q with the contact replaced by the wrench
    /// `wrenchOnBInB` (moment about B's origin; force; in B) fixed on the
    /// layer body B, and its opposite on A: kinematics only.
    std::vector<double> calcFrozenContactResiduals(const SimTK::SpatialVec& wrenchOnBInB) const;
    /// Xi_k for each unknown k at s (calcStiffness): the femoral body's
    /// motion relative to the insert's per unit u_k, in G about G's origin.
    std::vector<SimTK::Vec6> calcRelativeMotions(const SimTK::State& s) const;
    /// The contact's wrench on the insert body at s, about its origin, in its frame.
    SimTK::SpatialVec calcContactWrenchOnBInB(const SimTK::State& s) const;
    /// calcTangentPrediction with K given (the solve's last, near e).
    std::vector<double> calcTangentPrediction(const SimTK::State& e, double t, const SimTK::Matrix& K) const;
    /// m_frozenState (made on first use) at s's time, q and u.
    SimTK::State& updFrozenState(const SimTK::State& s) const;
    /// The error when no equilibrium is found from s: the residuals, the
    /// axis that runs away (the softest mode of K), each condyle's load.
    [[noreturn]] void throwNoEquilibrium(const SimTK::State& s) const;

    const SimTK::MultibodySystem& m_system;
    const ElasticFoundationContact& m_contact;
    std::vector<EquilibriumAxis> m_unknowns;
    EquilibriumSettings m_settings;
    // The last Jacobian (empty: none), reused across iterations and frames
    // of one cycle; cleared when a cycle starts.
    mutable SimTK::Matrix m_jacobian;
    mutable double m_jacobianTime = SimTK::NaN;  // exact: the time of the state m_jacobian is -K at
    // A copy of a state with the contact disabled, for calcStiffness's
    // kinematic differences; made on first use.
    mutable SimTK::State m_frozenState;
    mutable bool m_hasFrozenState = false;
};

}  // namespace kneewear
