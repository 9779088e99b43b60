// `kneewear measure --scan WORN --out DIR`: damage measured from a scanned
// insert as a run reports its prediction (measure/scan_measure.h), on the
// study's insert (its implant.insert placed by insert_frame, or --reference)
// split into its medial and lateral condyles. Writes DIR/measure.json (the
// measures under summary.json's names, the registration, the warnings),
// DIR/measured.vtp (per element measured_depth_mm, has_data,
// footprint_points), DIR/measured_elements.csv (the same per element, for
// kneewear compare) and DIR/measured_map.png.
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli/commands.h"
#include "common/fnv1a.h"
#include "common/input_error.h"
#include "common/message_text.h"
#include "io/result_files.h"
#include "machine/knee_study.h"
#include "measure/scan_measure.h"
#include "measure/scan_points.h"
#include "mesh/placement.h"
#include "run/figures.h"
#include "units/units.h"

namespace kneewear::cli {
namespace {

// One 0-based element index per line ('#' comments): the elements known to be unworn.
std::vector<char> readElementMask(const std::string& path, int numElements) {
    std::ifstream in(path);
    if (!in) throw InputError(path, "cannot be opened for reading", "Check the path");
    std::vector<char> mask(numElements, 0);
    int lineNumber = 0, count = 0;
    for (std::string line; std::getline(in, line);) {
        ++lineNumber;
        if (const size_t hash = line.find('#'); hash != std::string::npos) line.resize(hash);
        std::istringstream row(line);
        long e;
        if (!(row >> e)) continue;
        if (e < 0 || e >= numElements)
            throw InputError(path + ":" + std::to_string(lineNumber),
                             "element " + std::to_string(e) + " is not one of the reference's 0 to " +
                                 std::to_string(numElements - 1),
                             "List the reference insert's element indices (0-based, as in the run's .vtp)");
        count += !mask[e];
        mask[e] = 1;
    }
    if (count == 0) throw InputError(path, "lists no element", "One 0-based element index per line");
    return mask;
}

nlohmann::json describeMeasures(const ScanMeasure& m, size_t k) {
    const DamageMeasures& d = m.measures[k];
    return {{"damage_depth_mm", millimetresFromMetres(d.damageDepth)},
            {"damage_area_mm2", squareMillimetresFromSquareMetres(d.damageArea)},
            {"damage_volume_mm3", cubicMillimetresFromCubicMetres(d.damageVolume)},
            {"elements_with_data", m.elementsWithData[k]},
            {"elements", m.elements[k]}};
}

nlohmann::json describeRegistration(const ScanRegistration& r) {
    const SimTK::Vec3 a = r.X_RS.R().convertRotationToBodyFixedXYZ() * (180 / SimTK::Pi), p = r.X_RS.p() * 1e3;
    return {{"start", r.start},
            {"rms_unworn_mm", millimetresFromMetres(r.rmsUnworn)},
            {"condition_number", r.conditionNumber},
            {"iterations", r.iterations},
            {"points", r.numPoints},
            {"points_used", r.numUsed},
            {"points_in_scars", r.numDeep},
            {"points_on_other_surfaces", r.numOtherSurface},
            {"scan_in_reference", {{"rotation_deg", {a[0], a[1], a[2]}}, {"translation_mm", {p[0], p[1], p[2]}}}}};
}

}  // namespace

int runMeasure(const MeasureCommand& c, std::ostream& out) {
    std::vector<std::string> overrides = c.overrides;
    if (!c.reference.empty()) overrides.push_back("implant.insert=" + std::filesystem::absolute(c.reference).string());
    const Study study = readStudy(c.study, overrides);
    checkStudyInputFile(study, "implant.insert", study.insertMesh);
    const SurfaceMesh reference = loadPlacedSurfaceMesh(study.insertMesh, study.insertPlacement);
    const ContactRegions regions = makeCondyleRegions(study, reference);
    // The scan in the insert file's frame and unit (as a CMM aligned to its CAD writes it), moved into the
    // insert's frame; sampled (a mesh) at half the reference's median element size.
    std::vector<double> areas = reference.areas;
    std::nth_element(areas.begin(), areas.begin() + areas.size() / 2, areas.end());
    const LengthUnit unit = c.scanUnit.empty() ? study.insertPlacement.unit : parseLengthUnit(c.scanUnit, "--scan-unit");
    ScanPoints scan = loadScanPoints(c.scan, unit, 0.5 * std::sqrt(2 * areas[areas.size() / 2]));
    for (SimTK::Vec3& p : scan.points) p = study.insertPlacement.X_CM * p;
    ScanMeasureOptions options;
    options.detectionThreshold = study.detectionThreshold;
    if (!c.unwornElements.empty()) options.registration.unwornMask = readElementMask(c.unwornElements, reference.getNumElements());
    ScanMeasure m;
    try {
        m = measureScan(reference, regions, scan.points, options);
    } catch (const std::invalid_argument& e) {
        throw InputError(c.scan, e.what(), "Check --scan-unit and that the scan is of " + study.insertMesh);
    }
    std::filesystem::create_directories(c.outDir);
    std::vector<NamedColumn> cells;
    std::vector<double> depthMm(m.depths.depth), hasData(m.depths.hasData.begin(), m.depths.hasData.end()),
        points(m.depths.numPoints.begin(), m.depths.numPoints.end());
    for (double& d : depthMm) d = millimetresFromMetres(d);
    cells.emplace_back("measured_depth_mm", std::move(depthMm));
    cells.emplace_back("has_data", std::move(hasData));
    cells.emplace_back("footprint_points", std::move(points));
    writeVtp(c.outDir + "/measured.vtp", reference, cells);
    std::ostringstream table;  // for kneewear compare
    table << "element,measured_depth_mm,has_data\n" << std::setprecision(10);
    for (int e = 0; e < reference.getNumElements(); ++e)
        table << e << ',' << millimetresFromMetres(m.depths.depth[e]) << ',' << int(m.depths.hasData[e]) << '\n';
    writeTextFile(c.outDir + "/measured_elements.csv", table.str());

    nlohmann::json j = {{"reference", study.insertMesh},
                        {"reference_fnv1a", calcFileFnv1aHex(study.insertMesh)},
                        {"scan", c.scan},
                        {"scan_points", scan.points.size()},
                        {"scan_is_mesh", scan.fromMesh},
                        {"side", study.side},
                        {"detection_threshold_mm", millimetresFromMetres(study.detectionThreshold)},
                        {"footprint_radius_mm", millimetresFromMetres(m.depths.footprintRadius)},
                        {"registration", describeRegistration(m.registration)},
                        {"assumption", "a scan measures wear and the creep not recovered before scanning; kneewear's "
                                       "prediction assumes none recovers (docs/method.md section 8, assumption 4)"},
                        {"warnings", m.registration.warnings}};
    for (size_t k = 0; k <= regions.names.size(); ++k)
        j[k < regions.names.size() ? regions.names[k] : "total"] = describeMeasures(m, k);
    writeTextFile(c.outDir + "/measure.json", j.dump(2) + "\n");
    if (c.json) out << j.dump(2) << '\n';
    else {
        out << "kneewear measure: " << c.scan << " against " << study.insertMesh << "\nregistered from '"
            << m.registration.start << "' to " << formatForMessage(millimetresFromMetres(m.registration.rmsUnworn))
            << " mm RMS on " << m.registration.numUsed << " of " << m.registration.numPoints
            << " points (condition number " << formatForMessage(m.registration.conditionNumber) << ")\n";
        for (size_t k = 0; k <= regions.names.size(); ++k) {
            const nlohmann::json& r = j[k < regions.names.size() ? regions.names[k] : "total"];
            out << (k < regions.names.size() ? regions.names[k] : "total") << ": damage depth "
                << r["damage_depth_mm"].get<double>() << " mm, area " << r["damage_area_mm2"].get<double>()
                << " mm^2, volume " << r["damage_volume_mm3"].get<double>() << " mm^3 (" << r["elements_with_data"]
                << " of " << r["elements"] << " elements scanned)\n";
        }
        for (const std::string& w : m.registration.warnings) out << "warning: " << w << '\n';
        out << "results in " << c.outDir << '\n';
    }
    if (!c.skipFigures) makeFigures("plot_measure.py", c.outDir);
    return 0;
}

}  // namespace kneewear::cli
