// A study: everything one damage prediction needs, read from a TOML or JSON
// file (rigs/amti/default.toml is the documented example). Every field has a
// default that reproduces the embedded default case; unknown or mistyped
// fields are errors naming the field and the file. Values arrive in the
// units their names state (mm, deg, MPa, mm^3/(N m), Mc) and are stored here
// in SI.
//
// The common sections are read here. What depends on the machine - which
// waveforms it reads ([waveforms.columns]) and its own parameters
// ([station]) - is kept as written and read by the rig (rigs/README.md).
// Nothing is required here: a rig that reads the implant or the waveforms
// requires their files when it reads them (loadKneeImplant,
// readStudyWaveforms), so a machine that makes its own geometry carries no
// dummy paths. Unknown fields and sections are errors.
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "common/simbody.h"
#include "damage/damage_analysis.h"
#include "evolution/evolution_rule.h"
#include "io/waveforms.h"
#include "material/foundation_material.h"
#include "mesh/flexion_axis.h"
#include "mesh/placement.h"
#include "units/units.h"

namespace kneewear {

struct Study {
    std::string source;                   ///< the study file ("" for built-in defaults)
    std::string rig = "amti";             ///< registered rig name (kneewear rigs)
    /// Rig plug-ins to load before the rig is made (`plugins`, as written:
    /// paths relative to the study's folder, or file names searched on
    /// $KNEEWEAR_PLUGIN_PATH; rigs/registry.h).
    std::vector<std::string> plugins;
    /// The tables the file gives ("implant", "station", ...), for the rig's
    /// check that it reads every one (RigType::sections).
    std::vector<std::string> sectionsGiven;
    /// The `--set` overrides applied, as given (echoed in describeStudy).
    std::vector<std::string> overrides;

    // [implant] (paths resolved against the study file's folder)
    std::string femoralMesh, insertMesh, backingMesh;
    /// Each file's frame in its component frame (femoral_frame, insert_frame;
    /// the backing shares the insert's): mesh/placement.h.
    MeshPlacement femoralPlacement, insertPlacement;
    /// [implant.flexion_axis]: unset, the femoral component frame's y axis
    /// through its origin; else given (in the femoral file's axes, m) or fitted.
    struct FlexionAxisInput {
        bool fit = false;                 ///< fit = "posterior_condyles"
        FlexionAxis givenInM;             ///< given: point (m) and direction in the femoral file's frame M
        double minFlexion = 0, maxFlexion = 0;  ///< fitted: sagittal range (rad)
    };
    std::optional<FlexionAxisInput> flexionAxis;
    std::optional<double> thickness;      ///< constant layer thickness (m) instead of the backing
    std::optional<double> fallbackThickness;  ///< m, for elements whose ray misses the backing
    double minThickness = 0;              ///< m, floor of the measured thickness
    double maxThickness = SimTK::Infinity;  ///< m, ceiling of the measured thickness
    SimTK::Transform femoralPose;         ///< X_GF0: femoral frame F (origin on the flexion axis) at zero flexion
    /// femoral_pose.seat = true: femoralPose's z is replaced by the height
    /// at which the surfaces just touch at the zero pose (loadKneeImplant,
    /// machine/knee_implant.h calcZeroPoseGap); its x, y and rotation stay.
    bool seatFemur = false;
    SimTK::Transform insertPose;          ///< X_GI0: insert frame with every tibial axis at zero
    std::string side = "left";            ///< "left" (medial is -y) or "right" knee (medial +y)

    // [waveforms]
    std::string waveformsFile;
    WaveformTiming timing;                ///< time column, cycle (s), time unit, phase shift, closing span
    /// A [waveforms.columns] entry: a column name, or a table with its unit,
    /// scale, offset and file.
    struct Column {
        std::string column;
        std::string unit;                 ///< "" for the rig's default (or the .sto's inDegrees)
        double scale = 1, offset = 0;     ///< value = scale x cell + offset, in `unit`
        /// The table the column is in (resolved; "": waveforms.file), e.g.
        /// the loads in one file and the kinematics in another. Each file has
        /// the time column and the timing of [waveforms].
        std::string file;
    };
    /// [waveforms.columns] other than time: the rig's input name -> the
    /// file's column, as written (the rig checks the names).
    std::map<std::string, Column> columns;
    /// [waveforms.femur_in_insert]: the femoral component's measured pose in
    /// the insert (fluoroscopy) in place of the machine's motion columns,
    /// converted to the station's axes (machine/relative_kinematics.h). Its
    /// columns rx, ry, rz (deg) and tx, ty, tz (mm) default to rx_deg, ...,
    /// tz_mm; each may be a table as in [waveforms.columns].
    struct FemurInInsert {
        std::string sequence = "grood_suntay";  ///< "grood_suntay" or "xyz"
        std::map<std::string, Column> columns;  ///< as written (readFemurInInsertWaveforms checks the names)
    };
    std::optional<FemurInInsert> femurInInsert;
    nlohmann::json station;               ///< [station]: the rig's own parameters, as written (null if absent)

    FoundationMaterial material = FoundationMaterial::nonlinearUhmwpe();  ///< [material]
    DamageLaws laws;                      ///< [wear] and [creep] (io/law_registry.h), SI
    /// The wear law's fields as read, in the file's units ("law" and its constants).
    nlohmann::json wearLawFields;
    /// The creep law's fields as read; null when the study has no [creep] table.
    nlohmann::json creepLawFields;
    double wearFactorSd = 0;              ///< one standard deviation of k (m^3/(N m))
    double density = 943;                 ///< polyethylene density (kg/m^3), for mass loss (GUR 1050: 0.943 g/cm^3)
    EvolutionRule evolution;              ///< [evolution]
    double totalCycles = 5e6;             ///< [run]
    int framesPerCycle = 50;
    bool dynamic = false;                 ///< forward analysis: "dynamic" or "quasi-static"
    double detectionThreshold = 1e-5;     ///< m (CMM accuracy 0.01 mm)

    /// Threads per contact evaluation (0: one per processor). A run option
    /// (`kneewear run --threads`), never read from the file or fingerprinted:
    /// results do not depend on it.
    int threads = 0;
};

/// Reads a .toml or .json study. Throws InputError naming the file and field.
/// `overrides` ("SECTION.FIELD=VALUE", e.g. "run.cycles_Mc=0.5" or
/// "station.ap.control=load") replace or add fields as if the file said so:
/// VALUE is read as a TOML value (0.5, true, "text", [1, 2, 3], { ... }),
/// or as a string when it is not one (a path), then typed and checked with
/// the file's fields; relative paths resolve against the study's folder. A
/// whole section given as a table ("evolution={interval_Mc=0.05}") merges
/// into the file's section (its other fields stay); a table inside a
/// section ("station.path={...}") replaces the file's table.
Study readStudy(const std::string& path, const std::vector<std::string>& overrides = {});

/// The study as run, in the file's units (for summary.json and fingerprints).
std::string describeStudy(const Study& study);

/// Throws InputError naming the study, `field` (e.g. "implant.insert") and
/// `path` if the file does not exist, saying where relative paths resolve.
void checkStudyInputFile(const Study& study, const std::string& field, const std::string& path);

/// A run's fingerprint (JSON): the study as run and an FNV-1a hash of each
/// input file's contents, keyed by its field ("implant.insert",
/// "waveforms.file"), so a resume notices an edited file, not only a renamed
/// one. Throws InputError naming a file that cannot be read.
std::string describeRunFingerprint(const Study& study, const std::map<std::string, std::string>& otherInputs = {});

}  // namespace kneewear
