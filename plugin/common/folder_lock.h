// One writer per output folder: a run, a sweep or a mesh export holds an
// exclusive flock(2) on DIR/.kneewear.lock for its whole life. The kernel
// releases it when the holder ends, however it ends (SIGKILL included), so
// no stale lock survives a crash. On some network file systems flock is
// advisory between machines or absent; there two machines can still write
// one folder (docs: README "Failures and bad input").
#pragma once

#include <string>

namespace kneewear {

class FolderLock {
public:
    /// The lock file's name inside the folder.
    static constexpr const char* kFileName = ".kneewear.lock";

    /// Locks `dir` (created if missing), writing this process's PID into the
    /// lock file. Throws InputError naming the folder and the holder's PID
    /// if another process holds it, or if the folder or the lock file cannot
    /// be made.
    explicit FolderLock(const std::string& dir);
    ~FolderLock();
    FolderLock(const FolderLock&) = delete;
    FolderLock& operator=(const FolderLock&) = delete;

private:
    int m_fd = -1;
};

}  // namespace kneewear
