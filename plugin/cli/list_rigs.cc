// `kneewear rigs`: the registered simulator machines.
#include <filesystem>
#include <iomanip>

#include "cli/commands.h"
#include "registry.h"

namespace kneewear::cli {

void loadRigPlugins(const std::vector<std::string>& names, const std::string& folder) {
    for (const std::string& name : names) loadRigPlugin(findRigPlugin(name, folder));
}

void loadPluginsOf(const Study& study, const PluginOptions& plugins) {
    loadRigPlugins(plugins.paths, std::filesystem::current_path().string());
    loadStudyPlugins(study, plugins.allowStudyPlugins);
}

int runListRigs(const std::vector<std::string>& plugins, std::ostream& out) {
    loadRigPlugins(plugins, std::filesystem::current_path().string());
    size_t width = 0;
    for (const RigType& t : getRigTypes()) width = std::max(width, t.name.size());
    for (const RigType& t : getRigTypes()) {
        out << std::left << std::setw(static_cast<int>(width) + 2) << t.name << t.description << '\n';
        if (!t.exampleStudy.empty()) out << std::string(width + 2, ' ') << "example: " << t.exampleStudy << '\n';
    }
    return 0;
}

}  // namespace kneewear::cli
