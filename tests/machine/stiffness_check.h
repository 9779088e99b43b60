// The generalized stiffness of a rig's unknown axes against central
// differences of its residuals, for the rig tests.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "damage/damage_field.h"
#include "machine/quasi_static_equilibrium.h"

namespace kneewear::testing {

/// max_j ||K_fd(:, j) - K(:, j)|| / ||K||, rows over the residual scales,
/// columns times 1 mm or 0.02 rad. The residual is piecewise smooth (an
/// element enters contact, a ray crosses a rigid edge), so each column takes
/// the largest step of 1e-8, 1e-9, 1e-10 m (ten times that in rad) that keeps every
/// element in contact on the same rigid triangle; 1 if none does.
inline double calcGeneralizedStiffnessError(const QuasiStaticEquilibrium& equilibrium,
                                            const ElasticFoundationContact& contact, const SimTK::State& state,
                                            double forceScale) {
    SimTK::State s = state;
    const std::vector<EquilibriumAxis>& axes = equilibrium.getUnknowns();
    const int n = static_cast<int>(axes.size());
    auto activeSet = [&] {
        std::vector<std::pair<int, int>> active;
        for (const ElementContact& c : contact.getContactReport(s).proximity)
            if (c.isInContact()) active.emplace_back(c.element, c.triangle);
        return active;
    };
    const SimTK::Matrix K = equilibrium.calcStiffness(s);
    const std::vector<std::pair<int, int>> active0 = activeSet();
    EXPECT_GT(active0.size(), 20u);
    auto weight = [&](int i, int j) {
        return (axes[j].rotational ? 0.02 : 1e-3) / (forceScale * (axes[i].rotational ? 0.01 : 1.0));
    };
    double norm = 0;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) norm += SimTK::square(K(i, j) * weight(i, j));
    norm = std::sqrt(norm);
    double worst = 0;
    for (int j = 0; j < n; ++j) {
        const double q = axes[j].mobod.getOneQ(s, 0);
        double error = 1;
        for (const double h : {1e-8, 1e-9, 1e-10}) {
            const double step = axes[j].rotational ? 10 * h : h;
            axes[j].mobod.setOneQ(s, 0, q + step);
            const std::vector<double> plus = equilibrium.calcResiduals(s);
            const bool samePlus = activeSet() == active0;
            axes[j].mobod.setOneQ(s, 0, q - step);
            const std::vector<double> minus = equilibrium.calcResiduals(s);
            const bool sameMinus = activeSet() == active0;
            axes[j].mobod.setOneQ(s, 0, q);
            if (!samePlus || !sameMinus) continue;
            error = 0;
            for (int i = 0; i < n; ++i)
                error += SimTK::square((-(plus[i] - minus[i]) / (2 * step) - K(i, j)) * weight(i, j));
            error = std::sqrt(error) / norm;
            break;
        }
        worst = std::max(worst, error);
    }
    return worst;
}

/// The check above at frames 0, 3, 8, 13 and 17 of a 20-frame cycle of a
/// knee station, unworn and worn (a quarter of each element's deflection at
/// the static pose, committed as wear), to 1e-6. `calcForceScale(state)`: N.
template <class Station, class ForceScale>
void expectStiffnessMatchesDifferencesThroughTheCycle(Station& station, ForceScale calcForceScale) {
    for (const bool worn : {false, true}) {
        if (worn) {
            const SimTK::State pose = station.findStaticPose();
            DamageState next(station.getContact().getNumElements());
            for (const ElementContact& c : station.getContact().getContactReport(pose).proximity)
                next.wearDepth[c.element] = std::max(0.0, 0.25 * c.deflection);
            station.updDamageField().commit(next);
        }
        const std::vector<SimTK::State> frames = station.simulateCycle(station.findStaticPose(), 20);
        for (const int i : {0, 3, 8, 13, 17})
            EXPECT_LT(calcGeneralizedStiffnessError(station.getEquilibrium(), station.getContact(), frames[i],
                                                    calcForceScale(frames[i])),
                      1e-6)
                << "frame " << i << (worn ? " worn" : "");
    }
}

}  // namespace kneewear::testing
