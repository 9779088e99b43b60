// Cylinder-on-plate validation sweep (docs/method.md section 6): fixed and
// variable evolution criteria against the closed form A1-A6.
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "run/figures.h"
#include "common/input_error.h"
#include "cylinder/cylinder_validation.h"

namespace kneewear::cli {

namespace {

void writeOutputs(const std::string& dir, const std::vector<CylinderRun>& runs,
                  const CylinderSweepOptions& options) {
    namespace fs = std::filesystem;
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) throw InputError(dir, "output folder cannot be created: " + ec.message(), "Choose a writable --out folder");
    const CylinderOnPlateSpec spec;
    const CylinderWearInputs inputs = makeCylinderWearInputs(spec, getCylinderValidationWearFactor());

    std::ofstream history(dir + "/cylinder_history.csv");
    history << "method,criterion,cycles,wear_depth_mm,wear_area_mm2,wear_volume_mm3\n";
    for (int i = 0; i <= 200; ++i) {
        const double N = options.totalCycles * i / 200;
        const CylinderWearSolution s = calcCylinderWearClosedForm(inputs, N);
        history << "analytical,-," << N << ',' << s.wearDepth * 1e3 << ',' << s.wearArea * 1e6 << ','
                << s.wearVolume * 1e9 << '\n';
    }
    for (const CylinderRun& r : runs) {
        history << getName(r.rule.method) << ',' << describeCriterion(r.rule) << ",0,0,0,0\n";
        for (const StepRecord& st : r.result.steps) {
            const DamageMeasures& m = st.measures.back();
            history << getName(r.rule.method) << ',' << describeCriterion(r.rule) << ','
                    << st.startCycles + st.cycles << ',' << m.wearDepth * 1e3 << ','
                    << m.wearArea * 1e6 << ',' << m.wearVolume * 1e9 << '\n';
        }
    }
    std::ofstream profiles(dir + "/cylinder_profiles.csv");
    profiles << "method,criterion,x_mm,wear_depth_mm\n";
    for (const CylinderRun& r : runs)
        for (const auto& [x, depth] : r.profile)
            profiles << getName(r.rule.method) << ',' << describeCriterion(r.rule) << ',' << x * 1e3
                     << ',' << depth * 1e3 << '\n';
    const CylinderWearSolution final = calcCylinderWearClosedForm(inputs, options.totalCycles);
    profiles << "analytical,-,worn_radius_mm=" << final.wornRadius * 1e3
             << ",half_width_mm=" << final.halfWidth * 1e3 << '\n';
    history.close();  // the last buffered bytes are written here: check after
    profiles.close();
    if (!history || !profiles)
        throw InputError(dir, "cannot write the validation CSV files (disk full?)", "Check the folder is writable");
}

}  // namespace

int runCylinderValidation(bool json, const std::string& outDir, std::ostream& out) {
    const auto start = std::chrono::steady_clock::now();
    std::vector<EvolutionRule> rules;
    for (double mc : {5.0, 2.5, 1.0, 0.5, 0.25, 0.1})
        rules.push_back({EvolutionRule::Method::Fixed, mc * 1e6, 0});
    for (double pct : {5.0, 2.5, 1.0, 0.5, 0.25, 0.1})
        rules.push_back({EvolutionRule::Method::Variable, 0, pct / 100});
    const CylinderSweepOptions options;
    const std::vector<CylinderRun> runs = runCylinderSweep(rules, options, 2);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    int failed = 0;
    for (const CylinderRun& r : runs) failed += !findCylinderBoundsMissed(r).empty();
    const auto verdict = [](const CylinderRun& r) {
        std::string text;
        for (const std::string& m : findCylinderBoundsMissed(r)) text += (text.empty() ? "fail: " : "; ") + m;
        return text.empty() ? std::string("pass") : text;
    };
    if (json) {
        nlohmann::json rows = nlohmann::json::array();
        for (const CylinderRun& r : runs)
            rows.push_back({{"verdict", verdict(r)},
                            {"method", getName(r.rule.method)},
                            {"criterion", describeCriterion(r.rule)},
                            {"simulations", r.result.steps.size()},
                            {"depth_rms_pct", r.depthRmsPct},
                            {"area_rms_pct", r.areaRmsPct},
                            {"volume_rms_pct", r.volumeRmsPct},
                            {"depth_final_pct", r.depthFinalPct},
                            {"area_final_pct", r.areaFinalPct}});
        out << nlohmann::json{{"runs", rows}, {"passed", failed == 0}, {"wall_seconds", wall}}.dump(1) << '\n';
    } else {
        out << "kneewear validate cylinder: R_c 40 mm, F 1000 N, k 1e-7 mm^3/(N m), plate 40 x 20 x 10 mm, "
               "400 x 1 cells, 5 Mc, no creep; errors against A1-A6 at 1..5 Mc\n"
            << std::left << std::setw(10) << "method" << std::setw(11) << "criterion" << std::right
            << std::setw(12) << "simulations" << std::setw(15) << "depth_rms_pct" << std::setw(14)
            << "area_rms_pct" << std::setw(16) << "volume_rms_pct" << std::setw(17)
            << "depth_final_pct" << std::setw(16) << "area_final_pct" << "  verdict\n";
        for (const CylinderRun& r : runs)
            out << std::left << std::setw(10) << getName(r.rule.method) << std::setw(11)
                << describeCriterion(r.rule) << std::right << std::setw(12) << r.result.steps.size()
                << std::fixed << std::setprecision(3) << std::setw(15) << r.depthRmsPct
                << std::setw(14) << r.areaRmsPct << std::setw(16) << std::setprecision(5)
                << r.volumeRmsPct << std::setprecision(3) << std::setw(17) << r.depthFinalPct
                << std::setw(16) << r.areaFinalPct << std::defaultfloat << "  " << verdict(r) << '\n';
        out << "wall time " << std::setprecision(3) << wall << " s (2 threads)\n"
            << (failed == 0 ? "PASS" : "FAIL") << ": " << runs.size() - failed << " of " << runs.size()
            << " runs within their bounds (volume rms <= 0.01 % for all; depth and area rms <= 5 % for fixed <= "
               "0.25 Mc and variable <= 0.5 %)\n";
    }
    if (!outDir.empty()) {
        writeOutputs(outDir, runs, options);
        makeFigures("plot_cylinder.py", outDir);
    }
    return failed == 0 ? 0 : 1;
}

}  // namespace kneewear::cli
