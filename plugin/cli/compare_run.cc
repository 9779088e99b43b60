// `kneewear compare RUN_DIR MEASURED_DIR --out DIR`: a run's prediction
// against what `kneewear measure` found on the tested insert (and, with
// --gravimetric, the weighed wear), as the method's paper compares them: the
// table of depth and area per condyle with errors in % (measure/
// damage_comparison.h), the maps side by side with both maxima and their
// distance, the deviation map and its RMS, the predicted wear volume with its
// +-1 SD band against the weighings. Writes DIR/compare.json, DIR/compare.vtp
// and DIR/compare_maps.png (and DIR/wear_volume_vs_weighed.png).
#include <algorithm>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "common/fnv1a.h"
#include "common/input_error.h"
#include "io/result_files.h"
#include "io/study_section.h"
#include "io/waveforms.h"
#include "machine/knee_study.h"
#include "measure/damage_comparison.h"
#include "measure/gravimetric.h"
#include "measure/run_damage.h"
#include "run/figures.h"
#include "units/units.h"

namespace kneewear::cli {
namespace {

// The measured depths (m) and coverage per element, from measure's table,
// checked to be of this study's insert.
std::pair<std::vector<double>, std::vector<char>> readMeasuredDepths(const std::string& dir, const Study& study,
                                                                     int numElements) {
    const nlohmann::json m = readTableFile(dir + "/measure.json", "measure result", "the folder kneewear measure wrote");
    if (m.value("reference_fnv1a", "") != calcFileFnv1aHex(study.insertMesh))
        throw InputError(dir + "/measure.json", "was measured against " + m.value("reference", std::string("?")) +
                                                    ", not the run's insert " + study.insertMesh + " (their contents differ)",
                         "Measure the scan against the run's insert: kneewear measure --study (the run's study)");
    const WaveformTable t = readWaveformTable(dir + "/measured_elements.csv");
    const std::vector<double>& depth = t.getColumn("measured_depth_mm");
    const std::vector<double>& has = t.getColumn("has_data");
    if (static_cast<int>(depth.size()) != numElements)
        throw InputError(t.source, "has " + std::to_string(depth.size()) + " elements; the insert has " +
                                       std::to_string(numElements),
                         "Measure the scan against the run's insert");
    std::vector<double> d(depth.size());
    std::vector<char> h(depth.size());
    for (size_t e = 0; e < d.size(); ++e) d[e] = metresFromMillimetres(depth[e]), h[e] = has[e] > 0;
    return {d, h};
}

nlohmann::json describeRegion(const RegionComparison& r) {
    const auto measures = [](double depth, double area, double volume) {
        return nlohmann::json{{"damage_depth_mm", millimetresFromMetres(depth)},
                              {"damage_area_mm2", squareMillimetresFromSquareMetres(area)},
                              {"damage_volume_mm3", cubicMillimetresFromCubicMetres(volume)}};
    };
    const auto point = [](const SimTK::Vec3& p) { return nlohmann::json{p[0] * 1e3, p[1] * 1e3, p[2] * 1e3}; };
    return {{"predicted", measures(r.predictedDepth, r.predictedArea, r.predictedVolume)},
            {"measured", measures(r.measuredDepth, r.measuredArea, r.measuredVolume)},
            {"depth_error_percent", r.depthErrorPercent},
            {"area_error_percent", r.areaErrorPercent},
            {"predicted_maximum_mm", point(r.predictedMaximum)},
            {"measured_maximum_mm", point(r.measuredMaximum)},
            {"maxima_distance_mm", millimetresFromMetres(r.maximaDistance)},
            {"deviation_rms_mm", millimetresFromMetres(r.deviationRms)},
            {"elements_compared", r.elementsCompared}};
}

// The predicted wear volume (m^3) at each weighing, linear between the run's
// simulations (from 0 at 0 cycles), with the +-1 SD band of k.
nlohmann::json compareWeighings(const std::string& runDir, const std::vector<WeighedWear>& weighed) {
    const WaveformTable evolution = readWaveformTable(runDir + "/evolution.csv");
    std::vector<double> cycles = {0}, volume = {0};
    for (double c : evolution.getColumn("end_cycles")) cycles.push_back(c);
    for (double v : evolution.getColumn("total_wear_volume_mm3")) volume.push_back(cubicMetresFromCubicMillimetres(v));
    const nlohmann::json summary = readTableFile(runDir + "/summary.json", "run summary", "the folder kneewear run wrote");
    const double k = summary.value("wear_factor_mm3_per_Nm", 0.0), sd = summary.value("wear_factor_sd_mm3_per_Nm", 0.0);
    nlohmann::json out = nlohmann::json::array();
    for (const WeighedWear& w : weighed) {
        if (w.cycles > cycles.back() * (1 + 1e-9)) continue;  // past the run
        const size_t i = std::upper_bound(cycles.begin(), cycles.end(), w.cycles) - cycles.begin();
        const size_t hi = std::min(i, cycles.size() - 1), lo = hi - 1;
        const double f = cycles[hi] > cycles[lo] ? (w.cycles - cycles[lo]) / (cycles[hi] - cycles[lo]) : 1.0;
        const double p = volume[lo] + f * (volume[hi] - volume[lo]);
        nlohmann::json row = {{"cycles_Mc", w.cycles / 1e6},
                              {"weighed_volume_mm3", cubicMillimetresFromCubicMetres(w.meanVolume)},
                              {"weighed_sd_mm3", cubicMillimetresFromCubicMetres(w.sdVolume)},
                              {"inserts", w.inserts},
                              {"predicted_wear_volume_mm3", cubicMillimetresFromCubicMetres(p)},
                              {"error_percent", w.meanVolume > 0 ? 100 * (p - w.meanVolume) / w.meanVolume : 0.0}};
        if (k > 0) row["predicted_band_mm3"] = {cubicMillimetresFromCubicMetres(p * (k - sd) / k),
                                                cubicMillimetresFromCubicMetres(p * (k + sd) / k)};
        out.push_back(row);
    }
    return out;
}

void printComparison(const nlohmann::json& j, const std::vector<std::string>& names, std::ostream& out) {
    out << std::left << std::setw(9) << "region" << std::right << std::setw(26) << "damage depth (mm) p / m"
        << std::setw(10) << "error %" << std::setw(26) << "damage area (mm^2) p / m" << std::setw(10) << "error %"
        << std::setw(18) << "maxima apart mm" << std::setw(16) << "deviation RMS" << '\n'
        << std::fixed;
    for (const std::string& n : names) {
        const nlohmann::json& r = j[n];
        out << std::left << std::setw(9) << n << std::right << std::setprecision(3) << std::setw(13)
            << r["predicted"]["damage_depth_mm"].get<double>() << " / " << std::setw(10)
            << r["measured"]["damage_depth_mm"].get<double>() << std::setprecision(1) << std::setw(10)
            << r["depth_error_percent"].get<double>() << std::setw(13) << r["predicted"]["damage_area_mm2"].get<double>()
            << " / " << std::setw(10) << r["measured"]["damage_area_mm2"].get<double>() << std::setw(10)
            << r["area_error_percent"].get<double>() << std::setprecision(2) << std::setw(18)
            << r["maxima_distance_mm"].get<double>() << std::setprecision(4) << std::setw(16)
            << r["deviation_rms_mm"].get<double>() << '\n';
    }
    for (const nlohmann::json& w : j.value("gravimetric", nlohmann::json::array()))
        out << std::setprecision(2) << "at " << w["cycles_Mc"].get<double>() << " Mc: wear volume predicted "
            << std::setprecision(2) << w["predicted_wear_volume_mm3"].get<double>() << " mm^3, weighed "
            << w["weighed_volume_mm3"].get<double>() << " +- " << w["weighed_sd_mm3"].get<double>() << " mm^3 ("
            << w["inserts"] << " inserts), error " << std::setprecision(1) << w["error_percent"].get<double>() << " %\n";
    out << std::defaultfloat;
}

}  // namespace

int runCompare(const CompareCommand& c, std::ostream& out) {
    const Study study = readStudy(c.study, c.overrides);
    const KneeImplant implant = loadKneeImplant(study);
    const DamageState state = readRunDamage(c.runDir, study, implant);
    const int n = implant.insertInI.getNumElements();
    const auto [measured, hasData] = readMeasuredDepths(c.measuredDir, study, n);
    std::vector<double> predicted(n);
    for (int e = 0; e < n; ++e) predicted[e] = state.getDamageDepth(e);
    const std::vector<RegionComparison> regions =
        compareDamage(implant.insertInI, implant.regions, predicted, measured, hasData, study.detectionThreshold);
    std::vector<std::string> names = implant.regions.names;
    names.push_back("total");
    nlohmann::json j = {{"run", c.runDir},
                        {"measured", c.measuredDir},
                        {"cycles", state.cycles},
                        {"side", study.side},
                        {"detection_threshold_mm", millimetresFromMetres(study.detectionThreshold)},
                        {"assumption", "the prediction assumes no creep recovers between unloading and scanning "
                                       "(docs/method.md section 8, assumption 4): a scan taken after recovery shows "
                                       "less damage than predicted"}};
    for (size_t k = 0; k < names.size(); ++k) j[names[k]] = describeRegion(regions[k]);
    if (!c.gravimetric.empty()) j["gravimetric"] = compareWeighings(c.runDir, readWeighedWear(c.gravimetric, study.density));
    std::filesystem::create_directories(c.outDir);
    writeTextFile(c.outDir + "/compare.json", j.dump(2) + "\n");
    std::vector<double> p(n), m(n), deviation(n), has(n);
    for (int e = 0; e < n; ++e) {
        p[e] = millimetresFromMetres(predicted[e]);
        m[e] = millimetresFromMetres(measured[e]);
        deviation[e] = hasData[e] ? m[e] - p[e] : 0.0;
        has[e] = hasData[e];
    }
    writeVtp(c.outDir + "/compare.vtp", implant.insertInI,
             {{"predicted_depth_mm", p}, {"measured_depth_mm", m}, {"deviation_mm", deviation}, {"has_data", has}});
    if (c.json) out << j.dump(2) << '\n';
    else {
        out << "kneewear compare: " << c.runDir << " (predicted, p) against " << c.measuredDir << " (measured, m)\n";
        printComparison(j, names, out);
        out << "note: " << j["assumption"].get<std::string>() << "\nresults in " << c.outDir << '\n';
    }
    if (!c.skipFigures) makeFigures("plot_compare.py", c.outDir);
    return 0;
}

}  // namespace kneewear::cli
