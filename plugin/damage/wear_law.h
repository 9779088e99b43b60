// Wear laws beyond Archard1953Wear's constant factor (archard_wear.h), as
// plug-ins: a law turns one cycle's loading of each element into a depth
// rate, written as a factor times an integral so that the damage analysis
// extrapolates depth = factor_e x (N x integral_e) the way it does for a
// constant k (bit for bit when the factor is that k).
//
// CrossShearArchardWear (Kang et al. 2008, 2009: k from cross-shear and
// contact pressure):
//     depth/cycle = k(CS_e) sum_i g(p_i) p_i |v_i| dt_i
//     k(CS): m^3/(N m), a LawCurve on CS in [0, 0.5]; g(p): -, a LawCurve on
//     p >= 0 (Pa), absent = 1 (then the sum is Archard's integral W_e)
// CrossShearAreaWear (Abdelgaied et al. 2011: V = C A S):
//     depth/cycle = C(CS_e) sum_{i in contact} |v_i| dt_i
//     C(CS): dimensionless (m^3 per m^2 of contact per m slid); pressure and
//     load do not enter, only whether the element is in contact.
// CS_e is the element's cycle cross-shear in the law's convention
// (cross_shear.h).
//
// References: Kang L., Galvin A.L., Brown T.D., Jin Z., Fisher J. (2008),
// J. Biomech. 41:340-346; Kang L., Galvin A.L., Fisher J., Jin Z. (2009),
// J. Biomech. 42:912-918; Abdelgaied A., Liu F., Brockett C., Jennings L.,
// Fisher J., Jin Z. (2011), J. Biomech. 44:1108-1116.
// Pitfall: constants fitted with one cross-shear convention do not carry
// over to the other; the law records which one it was fitted with.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "damage/cross_shear.h"
#include "damage/law_curve.h"

namespace kneewear {

struct CycleLoading;

/// A wear law: per element e, depth per cycle = factor[e] x integral[e] (m).
class WearLaw {
public:
    virtual ~WearLaw() = default;
    /// Its registered name ("archard-cross-shear", ...).
    virtual std::string getName() const = 0;
    /// Fills `factor` and `integral` (resized to the loading's elements).
    /// Throws std::domain_error for a rate that cannot be true (negative, not finite).
    virtual void calcWearRates(const CycleLoading& loading, std::vector<double>& factor,
                               std::vector<double>& integral) const = 0;
    /// The cross-shear convention it applies (reported in the .vtp).
    virtual CrossShearConvention getCrossShearConvention() const { return CrossShearConvention::WorkWeightedTensor; }
};

/// Each element's cross-shear of one cycle in `convention`.
std::vector<CrossShear> calcCrossShears(const CycleLoading& loading, CrossShearConvention convention);

/// k(CS) [x g(p)] Archard wear. Curves in SI (k in m^3/(N m), p in Pa).
class CrossShearArchardWear : public WearLaw {
public:
    /// Throws std::invalid_argument if a curve is negative on its domain.
    CrossShearArchardWear(LawCurve factorOfCrossShear, std::optional<LawCurve> pressureMultiplier,
                          CrossShearConvention convention);
    std::string getName() const override { return "archard-cross-shear"; }
    void calcWearRates(const CycleLoading&, std::vector<double>& factor, std::vector<double>& integral) const override;
    CrossShearConvention getCrossShearConvention() const override { return m_convention; }

private:
    LawCurve m_k;
    std::optional<LawCurve> m_g;
    CrossShearConvention m_convention;
};

/// C(CS) A S area wear. C dimensionless.
class CrossShearAreaWear : public WearLaw {
public:
    CrossShearAreaWear(LawCurve coefficientOfCrossShear, CrossShearConvention convention);
    std::string getName() const override { return "area-cross-shear"; }
    void calcWearRates(const CycleLoading&, std::vector<double>& factor, std::vector<double>& integral) const override;
    CrossShearConvention getCrossShearConvention() const override { return m_convention; }

private:
    LawCurve m_c;
    CrossShearConvention m_convention;
};

}  // namespace kneewear
