// The wear and creep laws a study can name, each registered once
// (law_registry.cc) and chosen in the study:
//
//   [wear]  law = "archard" (default) | "archard-cross-shear" | "area-cross-shear"
//   [creep] law = "lee-pienkowski" (default) | "table"
//
// A law's reader takes its constants from the study in the units their
// field names state, converts them to SI here (the edge), stores the law in
// DamageLaws and returns the fields as the run uses them (file units) for
// summary.json and the run's fingerprint. Code outside this repository adds
// laws with addWearLawType / addCreepLawType before it reads a study.
#pragma once

#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "damage/damage_analysis.h"
#include "io/study_section.h"

namespace kneewear {

struct DamageLawType {
    std::string name;         ///< the study's `law` value
    std::string description;  ///< one line: the equation and where its constants come from
    /// Reads the law's fields of `section` ([wear] or [creep]) into `laws`;
    /// throws InputError naming the file and field. Returns the fields read.
    std::function<nlohmann::json(StudySection& section, DamageLaws& laws)> read;
};

/// Throws std::invalid_argument for an empty or taken name or a missing reader.
void addWearLawType(DamageLawType type);
void addCreepLawType(DamageLawType type);

/// Reads `law` (default "archard") and its fields from [wear].
nlohmann::json readWearLaw(StudySection& wear, DamageLaws& laws);
/// Reads `law` (default "lee-pienkowski") and its fields from [creep].
nlohmann::json readCreepLaw(StudySection& creep, DamageLaws& laws);

}  // namespace kneewear
