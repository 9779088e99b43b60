// The simulator machines kneewear knows, by name: the one place a rig is
// registered (registry.cc), listed by `kneewear rigs`, named by a study's
// `rig` field. Code outside this repository adds its own with addRigType(),
// in its own program or as a rig plug-in: a shared library that the command
// loads (`--plugin`, a study's `plugins`) and that registers its rigs
// through KNEEWEAR_RIG_PLUGIN. kneewear is a shared library, so the command
// and its plug-ins share this one registry.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "driver/rig.h"
#include "io/study.h"
#include "kneewear_version.h"

namespace kneewear {

struct RigType {
    std::string name;          ///< the study's `rig` value, e.g. "amti"
    std::string description;   ///< one line for `kneewear rigs`
    /// A documented example study (path; the built-in rigs' are in
    /// getDataDirectory(); a plug-in's may be relative to its library, so an
    /// installed plug-in finds the study it ships), "" if none.
    std::string exampleStudy;
    /// Builds the rig of a study; throws InputError naming the file and field.
    /// Mesh and input warnings are appended to `warnings`.
    std::function<std::unique_ptr<Rig>(const Study& study, std::vector<std::string>* warnings)> make;
    /// The study tables the rig reads (e.g. {"station", "material", "wear",
    /// "evolution", "run"} for a machine that makes its own geometry and
    /// motion); a study giving another one is refused, naming it. Empty: every
    /// table (the knee rigs).
    std::vector<std::string> sections;
};

/// The plug-in library that registered rig `name` (canonical path; "" for a
/// built-in rig), whose contents a run's fingerprint hashes: a rebuilt
/// plug-in may compute other physics.
std::string getRigLibrary(const std::string& name);

/// Whether `type` reads the study table `table` ("implant", "waveforms", ...):
/// it is in its `sections`, or `sections` is empty (every table).
bool readsTable(const RigType& type, const std::string& table);

/// Every registered rig: the built-in ones, then those added, in order.
const std::vector<RigType>& getRigTypes();

/// Registers another rig. Throws std::invalid_argument for an empty or taken
/// name or a missing factory.
void addRigType(RigType type);

/// The rig named by `study.rig`; InputError naming the study file, the field
/// and the registered names otherwise.
const RigType& findRigType(const Study& study);

/// findRigType(study).make(study, warnings), after checking the study gives
/// no table the rig does not read (InputError naming the table and the rig).
std::unique_ptr<Rig> makeRig(const Study& study, std::vector<std::string>* warnings = nullptr);

/// Loads the rig plug-in at `path` (dlopen) and calls its registration: the
/// rigs it adds are then found by name like the built-in ones. Returns their
/// names. Loading is the caller's decision: a plug-in is arbitrary code that
/// runs with the user's rights (its constructors run inside dlopen, before
/// any check of it), so only a user's own command line may call this
/// (--plugin, or loadStudyPlugins with consent). InputError naming the path
/// if it is not a regular file, if it or its folder is writable by group or
/// others (anyone could change what runs), if it cannot be loaded, has no
/// KNEEWEAR_RIG_PLUGIN entry points, was built against another kneewear
/// version, throws from its registration (any type) or registers no rig.
/// A plug-in that ends the process while it loads (exit() in a constructor)
/// ends it with exit status 2 and a message naming the file. Loading the
/// same path twice is a no-op.
std::vector<std::string> loadRigPlugin(const std::string& path);

/// Where a plug-in named `name` is: a name with a '/' is a path (relative to
/// `folder`, e.g. the study's); a bare file name is looked for in each
/// folder of $KNEEWEAR_PLUGIN_PATH (':'-separated), then in `folder`.
/// InputError listing where it looked if it is nowhere.
std::string findRigPlugin(const std::string& name, const std::string& folder);

/// Whether `path` lies in a folder the user listed in $KNEEWEAR_PLUGIN_PATH
/// (so its loading is the user's decision, whoever names it).
bool isOnPluginPath(const std::string& path);

/// A study's `plugins` (from its file, a sweep's `set` or --set): found
/// relative to the study's folder, then loaded only if `allowed` (the user
/// gave --allow-plugins) or each lies in a $KNEEWEAR_PLUGIN_PATH folder.
/// Every entry is checked before any is loaded: without consent,
/// InputError naming the study, the field, the library and how to allow it.
void loadStudyPlugins(const Study& study, bool allowed);

/// The InputError loadStudyPlugins throws without consent, if `study`
/// names a plug-in that needs it; for callers that check before they start
/// work (a sweep, before its variants). Nothing is loaded.
void checkStudyPluginConsent(const Study& study, bool allowed);

}  // namespace kneewear

/// Defines a rig plug-in's entry points: `registerRigs` (a function taking
/// nothing) calls kneewear::addRigType() for each of the plug-in's rigs. The
/// plug-in also reports the kneewear version it was compiled against, which
/// must match the command's. Use once, at namespace scope, in a shared
/// library (CMake: add_library(NAME MODULE ...) linking kneewear::rigs).
#define KNEEWEAR_RIG_PLUGIN(registerRigs)                                                              \
    extern "C" __attribute__((visibility("default"))) const char* kneewear_rig_plugin_version() {     \
        return KNEEWEAR_VERSION_STRING;                                                                \
    }                                                                                                  \
    extern "C" __attribute__((visibility("default"))) void kneewear_rig_plugin_register() { registerRigs(); }
