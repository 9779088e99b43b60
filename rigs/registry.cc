#include "registry.h"

#include <dlfcn.h>
#include <sys/stat.h>
#include <unistd.h>

#include <climits>
#include <cstdio>
#include <cstring>
#include <exception>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include "amti/amti_study.h"
#include "common/installation.h"
#include "common/input_error.h"
#include "common/message_text.h"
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
                     "Registered rigs: " + known +
                         " (kneewear rigs); a rig of a plug-in loads with --plugin PATH or from KNEEWEAR_PLUGIN_PATH");
}

namespace {

namespace fs = std::filesystem;

// The plug-in being loaded ("" outside a load), for the guards below: a
// plug-in's constructors run inside dlopen, where nothing can be caught. A
// plain array: exit() runs the destructors of statics made after the guard's
// atexit registration before the guard itself, so a std::string would be gone.
char g_loadingPlugin[PATH_MAX + 1] = "";

[[noreturn]] void endLoadingPlugin(const char* how) {
    const std::string message = "kneewear: error: " + std::string(g_loadingPlugin) +
                                ": the rig plug-in " + how +
                                " while it was being loaded; refused. Fix or remove the plug-in\n";
    const ssize_t ignored = write(STDERR_FILENO, message.data(), message.size());
    (void)ignored;
    _exit(2);
}

void onExitWhileLoading() {
    if (g_loadingPlugin[0] != '\0') endLoadingPlugin("ended the program (exit)");
}

std::terminate_handler g_previousTerminate = nullptr;
void onTerminateWhileLoading() {
    if (g_loadingPlugin[0] != '\0') endLoadingPlugin("threw an exception nothing caught");
    (g_previousTerminate ? g_previousTerminate : std::abort)();
}

// While it lives, a plug-in that exits or throws out of its constructors
// ends kneewear with exit status 2 and a message naming it.
class LoadingGuard {
public:
    explicit LoadingGuard(const std::string& path) {
        static const bool registered = std::atexit(onExitWhileLoading) == 0;
        (void)registered;
        std::snprintf(g_loadingPlugin, sizeof g_loadingPlugin, "%s", path.c_str());  // findRigPlugin bounds it by PATH_MAX
        g_previousTerminate = std::set_terminate(onTerminateWhileLoading);
    }
    ~LoadingGuard() {
        std::set_terminate(g_previousTerminate);
        g_loadingPlugin[0] = '\0';
    }
    LoadingGuard(const LoadingGuard&) = delete;
    LoadingGuard& operator=(const LoadingGuard&) = delete;
};

// Refuses a plug-in file that is not a regular file, or that anyone but its
// owner could replace (it, or the folder holding it, writable by group or others).
void checkPluginFile(const std::string& path) {
    std::error_code ec;
    const fs::path real = fs::canonical(path, ec);
    if (ec) throw InputError(path, "rig plug-in cannot be resolved: " + ec.message(), "Check the path");
    if (!fs::is_regular_file(real, ec))
        throw InputError(path, "is not a regular file (a directory, a FIFO or a device?)", "Name a shared library (.so)");
    for (const fs::path& p : {real, real.parent_path()}) {
        struct stat st {};
        if (stat(p.c_str(), &st) != 0) throw InputError(p.string(), "cannot be examined", "Check its permissions");
        if (st.st_mode & (S_IWGRP | S_IWOTH))
            throw InputError(path, std::string(p == real ? "the plug-in" : "the folder holding the plug-in (" + p.string() + ")") +
                                       " is writable by " + ((st.st_mode & S_IWOTH) ? "others" : "its group") +
                                       ", so someone else could change the code kneewear would run",
                             "Make it writable by its owner alone (chmod go-w " + p.string() + ")");
    }
}

// What a plug-in's version function returned, checked and bounded.
std::string readPluginVersion(const std::string& path, const char* (*version)()) {
    const char* text = nullptr;
    try {
        text = version();
    } catch (...) {
        throw InputError(path, "kneewear_rig_plugin_version() threw", "Build the plug-in with KNEEWEAR_RIG_PLUGIN");
    }
    if (!text) throw InputError(path, "kneewear_rig_plugin_version() returned no text (NULL)", "Build the plug-in with KNEEWEAR_RIG_PLUGIN");
    return shortenForMessage(std::string(text, strnlen(text, 4 * kMaxEchoedLength)));
}

}  // namespace

namespace {

// Rig name -> the plug-in library that registered it.
std::map<std::string, std::string>& updRigLibraries() {
    static std::map<std::string, std::string> libraries;
    return libraries;
}

}  // namespace

std::string getRigLibrary(const std::string& name) {
    const auto it = updRigLibraries().find(name);
    return it == updRigLibraries().end() ? "" : it->second;
}

std::vector<std::string> loadRigPlugin(const std::string& path) {
    static std::set<std::string> loaded;
    std::error_code ec;
    const std::string key = fs::weakly_canonical(path, ec).string();
    if (loaded.count(key)) return {};
    checkPluginFile(path);
    const std::string fix = "Build the plug-in against this kneewear (" + std::string(getVersion()) +
                            ") with KNEEWEAR_RIG_PLUGIN (rigs/README.md)";
    const LoadingGuard guard(path);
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
    const std::string built = readPluginVersion(path, version);
    if (built != getVersion()) {
        dlclose(library);
        throw InputError(path, "was built against kneewear " + built + ", this is kneewear " + getVersion(), fix);
    }
    const size_t before = getRigTypes().size();
    try {
        registerRigs();  // the library stays loaded: its rigs' code lives in it
    } catch (const std::exception& e) {
        throw InputError(path, std::string("its registration threw: ") + e.what(), "Fix the plug-in");
    } catch (...) {
        throw InputError(path, "its registration threw something that is not a std::exception", "Fix the plug-in");
    }
    loaded.insert(key);
    std::vector<std::string> names;
    for (size_t i = before; i < getRigTypes().size(); ++i) {
        RigType& t = updRigTypes()[i];
        updRigLibraries()[t.name] = key;
        if (!t.exampleStudy.empty() && fs::path(t.exampleStudy).is_relative())
            t.exampleStudy = (fs::path(key).parent_path() / t.exampleStudy).lexically_normal().string();
        names.push_back(t.name);
    }
    if (names.empty()) throw InputError(path, "registered no rig", "Call kneewear::addRigType() in its registration");
    return names;
}

namespace {

std::vector<std::string> getPluginPathFolders() {
    std::vector<std::string> places;
    if (const char* env = std::getenv("KNEEWEAR_PLUGIN_PATH")) {
        std::stringstream list(env);
        for (std::string dir; std::getline(list, dir, ':');)
            if (!dir.empty()) places.push_back(dir);
    }
    return places;
}

}  // namespace

std::string findRigPlugin(const std::string& name, const std::string& folder) {
    std::error_code ec;
    if (name.size() > PATH_MAX) throw InputError(name, "is longer than a path can be (" + std::to_string(PATH_MAX) + ")", "Check the plug-in's name");
    if (name.find('/') != std::string::npos) {
        const fs::path p = fs::path(name).is_absolute() ? fs::path(name) : fs::path(folder) / name;
        if (!fs::exists(p, ec)) throw InputError(p.string(), "rig plug-in does not exist", "Check the path");
        return p.lexically_normal().string();
    }
    std::vector<std::string> places = getPluginPathFolders();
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

bool isOnPluginPath(const std::string& path) {
    std::error_code ec;
    const fs::path folder = fs::weakly_canonical(path, ec).parent_path();
    for (const std::string& dir : getPluginPathFolders())
        if (fs::weakly_canonical(dir, ec) == folder) return true;
    return false;
}

namespace {

// The study's plug-ins as paths, each refused without consent.
std::vector<std::string> findStudyPlugins(const Study& study, bool allowed) {
    const std::string folder =
        study.source.empty() ? fs::current_path().string() : fs::absolute(study.source).parent_path().string();
    std::vector<std::string> paths;
    for (const std::string& name : study.plugins) {
        paths.push_back(findRigPlugin(name, folder));
        if (!allowed && !isOnPluginPath(paths.back()))
            throw InputError(study.source.empty() ? "(study)" : study.source,
                             "field 'plugins' names the rig plug-in " + paths.back() +
                                 ", and a plug-in is arbitrary code that runs with your rights; a study (or --set, "
                                 "or a sweep's set) cannot load one by itself",
                             "If you trust it, add --allow-plugins to the command line, give it with --plugin, or "
                             "put it in a folder listed in KNEEWEAR_PLUGIN_PATH");
    }
    return paths;
}

}  // namespace

void checkStudyPluginConsent(const Study& study, bool allowed) { findStudyPlugins(study, allowed); }

void loadStudyPlugins(const Study& study, bool allowed) {
    for (const std::string& path : findStudyPlugins(study, allowed)) loadRigPlugin(path);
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
