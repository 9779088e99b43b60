// `kneewear check`: what a new implant needs looked at before a run, in
// seconds. Makes the rig from the study (loads and places the meshes,
// measures the thickness, reads the waveforms), solves the static pose and
// reports per region (the knee rigs' medial and lateral condyles) the force
// and contact area, the thickness distribution, the fitted flexion axis, and
// warnings: everything making the rig reported (mesh units, thin or
// fallback thickness, waveform cycles closed or that look open), a region
// that carries under 10 % of the contact force (a condyle that does not
// touch), thickness outliers. Not checked: whether `side` matches the
// implant (a symmetric design gives no anatomical cue).
#pragma once

#include <chrono>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "driver/rig.h"
#include "io/study.h"
#include "machine/knee_implant.h"
#include "mesh/flexion_axis.h"

namespace kneewear {

struct RegionCheck {
    std::string name;
    double force = 0;             ///< |contact force| on the region in the static pose (N)
    double contactArea = 0;       ///< m^2
    SimTK::Vec3 centreOfPressureInI{SimTK::NaN};  ///< in the layer's frame (m)
    int numInContact = 0;
};

/// The insert on the machine at its zero pose. Tilts (rad) of the
/// underside's mean downward normal from the machine's -z: sagittal about
/// y (positive: the underside's normal leans anterior, a posterior slope of
/// the articular surface), frontal about x. The tibial axes (IE, VV) meet at
/// the insert frame's origin; `axesAboveSurface` (m) is that origin's height
/// above the articular surface's median height.
struct InsertMounting {
    std::optional<double> sagittalTilt, frontalTilt;  ///< none without an underside facing down
    double axesAboveSurface = 0;
};

/// Limits beyond which check warns: a tilt over 1 deg, axes over 25 mm
/// from the articular surface.
constexpr double kMaxInsertTiltDeg = 1.0, kMaxAxesFromSurface = 0.025;  // deg, m

/// The mounting of `insertInI` (articular surface) and `undersideInI` (the
/// backing or closed solid; empty: none) placed at X_GI0.
InsertMounting calcInsertMounting(const SurfaceMesh& insertInI, const SurfaceMesh& undersideInI,
                                  const SimTK::Transform& X_GI0);

struct StudyCheck {
    std::vector<RegionCheck> regions;       ///< the rig's regions, static pose
    double totalForce = 0;                  ///< N
    std::string staticPoseError;            ///< empty when the static pose was found
    double thicknessMin = 0, thicknessMedian = 0, thicknessMax = 0;  ///< m
    std::optional<FlexionAxisFit> flexionAxisFit;  ///< when the study fits it
    std::optional<FlexionAxis> givenFlexionAxis;   ///< when the study gives it (femoral file's axes, m)
    /// The surfaces' gap at the rig's zero pose (its default state), per
    /// region (machine/knee_implant.h calcZeroPoseGap; negative is overlap);
    /// a seated knee study's as its femoral_pose gave it, before the seat.
    std::optional<ZeroPoseGap> zeroPoseGap;
    std::vector<std::string> regionNames;   ///< of zeroPoseGap.perRegion
    /// The femoral_pose.translation_mm that seat = true would use (m): the
    /// study's, its z lowered by the least gap. Knee rigs (they read [implant]).
    std::optional<SimTK::Vec3> seatTranslation;
    /// How the insert sits on the machine (knee studies): its underside's
    /// tilt from the machine's horizontal and the tibial axes' height above
    /// its articular surface (calcInsertMounting).
    std::optional<InsertMounting> insertMounting;
    std::vector<std::string> warnings;
    double wallSeconds = 0;
};

/// Checks `study` on `rig` (made from it; `makeWarnings` are what making it
/// reported). Writes into `outDir` (created) check.json, check_insert.csv
/// (per insert element: centroid in ground at the static pose, mm;
/// thickness, mm; pressure, MPa; region) and check_femoral.csv (femoral
/// centroids in ground, mm), and check.png unless `skipFigure`. Wall time
/// counts from `start` (the study's reading included).
StudyCheck checkStudy(const Study& study, Rig& rig, const std::vector<std::string>& makeWarnings,
                      const std::string& outDir, bool skipFigure,
                      std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now());

/// The check as JSON: static_pose.<region>.force_N and .contact_area_mm2,
/// static_pose.error, thickness_mm.min/median/max, flexion_axis (point_mm,
/// direction, tilts, rms_residual_mm, per condyle radius, residual and
/// faces), zero_pose_gap_mm (per region and least), seat_translation_mm,
/// warnings.
std::string describeStudyCheck(const StudyCheck& check);

}  // namespace kneewear
