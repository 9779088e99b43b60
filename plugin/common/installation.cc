#include "common/installation.h"

#include <cstdlib>
#include <filesystem>

#include "kneewear_version.h"

namespace kneewear {

const char* getVersion() { return KNEEWEAR_VERSION_STRING; }

std::string getDataDirectory() {
    namespace fs = std::filesystem;
    const auto holdsData = [](const fs::path& dir) {
        std::error_code ec;
        return fs::is_regular_file(dir / "scripts" / "plot_knee.py", ec);
    };
    if (const char* env = std::getenv("KNEEWEAR_DATA_DIR"); env && *env && holdsData(env)) return env;
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (!ec) {
        const fs::path beside = exe.parent_path().parent_path() / "share" / "kneewear";
        if (holdsData(beside)) return beside.lexically_normal().string();
    }
    return KNEEWEAR_INSTALL_DATA_DIR;
}

}  // namespace kneewear
