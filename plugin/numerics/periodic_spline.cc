#include "numerics/periodic_spline.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace kneewear {

PeriodicSpline::PeriodicSpline(std::vector<double> t, std::vector<double> y, double period)
    : m_t(std::move(t)), m_y(std::move(y)), m_period(period) {
    const int n = static_cast<int>(m_t.size());
    if (n < 3 || m_y.size() != m_t.size())
        throw std::invalid_argument("PeriodicSpline: need >= 3 samples with one value each; got " +
                                    std::to_string(n) + " times, " + std::to_string(m_y.size()) + " values");
    for (int i = 1; i < n; ++i)
        if (!(m_t[i] > m_t[i - 1]))
            throw std::invalid_argument("PeriodicSpline: times must increase; t[" + std::to_string(i) +
                                        "] = " + std::to_string(m_t[i]) + " after " + std::to_string(m_t[i - 1]));
    if (!(m_t.back() < m_t.front() + period))
        throw std::invalid_argument("PeriodicSpline: samples span " + std::to_string(m_t.back() - m_t.front()) +
                                    " s, not less than the period " + std::to_string(period) + " s");
    // Cyclic tridiagonal system for the knot second derivatives m_i:
    //   h_{i-1} m_{i-1} + 2 (h_{i-1} + h_i) m_i + h_i m_{i+1}
    //     = 6 ((y_{i+1} - y_i)/h_i - (y_i - y_{i-1})/h_{i-1}),   indices mod n.
    std::vector<double> h(n);
    for (int i = 0; i < n; ++i) h[i] = (i + 1 < n ? m_t[i + 1] : m_t[0] + period) - m_t[i];
    auto yAt = [&](int i) { return m_y[(i % n + n) % n]; };
    std::vector<double> a(n), b(n), c(n), r(n);
    for (int i = 0; i < n; ++i) {
        const double hm = h[(i - 1 + n) % n], hi = h[i];
        a[i] = hm;
        b[i] = 2 * (hm + hi);
        c[i] = hi;
        r[i] = 6 * ((yAt(i + 1) - yAt(i)) / hi - (yAt(i) - yAt(i - 1)) / hm);
    }
    // Sherman-Morrison on the cyclic system (Numerical Recipes' cyclic()).
    const double gamma = -b[0];
    std::vector<double> bb = b;
    bb[0] -= gamma;
    bb[n - 1] -= a[0] * c[n - 1] / gamma;
    auto solveTridiagonal = [&](std::vector<double> rhs) {
        std::vector<double> cp(n), x(n);
        double beta = bb[0];
        x[0] = rhs[0] / beta;
        for (int i = 1; i < n; ++i) {
            cp[i] = c[i - 1] / beta;
            beta = bb[i] - a[i] * cp[i];
            x[i] = (rhs[i] - a[i] * x[i - 1]) / beta;
        }
        for (int i = n - 2; i >= 0; --i) x[i] -= cp[i + 1] * x[i + 1];
        return x;
    };
    const std::vector<double> x = solveTridiagonal(r);
    std::vector<double> u(n, 0.0);
    u[0] = gamma;
    u[n - 1] = c[n - 1];
    const std::vector<double> z = solveTridiagonal(u);
    const double fact = (x[0] + a[0] * x[n - 1] / gamma) / (1 + z[0] + a[0] * z[n - 1] / gamma);
    m_m.resize(n);
    for (int i = 0; i < n; ++i) m_m[i] = x[i] - fact * z[i];
}

PeriodicSpline::Local PeriodicSpline::locate(double t) const {
    double tw = std::fmod(t - m_t[0], m_period);
    if (tw < 0) tw += m_period;
    tw += m_t[0];
    const int n = static_cast<int>(m_t.size());
    const int i = std::max(0, static_cast<int>(std::upper_bound(m_t.begin(), m_t.end(), tw) - m_t.begin()) - 1);
    const double h = (i + 1 < n ? m_t[i + 1] : m_t[0] + m_period) - m_t[i];
    const double B = (tw - m_t[i]) / h;
    return {i, (i + 1) % n, h, 1 - B, B};
}

// On segment i of length h, with A = (t_{i+1} - t)/h, B = 1 - A:
// y = A y_i + B y_{i+1} + ((A^3 - A) m_i + (B^3 - B) m_{i+1}) h^2 / 6.
double PeriodicSpline::calcValue(double t) const {
    const auto [i, j, h, A, B] = locate(t);
    return A * m_y[i] + B * m_y[j] + ((A * A * A - A) * m_m[i] + (B * B * B - B) * m_m[j]) * h * h / 6;
}

double PeriodicSpline::calcFirstDerivative(double t) const {
    const auto [i, j, h, A, B] = locate(t);
    return (m_y[j] - m_y[i]) / h - (3 * A * A - 1) * h * m_m[i] / 6 + (3 * B * B - 1) * h * m_m[j] / 6;
}

double PeriodicSpline::calcSecondDerivative(double t) const {
    const auto [i, j, h, A, B] = locate(t);
    return A * m_m[i] + B * m_m[j];
}

}  // namespace kneewear
