#include "common/installation.h"

#include <dlfcn.h>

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
    // A program of a user's own: beside the shared library it loaded (PREFIX/lib).
    Dl_info info{};
    if (dladdr(reinterpret_cast<void*>(&getDataDirectory), &info) && info.dli_fname) {
        const fs::path library = fs::absolute(info.dli_fname, ec);
        const fs::path beside = library.parent_path().parent_path() / "share" / "kneewear";
        if (!ec && holdsData(beside)) return beside.lexically_normal().string();
    }
    return KNEEWEAR_INSTALL_DATA_DIR;
}

}  // namespace kneewear
