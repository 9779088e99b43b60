#include "registry.h"

#include <stdexcept>

#include "amti/amti_study.h"
#include "common/installation.h"
#include "common/input_error.h"
#include "iso14243/iso14243_study.h"

namespace kneewear {
namespace {

std::vector<RigType>& updRigTypes() {
    static std::vector<RigType> types = {
        {"amti", "AMTI knee-simulator station in displacement control (ISO 14243-3): flexion, AP and IE motion, axial force",
         getDataDirectory() + "/rigs/amti/default.toml",
         [](const Study& s, std::vector<std::string>* w) -> std::unique_ptr<Rig> {
             return std::make_unique<AmtiStation>(makeAmtiStationSpec(s, w));
         }},
        {"iso14243-1",
         "Force-controlled station (ISO 14243-1): flexion motion; axial force, AP force, IE torque; soft-tissue springs",
         getDataDirectory() + "/rigs/iso14243/default.toml",
         [](const Study& s, std::vector<std::string>* w) -> std::unique_ptr<Rig> {
             return std::make_unique<Iso14243Station>(makeIso14243StationSpec(s, w));
         }},
    };
    return types;
}

}  // namespace

const std::vector<RigType>& getRigTypes() { return updRigTypes(); }

void addRigType(RigType type) {
    if (type.name.empty() || !type.make)
        throw std::invalid_argument("addRigType: rig '" + type.name + "' needs a name and a factory");
    for (const RigType& t : getRigTypes())
        if (t.name == type.name) throw std::invalid_argument("addRigType: a rig named '" + type.name + "' exists");
    updRigTypes().push_back(std::move(type));
}

const RigType& findRigType(const Study& study) {
    std::string known;
    for (const RigType& t : getRigTypes()) {
        if (t.name == study.rig) return t;
        known += (known.empty() ? "\"" : ", \"") + t.name + "\"";
    }
    throw InputError(study.source.empty() ? "(study)" : study.source,
                     "field 'rig' = \"" + study.rig + "\" is not a registered rig",
                     "Registered rigs: " + known + " (kneewear rigs)");
}

std::unique_ptr<Rig> makeRig(const Study& study, std::vector<std::string>* warnings) {
    return findRigType(study).make(study, warnings);
}

}  // namespace kneewear
