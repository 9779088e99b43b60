#include "common/subprocess.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <thread>

extern char** environ;

namespace kneewear {

std::string ProcessResult::describeEnd() const {
    if (!started) return "could not start: " + startError;
    if (timedOutAfter > 0) {
        std::ostringstream s;
        s << "timed out after " << timedOutAfter << " s";
        return s.str();
    }
    if (signal != 0) return "killed by signal " + std::to_string(signal) + " (" + strsignal(signal) + ")";
    return "exit status " + std::to_string(exitCode);
}

ProcessResult runProcess(const std::vector<std::string>& argv) { return runProcess(argv, {}); }

ProcessResult runProcess(const std::vector<std::string>& argv, const ProcessOptions& options) {
    if (argv.empty()) throw std::invalid_argument("runProcess: argv is empty; expected the program's path first");
    if ((options.timeLimit > 0 || options.stop) && options.outputFile.empty())
        throw std::invalid_argument("runProcess: a time limit or a stop signal needs ProcessOptions::outputFile");
    ProcessResult result;
    const bool toFile = !options.outputFile.empty();
    int pipeFd[2] = {-1, -1};
    if (!toFile && pipe2(pipeFd, O_CLOEXEC) != 0) {
        result.startError = std::string("pipe: ") + std::strerror(errno);
        return result;
    }
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    if (toFile) {
        posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, options.outputFile.c_str(),
                                         O_WRONLY | O_CREAT | O_TRUNC, 0644);
        posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
    } else {
        posix_spawn_file_actions_adddup2(&actions, pipeFd[1], STDOUT_FILENO);
        posix_spawn_file_actions_adddup2(&actions, pipeFd[1], STDERR_FILENO);
    }
    posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
    // Its own process group, so a time limit ends its children too.
    posix_spawnattr_t attributes;
    posix_spawnattr_init(&attributes);
    posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETPGROUP);
    posix_spawnattr_setpgroup(&attributes, 0);

    std::vector<char*> args;
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    pid_t pid = 0;
    const int rc = posix_spawn(&pid, argv[0].c_str(), &actions, &attributes, args.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    posix_spawnattr_destroy(&attributes);
    if (!toFile) close(pipeFd[1]);
    if (rc != 0) {
        if (!toFile) close(pipeFd[0]);
        result.startError = argv[0] + ": " + std::strerror(rc);
        return result;
    }
    result.started = true;
    int status = 0;
    if (!toFile) {
        char buffer[4096];
        for (;;) {
            const ssize_t n = read(pipeFd[0], buffer, sizeof buffer);
            if (n > 0) result.output.append(buffer, static_cast<size_t>(n));
            else if (n == 0 || errno != EINTR) break;
        }
        close(pipeFd[0]);
        while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {}
    } else {
        using Clock = std::chrono::steady_clock;
        const Clock::time_point start = Clock::now();
        for (;;) {
            const pid_t done = waitpid(pid, &status, WNOHANG);
            if (done == pid || (done < 0 && errno != EINTR)) break;
            if (options.stop && result.forwardedSignal == 0)
                if (const int signal = options.stop->load(); signal != 0) {
                    kill(-pid, signal);  // its process group: the terminal's Ctrl-C never reached it
                    result.forwardedSignal = signal;
                }
            if (options.timeLimit > 0 &&
                std::chrono::duration<double>(Clock::now() - start).count() > options.timeLimit) {
                kill(-pid, SIGKILL);
                while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {}
                result.timedOutAfter = options.timeLimit;
                break;
            }
            std::this_thread::sleep_for(std::chrono::milliseconds(20));
        }
    }
    if (WIFEXITED(status)) result.exitCode = WEXITSTATUS(status);
    if (WIFSIGNALED(status)) result.signal = WTERMSIG(status);
    return result;
}

std::string findOnPath(const std::string& name) {
    const char* path = std::getenv("PATH");
    std::istringstream dirs(path ? path : "");
    for (std::string dir; std::getline(dirs, dir, ':');) {
        if (dir.empty()) continue;
        const std::filesystem::path candidate = std::filesystem::path(dir) / name;
        if (access(candidate.c_str(), X_OK) == 0) return candidate.string();
    }
    return "";
}

}  // namespace kneewear
