// The simulator machines kneewear knows, by name: the one place a rig is
// registered (registry.cc), listed by `kneewear rigs`, named by a study's
// `rig` field. Code outside this repository adds its own with addRigType().
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "driver/rig.h"
#include "io/study.h"

namespace kneewear {

struct RigType {
    std::string name;          ///< the study's `rig` value, e.g. "amti"
    std::string description;   ///< one line for `kneewear rigs`
    std::string exampleStudy;  ///< a documented example study (path; the built-in rigs' are in getDataDirectory()), "" if none
    /// Builds the rig of a study; throws InputError naming the file and field.
    /// Mesh and input warnings are appended to `warnings`.
    std::function<std::unique_ptr<Rig>(const Study& study, std::vector<std::string>* warnings)> make;
};

/// Every registered rig: the built-in ones, then those added, in order.
const std::vector<RigType>& getRigTypes();

/// Registers another rig. Throws std::invalid_argument for an empty or taken
/// name or a missing factory.
void addRigType(RigType type);

/// The rig named by `study.rig`; InputError naming the study file, the field
/// and the registered names otherwise.
const RigType& findRigType(const Study& study);

/// findRigType(study).make(study, warnings).
std::unique_ptr<Rig> makeRig(const Study& study, std::vector<std::string>* warnings = nullptr);

}  // namespace kneewear
