// Starting a helper program (the plotting scripts) without a shell: the
// program and its arguments go to posix_spawn as a vector, so no character
// of a user's folder name is ever interpreted (quotes, ';', '$', spaces).
#pragma once

#include <atomic>
#include <string>
#include <vector>

namespace kneewear {

/// How a program run by runProcess() ended.
struct ProcessResult {
    bool started = false;     ///< false: posix_spawn failed (startError says why)
    int exitCode = -1;        ///< the program's exit status; -1 if it did not exit normally
    int signal = 0;           ///< the signal that ended it, 0 if none
    double timedOutAfter = 0; ///< s: killed (SIGKILL, with its process group) at ProcessOptions::timeLimit; 0 if not
    int forwardedSignal = 0;  ///< the ProcessOptions::stop signal sent to its process group, 0 if none
    std::string output;       ///< its standard output and standard error, interleaved
    std::string startError;   ///< why it could not be started

    bool succeeded() const { return started && exitCode == 0 && signal == 0; }
    /// "exit status 3", "killed by signal 9 (Killed)", "timed out after 20 s"
    /// or "could not start: ...".
    std::string describeEnd() const;
};

/// Runs `argv[0]` (an absolute path, not searched on PATH) with arguments
/// `argv`, waits for it, and returns its status and captured output. No
/// shell is involved. Throws std::invalid_argument for an empty argv.
ProcessResult runProcess(const std::vector<std::string>& argv);

struct ProcessOptions {
    std::string outputFile;   ///< standard output and error go here (created or truncated), not to ProcessResult::output
    double timeLimit = 0;     ///< s; > 0: kill the program and its children (its own process group) after this long
    /// When it becomes non-zero (a signal handler of the caller's sets it),
    /// that signal is sent to the program's process group, and runProcess
    /// waits for the program to end. Needs an output file, as a time limit.
    const std::atomic<int>* stop = nullptr;
};

/// As above, with the output in a file, an optional time limit and stop
/// signal (both need an output file). Throws std::invalid_argument otherwise.
ProcessResult runProcess(const std::vector<std::string>& argv, const ProcessOptions& options);

/// The absolute path of `name` found on $PATH (or "" if none), for
/// runProcess, which does not search.
std::string findOnPath(const std::string& name);

}  // namespace kneewear
