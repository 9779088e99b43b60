// `kneewear calibrate wear CALIBRATION.toml`: fits a cross-shear wear law's
// constants to pin-on-plate volume losses (calibration/wear_calibration.h),
// each test predicted by the study's rig (rigs/pin_on_plate), and writes the
// law as a [wear] section ready for a study.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "calibration/wear_calibration.h"
#include "cli/commands.h"
#include "common/input_error.h"
#include "io/study_section.h"
#include "registry.h"
#include "units/units.h"

namespace kneewear::cli {
namespace {

struct LawFields {
    std::string y, unit;  // the curve's value field and its unit suffix (law_registry.cc)
    double toFile;        // SI -> the file's unit
};

std::string formatNumber(double x) {
    std::ostringstream s;
    s << std::setprecision(6) << x;
    std::string t = s.str();
    if (t.find_first_of(".en") == std::string::npos) t += ".0";  // a TOML float
    return t;
}

// The fitted curve's fields as law_registry.cc reads them, each with its SE.
std::string describeCurveToml(const CalibrationFit& fit, LawCurve::Form form, const LawFields& f,
                              const std::vector<double>& nodes) {
    std::ostringstream out;
    out << "form = \"" << getName(form) << "\"\n";
    auto line = [&](const std::string& key, double value, double se, double toFile) {
        out << key << " = " << formatNumber(value * toFile) << "   # +- " << formatNumber(se * toFile) << " (1 SE)\n";
    };
    const std::vector<double>& v = fit.values;
    const std::vector<double>& se = fit.standardErrors;
    switch (form) {
    case LawCurve::Form::Linear:
        line(f.y + "_at_zero" + f.unit, v[0], se[0], f.toFile);
        line(f.y + "_slope" + f.unit, v[1], se[1], f.toFile);
        break;
    case LawCurve::Form::Power:
        line(f.y + "_coefficient" + f.unit, v[0], se[0], f.toFile);
        line("exponent", v[1], se[1], 1);
        break;
    case LawCurve::Form::Saturating:
        line(f.y + "_at_zero" + f.unit, v[0], se[0], f.toFile);
        line(f.y + "_saturated" + f.unit, v[1], se[1], f.toFile);
        line("cross_shear_scale", v[2], se[2], 1);
        break;
    case LawCurve::Form::Table: {
        out << "cross_shear = [";
        for (size_t j = 0; j < nodes.size(); ++j) out << (j ? ", " : "") << formatNumber(nodes[j]);
        out << "]\n" << f.y << f.unit << " = [";
        for (size_t j = 0; j < v.size(); ++j) out << (j ? ", " : "") << formatNumber(v[j] * f.toFile);
        out << "]\n# 1 SE each: [";
        for (size_t j = 0; j < se.size(); ++j) out << (j ? ", " : "") << formatNumber(se[j] * f.toFile);
        out << "]\n";
        break;
    }
    }
    return out.str();
}

}  // namespace

int runWearCalibration(const std::string& path, const std::string& outFile, std::ostream& out) {
    namespace fs = std::filesystem;
    const nlohmann::json root = readTableFile(path, "calibration", "rigs/pin_on_plate/calibration_example.toml");
    StudySection top(root, "", path);
    const fs::path dir = fs::absolute(path).parent_path();
    const std::string base = (dir / top.text("base", "")).lexically_normal().string();
    if (top.text("base", "").empty())
        throw InputError(path, "field 'base' is required", "Name the pin-on-plate study the tests vary");
    const std::string law = top.text("law", "archard-cross-shear", {"archard-cross-shear", "area-cross-shear"});
    const std::string formName = top.text("form", "linear", {"linear", "power", "saturating", "table"});
    const LawCurve::Form form = formName == "table"        ? LawCurve::Form::Table
                                : formName == "power"      ? LawCurve::Form::Power
                                : formName == "saturating" ? LawCurve::Form::Saturating
                                                           : LawCurve::Form::Linear;
    const std::vector<double> nodes = top.numbers("cross_shear_nodes", 0, 0.5);
    if (form == LawCurve::Form::Table && nodes.size() < 2)
        throw InputError(path, "field 'cross_shear_nodes' needs >= 2 ascending values for form 'table'",
                         "e.g. cross_shear_nodes = [0.0, 0.1, 0.3, 0.5]");
    const std::string convention = top.text("cross_shear_convention", "work-weighted-tensor",
                                            {"work-weighted-tensor", "distance-split"});
    const double density =
        kilogramsPerCubicMetreFromGramsPerCubicCentimetre(top.number("density_g_per_cm3", 0.943, 0.1, 10));
    const bool areaLaw = law == "area-cross-shear";
    const nlohmann::json testsJ = top.sub("test");
    if (!testsJ.is_array() || testsJ.empty())
        throw InputError(path, "field 'test' is missing or not an array of tables", "Add [[test]] tables, one per test");
    top.rejectUnknown();

    std::vector<CalibrationTest> tests;
    const CrossShearConvention crossShear = parseCrossShearConvention(convention);
    for (size_t i = 0; i < testsJ.size(); ++i) {
        StudySection t(testsJ[i], "test[" + std::to_string(i) + "]", path);
        const std::string name = t.text("name", "test " + std::to_string(i + 1));
        const Study study = readStudy(base, t.texts("set"));
        const double km = t.number("sliding_distance_km", 0, 0, 1e9), mc = t.number("cycles_Mc", 0, 0, 1e9);
        if ((km > 0) == (mc > 0))
            throw InputError(path, "test '" + name + "' needs exactly one of sliding_distance_km and cycles_Mc",
                             "Give the test's length");
        const double mm3 = t.number("volume_loss_mm3", 0, 0, 1e9), mg = t.number("mass_loss_mg", 0, 0, 1e9);
        if ((mm3 > 0) == (mg > 0))
            throw InputError(path, "test '" + name + "' needs exactly one of volume_loss_mm3 and mass_loss_mg",
                             "Give the measured loss (mass is divided by density_g_per_cm3)");
        const double volume = mm3 > 0 ? mm3 * 1e-9 : mg * 1e-6 / density;  // m^3 (mg -> kg / (kg/m^3))
        t.rejectUnknown();
        const std::unique_ptr<Rig> rig = makeRig(study);
        CalibrationTest test = calcCalibrationTest(*rig, study.framesPerCycle, crossShear, areaLaw, 0, volume);
        // A length in km becomes cycles at the face's area-weighted sliding distance per cycle.
        double slid = 0, area = 0;
        for (size_t e = 0; e < test.area.size(); ++e) slid += test.area[e] * test.slidingDistance[e], area += test.area[e];
        test.cycles = mc > 0 ? mc * 1e6 : km * 1e3 / (slid / area);
        test.name = name;
        tests.push_back(std::move(test));
    }
    CalibrationFit fit;
    try {
        fit = fitWearCurve(form, tests, nodes);
    } catch (const std::invalid_argument& e) {
        throw InputError(path, e.what(), "Add tests of other paths (cross-shear) or use a form with fewer constants");
    }

    const LawFields fields = areaLaw ? LawFields{"coefficient", "", 1.0}
                                     : LawFields{"factor", "_mm3_per_Nm", wearFactorMm3PerNmFromSi(1.0)};
    out << "kneewear calibrate wear: " << path << "\n" << law << ", " << formName << " in CS (" << convention
        << "), " << tests.size() << " tests, " << fit.iterations << " iterations\n\n";
    out << std::left << std::setw(24) << "test" << std::right << std::setw(14) << "cross_shear" << std::setw(12)
        << "cycles_Mc" << std::setw(16) << "measured_mm3" << std::setw(17) << "predicted_mm3" << std::setw(14)
        << "residual_pct" << '\n';
    for (size_t i = 0; i < tests.size(); ++i) {
        double w = 0, cs = 0;
        for (size_t e = 0; e < tests[i].area.size(); ++e)
            w += tests[i].area[e] * tests[i].integral[e], cs += tests[i].area[e] * tests[i].integral[e] * tests[i].crossShear[e];
        out << std::left << std::setw(24) << tests[i].name << std::right << std::fixed << std::setprecision(4)
            << std::setw(14) << (w > 0 ? cs / w : 0) << std::setw(12) << tests[i].cycles / 1e6 << std::setw(16)
            << tests[i].measuredVolume * 1e9 << std::setw(17) << fit.predictedVolume[i] * 1e9 << std::setw(14)
            << std::setprecision(2) << 100 * (fit.predictedVolume[i] / tests[i].measuredVolume - 1) << '\n';
    }
    out.unsetf(std::ios::fixed);
    const std::string curve = describeCurveToml(fit, form, fields, nodes);
    std::ostringstream toml;
    toml << "# Fitted by kneewear calibrate wear from " << path << " (" << tests.size()
         << " tests; residual SD " << formatNumber(fit.residualStandardDeviation * 1e9) << " mm^3)\n"
         << "[wear]\nlaw = \"" << law << "\"\ncross_shear_convention = \"" << convention << "\"\n\n[wear."
         << (areaLaw ? "coefficient_of_cross_shear" : "factor_of_cross_shear") << "]\n"
         << curve;
    out << "\n" << toml.str();
    std::ofstream file(outFile);
    if (!(file << toml.str()))
        throw std::runtime_error("kneewear calibrate wear: cannot write " + outFile);
    out << "\nwrote " << outFile << "\n";
    return 0;
}

}  // namespace kneewear::cli
