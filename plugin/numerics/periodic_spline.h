// Periodic cubic spline: a C2-continuous interpolant through samples of one
// cycle, continuous with its derivatives across the cycle boundary, for
// machine waveforms (a motion needs q, qdot and qddot).
#pragma once

#include <vector>

namespace kneewear {

class PeriodicSpline {
public:
    PeriodicSpline() = default;
    /// Samples y_i at strictly increasing times t_i in [t_0, t_0 + period);
    /// the value at t_0 + period is y_0. Throws std::invalid_argument if fewer
    /// than 3 samples, times not increasing, or a span exceeds the period.
    PeriodicSpline(std::vector<double> times, std::vector<double> values, double period);

    double calcValue(double t) const;
    double calcFirstDerivative(double t) const;
    double calcSecondDerivative(double t) const;
    double getPeriod() const { return m_period; }

private:
    // Segment (knots i, j = i + 1 mod n, length h) and weights A, B = 1 - A
    // of t wrapped into the cycle.
    struct Local {
        int i, j;
        double h, A, B;
    };
    Local locate(double t) const;
    std::vector<double> m_t, m_y, m_m;  // m: second derivatives at the knots
    double m_period = 0;
};

}  // namespace kneewear
