// Runs the built strata executable with arguments, capturing its exit code and output.
#pragma once

#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <string>
#include <vector>

namespace strata::test {

struct RunResult {
    int exitCode = -1;
    std::string output;  ///< stdout and stderr together
};

/// Runs `strata ARGS` through the shell (ARGS is shell text) and waits for it.
inline RunResult RunStrata(const std::string& args) {
    RunResult r;
    const std::string command = "'" STRATA_EXE "' " + args + " 2>&1";
    FILE* pipe = popen(command.c_str(), "r");
    if (!pipe) return r;
    std::array<char, 4096> buffer;
    size_t n;
    while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0)
        r.output.append(buffer.data(), n);
    const int status = pclose(pipe);
    r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return r;
}

/// `strata ARGS` started in the background, its stdout and stderr into `log`. With
/// `fileSizeLimit` > 0 no file it writes may grow past that many bytes (RLIMIT_FSIZE, with
/// SIGXFSZ ignored: a write past it fails with EFBIG, as on a full disk). -1 if it cannot start.
inline pid_t SpawnStrata(const std::vector<std::string>& args, const std::string& log,
                         rlim_t fileSizeLimit = 0) {
    std::vector<std::string> all = {STRATA_EXE};
    all.insert(all.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (std::string& a : all) argv.push_back(a.data());
    argv.push_back(nullptr);
    const pid_t pid = fork();
    if (pid != 0) return pid;
    // The child: only async-signal-safe calls until exec.
    const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd < 0) _exit(127);
    dup2(fd, 1);
    dup2(fd, 2);
    if (fileSizeLimit > 0) {
        const rlimit limit{fileSizeLimit, fileSizeLimit};
        signal(SIGXFSZ, SIG_IGN);
        setrlimit(RLIMIT_FSIZE, &limit);
    }
    execv(argv[0], argv.data());
    _exit(127);
}

/// The exit code of a SpawnStrata child, or 128 + the signal that ended it (the shell's way).
inline int WaitStrata(pid_t pid) {
    int status = 0;
    if (waitpid(pid, &status, 0) != pid) return -1;
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

}  // namespace strata::test
