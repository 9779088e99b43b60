#include "registry.h"

#include <dlfcn.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <sstream>
#include <stdexcept>

#include "amti/amti_study.h"
#include "common/installation.h"
#include "common/input_error.h"
#include "iso14243/iso14243_study.h"
#include "pin_on_plate/pin_on_plate.h"

namespace kneewear {
namespace {

std::vector<RigType>& updRigTypes() {
    static std::vector<RigType> types = {
        {"amti", "AMTI knee-simulator station in displacement control (ISO 14243-3): flexion, AP and IE motion, axial force",
         getDataDirectory() + "/rigs/amti/default.toml",
         [](const Study& s, std::vector<std::string>* w) -> std::unique_ptr<Rig> {
             return std::make_unique<AmtiStation>(makeAmtiStationSpec(s, w));
         },
         {}},  // every table
        {"iso14243-1",
         "Force-controlled station (ISO 14243-1): flexion motion; axial force, AP force, IE torque; soft-tissue springs",
         getDataDirectory() + "/rigs/iso14243/default.toml",
         [](const Study& s, std::vector<std::string>* w) -> std::unique_ptr<Rig> {
             return std::make_unique<Iso14243Station>(makeIso14243StationSpec(s, w));
         },
         {}},
        {"pin-on-plate",
         "Pin-on-plate wear tester: a flat polyethylene pin on a CoCr plate moving along a linear, rectangular, "
         "circular or elliptical path; for wear-law constants (kneewear calibrate wear)",
         getDataDirectory() + "/rigs/pin_on_plate/default.toml",
         [](const Study& s, std::vector<std::string>*) -> std::unique_ptr<Rig> {
             return std::make_unique<PinOnPlateRig>(makePinOnPlateSpec(s));
         },
         {"station", "material", "wear", "creep", "evolution", "run"}},
    };
    return types;
}

}  // namespace

const std::vector<RigType>& getRigTypes() { return updRigTypes(); }

bool readsTable(const RigType& type, const std::string& table) {
    return type.sections.empty() || std::find(type.sections.begin(), type.sections.end(), table) != type.sections.end();
}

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

std::vector<std::string> loadRigPlugin(const std::string& path) {
    static std::set<std::string> loaded;
    std::error_code ec;
    const std::string key = std::filesystem::weakly_canonical(path, ec).string();
    if (loaded.count(key)) return {};
    const std::string fix = "Build the plug-in against this kneewear (" + std::string(getVersion()) +
                            ") with KNEEWEAR_RIG_PLUGIN (rigs/README.md)";
    void* library = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!library) throw InputError(path, std::string("cannot be loaded as a rig plug-in: ") + dlerror(), fix);
    using VersionFn = const char* (*)();
    using RegisterFn = void (*)();
    const auto version = reinterpret_cast<VersionFn>(dlsym(library, "kneewear_rig_plugin_version"));
    const auto registerRigs = reinterpret_cast<RegisterFn>(dlsym(library, "kneewear_rig_plugin_register"));
    if (!version || !registerRigs) {
        dlclose(library);
        throw InputError(path, "is a shared library but not a kneewear rig plug-in (no KNEEWEAR_RIG_PLUGIN entry points)", fix);
    }
    if (std::string(version()) != getVersion()) {
        const std::string built = version();
        dlclose(library);
        throw InputError(path, "was built against kneewear " + built + ", this is kneewear " + getVersion(), fix);
    }
    const size_t before = getRigTypes().size();
    registerRigs();  // the library stays loaded: its rigs' code lives in it
    loaded.insert(key);
    std::vector<std::string> names;
    for (size_t i = before; i < getRigTypes().size(); ++i) names.push_back(getRigTypes()[i].name);
    if (names.empty()) throw InputError(path, "registered no rig", "Call kneewear::addRigType() in its registration");
    return names;
}

std::string findRigPlugin(const std::string& name, const std::string& folder) {
    namespace fs = std::filesystem;
    std::error_code ec;
    if (name.find('/') != std::string::npos) {
        const fs::path p = fs::path(name).is_absolute() ? fs::path(name) : fs::path(folder) / name;
        if (!fs::exists(p, ec)) throw InputError(p.string(), "rig plug-in does not exist", "Check the path");
        return p.lexically_normal().string();
    }
    std::vector<std::string> places;
    if (const char* env = std::getenv("KNEEWEAR_PLUGIN_PATH")) {
        std::stringstream list(env);
        for (std::string dir; std::getline(list, dir, ':');)
            if (!dir.empty()) places.push_back(dir);
    }
    places.push_back(folder);
    std::string looked;
    for (const std::string& dir : places) {
        const fs::path p = fs::path(dir) / name;
        if (fs::exists(p, ec)) return p.lexically_normal().string();
        looked += (looked.empty() ? "" : ", ") + dir;
    }
    throw InputError(name, "rig plug-in not found (looked in " + looked + ")",
                     "Give its path, or add its folder to KNEEWEAR_PLUGIN_PATH");
}

std::unique_ptr<Rig> makeRig(const Study& study, std::vector<std::string>* warnings) {
    const RigType& type = findRigType(study);
    for (const std::string& given : study.sectionsGiven)
        if (!readsTable(type, given)) {
            std::string reads;
            for (const std::string& r : type.sections) reads += (reads.empty() ? "[" : ", [") + r + "]";
            throw InputError(study.source.empty() ? "(study)" : study.source,
                             "table [" + given + "] is not read by rig '" + type.name + "'",
                             "Remove it; this rig reads " + reads);
        }
    return type.make(study, warnings);
}

}  // namespace kneewear
