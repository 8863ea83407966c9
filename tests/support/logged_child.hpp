#pragma once
// A child process whose stdout and stderr go to one log file, started and waited for by pid: for
// process tests that pass the binary's path themselves (subprocess.hpp's Child keeps two logs and
// runs VIBROGAS_EXE).

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace vg::testing {

// The whole file `path` as bytes ("" when it cannot be read).
inline std::string slurp(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

// Starts `binary` with `args`, its stdout and stderr both to `log`; returns the child's pid (exit
// 127 when it cannot be executed). For tests that signal the child and read one combined log.
inline pid_t start_logged(const char* binary, const std::vector<std::string>& args, const std::string& log) {
    const pid_t pid = ::fork();
    if (pid == 0) {
        const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        ::dup2(fd, 1);
        ::dup2(fd, 2);
        std::vector<char*> argv{const_cast<char*>(binary)};
        for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
        argv.push_back(nullptr);
        ::execv(binary, argv.data());
        ::_exit(127);
    }
    return pid;
}

// Waits for `pid`: its exit code, or 128 + signal when a signal ended it (as a shell reports it).
inline int wait_for_exit(pid_t pid) {
    int status = 0;
    ::waitpid(pid, &status, 0);
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

}  // namespace vg::testing
