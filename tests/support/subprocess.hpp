#pragma once
// Runs the real `vibrogas` executable (VIBROGAS_EXE) in a child process, for tests of behaviour that
// only a whole process has: signals, SIGKILL at a random moment, two commands at once, exit codes.
// The one child-process helper of the tests: the process tests of run, resume and sweep all use it.

#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#ifndef VIBROGAS_EXE
#error "VIBROGAS_EXE must name the vibrogas executable (tests/app/CMakeLists.txt)"
#endif

namespace vg::testing {

// The whole file `path` as bytes ("" when it cannot be read).
inline std::string slurp(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// Where a child's output goes: `log` + ".out" and `log` + ".err", or both into the file `log`.
enum class Logs { Separate, Combined };

class Child {
  public:
    // Starts VIBROGAS_EXE with `args`; stdout and stderr go to files `log` + ".out" / ".err".
    // address_space > 0: the child's RLIMIT_AS in bytes (as `ulimit -v` sets it).
    Child(const std::vector<std::string>& args, const std::string& log, std::size_t address_space = 0)
        : Child(args, log, Logs::Separate, address_space) {}
    // The same, with stdout and stderr both in the file `log` when `logs` is Combined (log()).
    Child(const std::vector<std::string>& args, const std::string& log, Logs logs,
          std::size_t address_space = 0)
        : log_(log), logs_(logs) {
        std::vector<std::string> all{VIBROGAS_EXE};
        all.insert(all.end(), args.begin(), args.end());
        pid_ = ::fork();
        if (pid_ == 0) {
            if (address_space > 0) {
                const rlimit lim{address_space, address_space};
                ::setrlimit(RLIMIT_AS, &lim);
            }
            const bool one = logs == Logs::Combined;
            const int out = ::open((one ? log : log + ".out").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
            const int err = one ? out : ::open((log + ".err").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
            ::dup2(out, 1);
            ::dup2(err, 2);
            std::vector<char*> argv;
            for (auto& a : all) argv.push_back(a.data());
            argv.push_back(nullptr);
            ::execv(argv[0], argv.data());
            ::_exit(127);
        }
        start_ = std::chrono::steady_clock::now();
    }
    Child(const Child&) = delete;
    Child& operator=(const Child&) = delete;
    ~Child() {
        if (!done_) {
            ::kill(pid_, SIGKILL);
            wait_for(60.0);
        }
    }

    pid_t pid() const { return pid_; }
    bool done() {
        poll();
        return done_;
    }
    // Waits up to `seconds`; true if the child exited by then.
    bool wait_for(double seconds) {
        const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
        while (!done()) {
            if (std::chrono::steady_clock::now() > until) return false;
            std::this_thread::sleep_for(std::chrono::milliseconds(5));
        }
        return true;
    }
    // Waits until the child exits; its code().
    int wait() {
        if (!done_ && ::waitpid(pid_, &status_, 0) == pid_) {
            done_ = true;
            end_ = std::chrono::steady_clock::now();
        }
        return code();
    }
    void signal(int sig) const { ::kill(pid_, sig); }
    // True once the child catches `sig` (its handler is installed: SigCgt in /proc/PID/status).
    bool catches(int sig) const {
        std::ifstream status("/proc/" + std::to_string(pid_) + "/status");
        std::string line;
        while (std::getline(status, line)) {
            if (line.rfind("SigCgt:", 0) != 0) continue;
            const unsigned long long mask = std::stoull(line.substr(7), nullptr, 16);
            return (mask >> (sig - 1)) & 1ULL;
        }
        return false;
    }
    // The exit code, or 128 + signal when killed by one (as a shell reports it).
    int code() const { return WIFEXITED(status_) ? WEXITSTATUS(status_) : 128 + WTERMSIG(status_); }
    bool killed_by_signal() const { return WIFSIGNALED(status_); }
    double seconds_alive() const { return std::chrono::duration<double>(end_ - start_).count(); }
    std::chrono::steady_clock::time_point ended() const { return end_; }
    // Logs::Separate: what it wrote on stdout, on stderr; Logs::Combined: log() holds both.
    std::string out() const { return slurp(log_ + ".out"); }
    std::string err() const { return slurp(log_ + ".err"); }
    std::string log() const { return logs_ == Logs::Combined ? slurp(log_) : out() + err(); }

  private:
    void poll() {
        if (done_) return;
        if (::waitpid(pid_, &status_, WNOHANG) == pid_) {
            done_ = true;
            end_ = std::chrono::steady_clock::now();
        }
    }
    std::string log_;
    Logs logs_ = Logs::Separate;
    pid_t pid_ = -1;
    int status_ = 0;
    bool done_ = false;
    std::chrono::steady_clock::time_point start_, end_;
};

// Runs VIBROGAS_EXE with `args` to its end, stdout and stderr both into `log`; its exit code.
inline int run_to_end(const std::vector<std::string>& args, const std::filesystem::path& log) {
    Child c(args, log.string(), Logs::Combined);
    return c.wait();
}

}  // namespace vg::testing
