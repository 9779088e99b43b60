#include "io/law_registry.h"

#include <limits>
#include <set>
#include <stdexcept>

#include "common/input_error.h"
#include "units/units.h"

namespace kneewear {

using nlohmann::json;

namespace {

constexpr double kHuge = std::numeric_limits<double>::max();

// How a curve's fields are named and scaled: x and y keys with their unit
// suffixes, and the factor from the file's unit to SI.
struct CurveAxes {
    std::string x, xUnit;
    double xToSi;
    std::string y, yUnit;
    double yToSi;
    std::set<std::string> forms;
    double xMin, xMax;  // the domain the curve must be a rate on (SI)
};

// A LawCurve from the sub-table `key` of `parent`, e.g. [wear.factor_of_cross_shear]:
//   table       <x><xUnit> = [...], <y><yUnit> = [...]
//   linear      <y>_at_zero<yUnit>, <y>_slope<yUnit>        y = a + b x
//   power       <y>_coefficient<yUnit> (1 for a dimensional x unless given), exponent
//               [, reference_<x><xUnit> for a dimensional x]
//   saturating  <y>_at_zero<yUnit>, <y>_saturated<yUnit>, <x>_scale<xUnit>
LawCurve readCurve(StudySection& parent, const std::string& key, const CurveAxes& axes, json& fields) {
    const json table = parent.sub(key);
    if (table.is_null())
        throw InputError(parent.getFile(), "table '" + parent.path(key) + "' is required by the law",
                         "Give its form and constants (README: wear laws)");
    StudySection sec(table, parent.path(key), parent.getFile());
    LawCurve curve;
    const std::string form = sec.requiredText("form", axes.forms, "by every curve");
    json out = {{"form", form}};
    const std::string yK = axes.y + axes.yUnit, why = "by form '" + form + "'";
    auto number = [&](const std::string& k, double toSi, double min = -kHuge) {
        const double v = sec.requiredNumber(k, min, kHuge, why);
        out[k] = v;
        return v * toSi;
    };
    if (form == "table") {
        const std::string xK = axes.x + axes.xUnit;
        const std::vector<double> x = sec.numbers(xK, -kHuge, kHuge), y = sec.numbers(yK, 0, kHuge);
        sec.require(xK, why);
        sec.require(yK, why);
        out[xK] = x, out[yK] = y;
        curve.form = LawCurve::Form::Table;
        for (double v : x) curve.x.push_back(v * axes.xToSi);
        for (double v : y) curve.y.push_back(v * axes.yToSi);
    } else if (form == "linear") {
        curve.form = LawCurve::Form::Linear;
        curve.a = number(axes.y + "_at_zero" + axes.yUnit, axes.yToSi);
        curve.b = number(axes.y + "_slope" + axes.yUnit, axes.yToSi / axes.xToSi);
    } else if (form == "power") {
        curve.form = LawCurve::Form::Power;
        // A multiplier of a dimensional x is 1 at its reference unless given.
        const std::string coefficient = axes.y + "_coefficient" + axes.yUnit;
        curve.a = axes.xUnit.empty() || !sec.sub(coefficient).is_null() ? number(coefficient, axes.yToSi, 0) : 1;
        out[coefficient] = curve.a / axes.yToSi;
        curve.b = number("exponent", 1);
        curve.xRef = axes.xUnit.empty() ? 1 : number("reference_" + axes.x + axes.xUnit, axes.xToSi, 0);
    } else {
        curve.form = LawCurve::Form::Saturating;
        curve.a = number(axes.y + "_at_zero" + axes.yUnit, axes.yToSi, 0);
        curve.c = number(axes.y + "_saturated" + axes.yUnit, axes.yToSi, 0);
        curve.s = number(axes.x + "_scale" + axes.xUnit, axes.xToSi, 0);
    }
    try {
        curve.validate(parent.path(key), axes.xMin, axes.xMax);
    } catch (const std::invalid_argument& e) {
        throw InputError(parent.getFile(), e.what(), "Give a curve that is a rate (>= 0) on its whole domain");
    }
    sec.rejectUnknown();
    fields[key] = out;
    return curve;
}

const CurveAxes kFactorOfCrossShear{"cross_shear", "", 1, "factor", "_mm3_per_Nm", wearFactorSiFromMm3PerNm(1),
                                    {"table", "linear", "power", "saturating"}, 0, 0.5};
const CurveAxes kCoefficientOfCrossShear{"cross_shear", "", 1, "coefficient", "", 1,
                                         {"table", "linear", "power", "saturating"}, 0, 0.5};
const CurveAxes kPressureMultiplier{"pressure", "_MPa", pascalsFromMegapascals(1), "multiplier", "", 1,
                                    {"table", "power"}, 1, 1e9};

CrossShearConvention readConvention(StudySection& wear, json& fields) {
    const std::string name = wear.text("cross_shear_convention", "work-weighted-tensor",
                                       {"work-weighted-tensor", "distance-split"});
    fields["cross_shear_convention"] = name;
    return parseCrossShearConvention(name);
}

// Physical ranges of the constants a study may give (plugin/damage/README.md,
// "Allowed ranges"): beyond them no UHMWPE behaves so, and the damage
// would run past what the evolution's root finding can bracket.
// Archard k: UHMWPE on CoCr measures 1e-7 to 1e-5 mm^3/(N m) in pin-on-plate
// tests (docs/method.md E4's 2.59e-7 among them); 1e-4 leaves ten times the top.
constexpr double kMaxArchardFactorMm3PerNm = 1e-4;
// Lee-Pienkowski C1, C2 (per MPa): the fit's 3.491e-3 and 7.966e-4 (E5); a
// creep compliance of 0.01 per MPa (a long-time modulus of 100 MPa, a fifth
// of UHMWPE's 463) bounds C1, half of it the slope per decade.
constexpr double kMaxCreepC1PerMpa = 1e-2, kMaxCreepC2PerMpa = 5e-3;

std::vector<DamageLawType>& wearTypes() {
    static std::vector<DamageLawType> types{
        {"archard", "Archard1953Wear: depth = k sum p |v| dt, constant k (factor_mm3_per_Nm) from pin-on-plate tests",
         [](StudySection& wear, DamageLaws& laws) {
             const double k = wear.number("factor_mm3_per_Nm", 2.59e-7, 0, kMaxArchardFactorMm3PerNm);
             laws.wearFactor = wearFactorSiFromMm3PerNm(k);
             return json{{"factor_mm3_per_Nm", k}};
         }},
        {"archard-cross-shear",
         "depth = k(CS) sum g(p) p |v| dt ([wear.factor_of_cross_shear], optional [wear.pressure_multiplier]), "
         "constants fitted to pin-on-plate tests of several paths (kneewear calibrate wear)",
         [](StudySection& wear, DamageLaws& laws) {
             json fields;
             const CrossShearConvention convention = readConvention(wear, fields);
             const LawCurve k = readCurve(wear, "factor_of_cross_shear", kFactorOfCrossShear, fields);
             std::optional<LawCurve> g;
             if (!wear.sub("pressure_multiplier").is_null())
                 g = readCurve(wear, "pressure_multiplier", kPressureMultiplier, fields);
             laws.wearLaw = std::make_shared<CrossShearArchardWear>(k, g, convention);
             return fields;
         }},
        {"area-cross-shear",
         "depth = C(CS) sum_{in contact} |v| dt, i.e. V = C A S ([wear.coefficient_of_cross_shear], "
         "dimensionless), independent of pressure; constants from pin-on-plate tests",
         [](StudySection& wear, DamageLaws& laws) {
             json fields;
             const CrossShearConvention convention = readConvention(wear, fields);
             const LawCurve c = readCurve(wear, "coefficient_of_cross_shear", kCoefficientOfCrossShear, fields);
             laws.wearLaw = std::make_shared<CrossShearAreaWear>(c, convention);
             return fields;
         }},
    };
    return types;
}

std::vector<DamageLawType>& creepTypes() {
    static std::vector<DamageLawType> types{
        {"lee-pienkowski",
         "LeePienkowskiCreep: eps = max(0, C1 + C2 log10(t / t_ref)) pbar; the fit's constants unless given",
         [](StudySection& creep, DamageLaws& laws) {
             const LeePienkowskiCreep fit;
             // The file's constants are per MPa: C (1/Pa) = C (1/MPa) / 1e6.
             const double perMpa = pascalsFromMegapascals(1);
             const double c1 = creep.number("c1_per_MPa", fit.c1 * perMpa, -kMaxCreepC1PerMpa, kMaxCreepC1PerMpa);
             const double c2 = creep.number("c2_per_MPa", fit.c2 * perMpa, -kMaxCreepC2PerMpa, kMaxCreepC2PerMpa);
             const double tRef = creep.number("reference_time_s", fit.referenceTime, 1e-9, kHuge);
             laws.creep = {c1 / perMpa, c2 / perMpa, tRef};
             return json{{"c1_per_MPa", c1}, {"c2_per_MPa", c2}, {"reference_time_s", tRef}};
         }},
        {"table",
         "measured strain against time and pressure (time_s, pressure_MPa, strain[time][pressure]), "
         "log-linear in time",
         [](StudySection& creep, DamageLaws& laws) {
             TabulatedCreep table;
             table.time = creep.numbers("time_s", 0, kHuge);
             const std::vector<double> pressureMpa = creep.numbers("pressure_MPa", 0, kHuge);
             for (double p : pressureMpa) table.pressure.push_back(pascalsFromMegapascals(p));
             table.strain = creep.numberRows("strain", 0, 1);
             try {
                 table.validate();
             } catch (const std::invalid_argument& e) {
                 throw InputError(creep.getFile(), std::string("[creep] law 'table': ") + e.what(),
                                  "Give time_s and pressure_MPa ascending and one strain row per time");
             }
             laws.creepTable = table;
             return json{{"time_s", table.time}, {"pressure_MPa", pressureMpa}, {"strain", table.strain}};
         }},
    };
    return types;
}

void addType(std::vector<DamageLawType>& types, DamageLawType type, const char* what) {
    if (type.name.empty() || !type.read)
        throw std::invalid_argument(std::string(what) + ": a law needs a name and a reader");
    for (const DamageLawType& t : types)
        if (t.name == type.name) throw std::invalid_argument(std::string(what) + ": law '" + type.name + "' is taken");
    types.push_back(std::move(type));
}

json readLaw(StudySection& section, DamageLaws& laws, const std::vector<DamageLawType>& types,
             const std::string& fallback) {
    std::set<std::string> names;
    for (const DamageLawType& t : types) names.insert(t.name);
    const std::string name = section.text("law", fallback, names);
    for (const DamageLawType& t : types)
        if (t.name == name) {
            json fields = t.read(section, laws);
            fields["law"] = name;
            return fields;
        }
    return {};
}

}  // namespace

void addWearLawType(DamageLawType type) { addType(wearTypes(), std::move(type), "addWearLawType()"); }
void addCreepLawType(DamageLawType type) { addType(creepTypes(), std::move(type), "addCreepLawType()"); }

json readWearLaw(StudySection& wear, DamageLaws& laws) { return readLaw(wear, laws, wearTypes(), "archard"); }
json readCreepLaw(StudySection& creep, DamageLaws& laws) {
    return readLaw(creep, laws, creepTypes(), "lee-pienkowski");
}

}  // namespace kneewear
