// The quasi-static solver's constants (docs/solver.md states where each acts
// and why it has its value). Residuals are weighed in units of their scales
// (the force scale in N; times the moment arm, N m, for a rotational axis)
// and steps in units of the step scales below, so the merit
//     m = sum_k (r_k / scale_k)^2
// is dimensionless: m = 1e-8 is every residual about 1e-4 of its scale.
#pragma once

namespace kneewear {

struct SolverSettings {
    // Convergence.
    double minForceScale = 10;         ///< N: floor of the force scale
    double convergedMerit = 1e-8;      ///< converged below (each residual ~1e-4 of its scale)
    double stalledMerit = 1e-6;        ///< a stalled solve is accepted below (~1e-3 of the scale)
    double energyMerit = 1e-2;         ///< above (residual ~10 % of the scale), a step must lower the energy V
    int maxIterations = 60;            ///< Newton iterations a solve
    int heldIterations = 3;            ///< iterations held at the trust region's edge before the time step halves

    // The Newton step.
    double stepScaleLinear = 1e-3;     ///< m: a slider's unit in the scaled system
    double stepScaleRotational = 0.02; ///< rad: a pin's unit in the scaled system
    double stepCapLinear = 5e-4;       ///< m: most a slider moves in one iteration
    double stepCapRotational = 0.02;   ///< rad: most a pin moves in one iteration
    double leastNormThreshold = 1e-7;  ///< relative pivot below which a direction has no stiffness
    double stiffnessStepLinear = 1e-7;     ///< m: central-difference step of the kinematic stiffness
    double stiffnessStepRotational = 1e-6; ///< rad: the same for a pin

    // Levenberg-Marquardt damping mu (dimensionless, per axis: mu max(|A_aa|, floor)).
    double minDamping = 1e-6;          ///< the damping a solve starts with and never goes below
    double dampingFloor = 1e-2;        ///< floor = this x the stiffest axis's |A_aa|: a neutral axis is damped too
    double dampingRestart = 1e-3;      ///< a grown damping starts here (below it no step changes)
    double dampingGrowth = 10;         ///< factor a failed system grows the damping by (and a success shrinks it)
    int maxDampedSystems = 10;         ///< damped systems tried an iteration
    double neutralCapFraction = 0.5;   ///< a step a neutral axis's cap cuts below this is damped first...
    double neutralCapMaxDamping = 1e-2;///< ...up to this damping
    double energyGiveUpDamping = 0.1;  ///< far out, no energy descent even at this damping: the residual decides

    // The line search along one damped step.
    int maxTrials = 4;                 ///< the full step, then up to three shorter ones
    double secantLow = 0.25;           ///< far out, the next trial's fraction of the last: the secant within
    double secantHigh = 0.5;           ///< [secantLow, secantHigh] (close in: halved)
    double negligibleStep = 1e-9;      ///< within the stall tolerance, a trial moving no axis over this x its step scale ends the solve
    int maxWallProbes = 2;             ///< trials inside a wall taken as iterates, a solve

    // Fallbacks and continuation.
    int maxHalvingDepth = 8;           ///< time-step halvings between two frames
    double relaxBelowMerit = 1e-3;     ///< a stall below this relaxes axis by axis before halving
    int relaxSweepsShallow = 2;        ///< relaxation sweeps above the deepest halving
    int relaxSweepsDeep = 12;          ///< at the deepest halving and for the static pose
    double relaxReachLinear = 2e-3;    ///< m: how far relax searches a slider's balance
    double relaxReachRotational = 0.05;///< rad: the same for a pin
    int pseudoTransientSteps = 20;     ///< steps of damped pseudo-dynamics at the deepest halving
};

}  // namespace kneewear
