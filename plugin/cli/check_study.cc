// `kneewear check`: the study's rig made, its static pose solved and
// reported (run/study_check.h), without running cycles.
#include <chrono>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "cli/commands.h"
#include "registry.h"
#include "run/study_check.h"

namespace kneewear::cli {

namespace {

// `reported`: set once the report is printed (a failure after it, no static
// pose, is in the report itself).
int runCheckReport(const std::string& studyPath, const std::vector<std::string>& overrides, const std::string& outDir,
                   bool json, bool skipFigure, const PluginOptions& plugins, std::ostream& out, bool& reported) {
    const auto start = std::chrono::steady_clock::now();
    const Study study = readStudy(studyPath, overrides);
    loadPluginsOf(study, plugins);
    std::vector<std::string> warnings;
    const std::unique_ptr<Rig> rig = makeRig(study, &warnings);
    const StudyCheck check = checkStudy(study, *rig, warnings, outDir, skipFigure, start);
    if (json) {
        out << describeStudyCheck(check) << '\n';
    } else {
        out << "kneewear check " << studyPath << " (" << check.wallSeconds << " s)\n";
        out << "thickness (mm): min " << check.thicknessMin * 1e3 << ", median " << check.thicknessMedian * 1e3
            << ", max " << check.thicknessMax * 1e3 << '\n';
        if (const auto& a = check.givenFlexionAxis)
            out << "flexion axis given, in the femoral file's axes (mm): through [" << a->point[0] * 1e3 << ", "
                << a->point[1] * 1e3 << ", " << a->point[2] * 1e3 << "] along [" << a->direction[0] << ", "
                << a->direction[1] << ", " << a->direction[2] << "]\n";
        if (const auto& f = check.flexionAxisFit) {
            const SimTK::Vec3 p = f->axis.point * 1e3, d = f->axis.direction;
            const double deg = 180 / SimTK::Pi;
            out << "flexion axis fitted, in the femoral component frame (mm): through [" << p[0] << ", " << p[1] << ", "
                << p[2] << "] along [" << d[0] << ", " << d[1] << ", " << d[2] << "], tilted " << f->tilt * deg
                << " deg from y (" << f->frontalTilt * deg << " frontal, " << f->transverseTilt * deg
                << " transverse)\n";
            const char* names[2] = {"-y", "+y"};
            for (int k = 0; k < 2; ++k) {
                const CondyleCircleFit& c = f->condyles[k];
                out << "  " << names[k] << " condyle: radius " << c.radius * 1e3 << " mm, RMS residual "
                    << c.rmsResidual * 1e3 << " mm, " << c.numPoints << " faces used, " << c.numRejected
                    << " rejected\n";
            }
        }
        if (const auto& g = check.zeroPoseGap) {
            out << "zero-pose gap (mm, along the machine's z; negative: overlap):";
            for (size_t r = 0; r < g->perRegion.size(); ++r)
                out << ' ' << (r < check.regionNames.size() ? check.regionNames[r] : "all") << ' ' << g->perRegion[r] * 1e3;
            out << '\n';
            if (const auto& t = check.seatTranslation)
                out << "femoral_pose.seat = true would place the femoral frame at translation_mm = [" << (*t)[0] * 1e3
                    << ", " << (*t)[1] * 1e3 << ", " << (*t)[2] * 1e3 << "]\n";
        }
        if (const auto& m = check.insertMounting) {
            const double deg = 180 / SimTK::Pi;
            out << "insert on the machine: tibial axes " << m->axesAboveSurface * 1e3
                << " mm above its articular surface";
            if (m->sagittalTilt)
                out << ", underside tilted " << *m->sagittalTilt * deg << " deg sagittal, " << *m->frontalTilt * deg
                    << " deg frontal";
            out << '\n';
        }
        if (check.staticPoseError.empty()) {
            out << "static pose: contact force " << check.totalForce << " N\n";
            for (const RegionCheck& r : check.regions)
                out << "  " << r.name << ": " << r.force << " N on " << r.contactArea * 1e6 << " mm^2 ("
                    << r.numInContact << " elements)\n";
        } else {
            out << "static pose: not found: " << check.staticPoseError << '\n';
        }
        for (const std::string& w : check.warnings) out << "warning: " << w << '\n';
        out << "files in " << outDir << (skipFigure ? "" : " (check.png: placement, thickness, static pressure)") << '\n';
    }
    reported = true;
    if (!check.staticPoseError.empty()) throw std::runtime_error("no static pose: " + check.staticPoseError);
    return 0;
}

}  // namespace

int runCheck(const std::string& studyPath, const std::vector<std::string>& overrides, const std::string& outDir,
             bool json, bool skipFigure, const PluginOptions& plugins, std::ostream& out) {
    bool reported = false;
    try {
        return runCheckReport(studyPath, overrides, outDir, json, skipFigure, plugins, out, reported);
    } catch (const std::exception& e) {
        // A script reading --json gets an input error as JSON too (and on stderr, with the exit code, as ever).
        if (json && !reported) out << nlohmann::json{{"error", e.what()}}.dump(2) << '\n';
        throw;
    }
}

}  // namespace kneewear::cli
