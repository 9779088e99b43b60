// Small helpers the quasi-static solver's sources share (internal: Eigen).
#pragma once

#include <vector>

#include <Eigen/Dense>

#include "machine/quasi_static_equilibrium.h"

namespace kneewear {

inline Eigen::MatrixXd toEigen(const SimTK::Matrix& m) {
    Eigen::MatrixXd e(m.nrow(), m.ncol());
    for (int i = 0; i < m.nrow(); ++i)
        for (int j = 0; j < m.ncol(); ++j) e(i, j) = m(i, j);
    return e;
}

inline Eigen::VectorXd toEigen(const std::vector<double>& v) {
    return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

/// Sets each unknown axis's q (m or rad) in s.
inline void setUnknownQ(const std::vector<EquilibriumAxis>& unknowns, const std::vector<double>& q, SimTK::State& s) {
    for (size_t i = 0; i < unknowns.size(); ++i) unknowns[i].mobod.setOneQ(s, 0, q[i]);
}

}  // namespace kneewear
