// Runs the built strata executable with arguments, capturing its exit code and output.
#pragma once

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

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

}  // namespace strata::test
