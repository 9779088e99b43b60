#include "common/folder_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "common/input_error.h"

namespace kneewear {

FolderLock::FolderLock(const std::string& dir) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) throw InputError(dir, "output folder cannot be created: " + ec.message(), "Choose a writable --out folder");
    const std::string path = dir + "/" + kFileName;
    // O_CLOEXEC: a child (a variant's run, a plotter) must not inherit the lock.
    m_fd = open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW, 0644);
    if (m_fd < 0)
        throw InputError(dir, std::string("cannot create its lock file ") + kFileName + ": " + std::strerror(errno),
                         "Choose a writable --out folder");
    if (flock(m_fd, LOCK_EX | LOCK_NB) != 0) {
        const int error = errno;
        char pid[32] = {};
        const ssize_t n = pread(m_fd, pid, sizeof pid - 1, 0);
        close(m_fd);
        m_fd = -1;
        if (error != EWOULDBLOCK)
            throw InputError(dir, std::string("cannot be locked: ") + std::strerror(error),
                             "Choose a folder on a file system with flock");
        std::string holder(pid, n > 0 ? static_cast<size_t>(n) : 0);
        holder = holder.substr(0, holder.find_first_not_of("0123456789"));
        throw InputError(dir, "is in use by another kneewear (PID " + (holder.empty() ? std::string("unknown") : holder) +
                                  ", from " + path + ")",
                         "Wait for it to end, stop it, or choose another --out; two writers would mix their files");
    }
    const std::string pid = std::to_string(getpid()) + "\n";
    if (ftruncate(m_fd, 0) != 0 || pwrite(m_fd, pid.data(), pid.size(), 0) != static_cast<ssize_t>(pid.size()))
        throw InputError(path, std::string("cannot be written: ") + std::strerror(errno), "Check the folder");
}

FolderLock::~FolderLock() {
    if (m_fd >= 0) close(m_fd);  // releases the lock
}

}  // namespace kneewear
