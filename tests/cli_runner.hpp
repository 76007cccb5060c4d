// The test suites' one way to run a program as a user does: a child process with its arguments
// (no shell in between), its own environment changes, stdout and stderr captured into files, and
// its exit code; plus the helpers the kill tests wait with. Each suite's scratch folder and the
// file helpers are tests/test_files.hpp's (the portable part, which the browser build's tests use).
//
//   const cli_runner::Scratch scratch("cli");              // $TMPDIR/shadestep-cli-<pid>/
//   const cli_runner::Run r = cli_runner::run_cli(cli_runner::words("render a.json -o b.png"), scratch.root());
//   EXPECT_EQ(r.code, 0) << r.err;
//
// SHADESTEP_CLI (the `shadestep` executable) comes from tests/CMakeLists.txt. Everything that
// runs in the child between fork() and exec is prepared beforehand (argv, envp, the open log
// files): the test executables have threads, and a forked child may only make async-signal-safe calls.
#pragma once

#include "test_files.hpp"

#include <gtest/gtest.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;  // POSIX's process environment: read, never written, to build a child's

namespace cli_runner {

namespace fs = std::filesystem;

// The portable part (tests/test_files.hpp), under the names the suites that run programs use.
using test_files::Scratch;
using test_files::slurp;
using test_files::write_file;

// A finished child: its exit code (-1 if a signal ended it), its stdout and stderr.
struct Run {
    int code = -1;
    std::string out, err;
};

// One change to the child's environment: set `name` to `*value`, or unset it (nullopt).
struct EnvChange {
    std::string name;
    std::optional<std::string> value;
};

// Where a child started with logs folder L writes: L/stdout.log and L/stderr.log.
inline fs::path stdout_log(const fs::path& logs) { return logs / "stdout.log"; }
inline fs::path stderr_log(const fs::path& logs) { return logs / "stderr.log"; }
inline bool is_log(const std::string& file_name) { return file_name == "stdout.log" || file_name == "stderr.log"; }

// An argument line split at its spaces, for tests that write their arguments as one string. The
// words are passed as they are, so the line must need no shell: a quote, backslash, `$`, `<`,
// `>`, `|`, `;`, `&`, `*` or `?` in it fails the test (pass a vector of arguments instead).
inline std::vector<std::string> words(const std::string& line) {
    if (line.find_first_of("'\"\\$<>|;&*?`") != std::string::npos)
        ADD_FAILURE() << "cli_runner::words: \"" << line << "\" needs a shell; pass the arguments one by one";
    std::vector<std::string> out;
    std::istringstream in(line);
    for (std::string w; in >> w;) out.push_back(w);
    return out;
}

// This process's environment with `changes` applied, as "NAME=value" strings.
inline std::vector<std::string> child_environment(const std::vector<EnvChange>& changes) {
    std::vector<std::string> env;
    for (char** e = environ; *e != nullptr; ++e) {
        const std::string entry = *e;
        bool changed = false;
        for (const EnvChange& c : changes) changed = changed || entry.compare(0, c.name.size() + 1, c.name + "=") == 0;
        if (!changed) env.push_back(entry);
    }
    for (const EnvChange& c : changes)
        if (c.value) env.push_back(c.name + "=" + *c.value);
    return env;
}

inline std::vector<char*> pointers(std::vector<std::string>& strings) {
    std::vector<char*> out;
    for (std::string& s : strings) out.push_back(s.data());
    out.push_back(nullptr);
    return out;
}

// Start `program` with `args`, stdout and stderr into `logs` (truncated), the environment
// changed by `env`; returns the child's pid (wait for it with wait_for, or kill it). A program
// that cannot be started exits 127, as from a shell.
inline pid_t spawn(const std::string& program, const std::vector<std::string>& args, const fs::path& logs,
                   const std::vector<EnvChange>& env = {}) {
    std::vector<std::string> argv_strings{program};
    argv_strings.insert(argv_strings.end(), args.begin(), args.end());
    std::vector<std::string> env_strings = child_environment(env);
    std::vector<char*> argv = pointers(argv_strings), envp = pointers(env_strings);
    const int out = ::open(stdout_log(logs).c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    const int err = ::open(stderr_log(logs).c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    EXPECT_TRUE(out >= 0 && err >= 0) << "cannot create the logs in " << logs << ": " << std::strerror(errno);
    const pid_t pid = ::fork();
    if (pid == 0) {
        if (out >= 0) ::dup2(out, 1);  // dup2 clears close-on-exec on 1 and 2 only
        if (err >= 0) ::dup2(err, 2);
        ::execve(argv[0], argv.data(), envp.data());
        ::_exit(127);
    }
    if (out >= 0) ::close(out);
    if (err >= 0) ::close(err);
    EXPECT_GE(pid, 0) << "fork: " << std::strerror(errno);
    return pid;
}

// Wait for the child `pid` started with logs folder `logs`; its exit code and what it wrote.
inline Run wait_for(pid_t pid, const fs::path& logs) {
    int status = 0;
    Run r;
    if (::waitpid(pid, &status, 0) == pid && WIFEXITED(status)) r.code = WEXITSTATUS(status);
    r.out = slurp(stdout_log(logs));
    r.err = slurp(stderr_log(logs));
    return r;
}

inline Run run(const std::string& program, const std::vector<std::string>& args, const fs::path& logs,
               const std::vector<EnvChange>& env = {}) {
    return wait_for(spawn(program, args, logs, env), logs);
}

// Where `program` is on PATH, as a shell's `command -v` finds it (the first executable file of
// that name); nullopt when it is not installed.
inline std::optional<fs::path> on_path(const std::string& program) {
    const char* path = std::getenv("PATH");
    std::istringstream dirs(path != nullptr ? path : "");
    for (std::string dir; std::getline(dirs, dir, ':');) {
        const fs::path p = fs::path(dir.empty() ? "." : dir) / program;
        std::error_code ec;
        if (fs::is_regular_file(p, ec) && ::access(p.c_str(), X_OK) == 0) return p;
    }
    return std::nullopt;
}

// An installed program (pdfinfo, xvfb-run...) looked up on PATH and run as above; when it is not
// installed, exit code 127 and "PROGRAM: not found" on stderr, as from a shell.
inline Run run_installed(const std::string& program, const std::vector<std::string>& args, const fs::path& logs,
                         const std::vector<EnvChange>& env = {}) {
    const std::optional<fs::path> found = on_path(program);
    if (!found) return Run{127, "", program + ": not found\n"};
    return run(found->string(), args, logs, env);
}

// A program and its arguments as one line, for a failure message (an argument with a space in
// it between single quotes).
inline std::string command_line(const std::string& program, const std::vector<std::string>& args) {
    std::string line = program;
    for (const std::string& a : args) line += " " + (a.find(' ') == std::string::npos ? a : "'" + a + "'");
    return line;
}

// The same for the `shadestep` CLI this build made.
inline pid_t spawn_cli(const std::vector<std::string>& args, const fs::path& logs, const std::vector<EnvChange>& env = {}) {
    return spawn(SHADESTEP_CLI, args, logs, env);
}
inline Run run_cli(const std::vector<std::string>& args, const fs::path& logs, const std::vector<EnvChange>& env = {}) {
    return run(SHADESTEP_CLI, args, logs, env);
}

// The child's CPU time so far (all its threads, user + system), from /proc/<pid>/stat; -1 if gone.
inline double cpu_ms(pid_t pid) {
    std::ifstream f("/proc/" + std::to_string(pid) + "/stat");
    std::string stat((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
    const std::size_t close = stat.rfind(')');  // the command name may hold spaces
    if (close == std::string::npos) return -1;
    std::istringstream rest(stat.substr(close + 2));
    std::string field;
    long long utime = 0, stime = 0;
    for (int i = 3; i <= 15 && rest >> field; ++i) {  // fields 14 and 15 (1-based): utime, stime
        if (i == 14) utime = std::stoll(field);
        if (i == 15) stime = std::stoll(field);
    }
    return double(utime + stime) * 1000.0 / double(::sysconf(_SC_CLK_TCK));
}

// Wait until the child has done `busy_ms` of CPU work and is still running: the process's own
// sign of how far it got, where a fixed delay depends on the build's and the machine's speed.
// Returns false if the child exited first (it is then reaped: do not wait for it again).
inline bool wait_until_busy(pid_t pid, double busy_ms) {
    for (;;) {
        int status = 0;
        if (::waitpid(pid, &status, WNOHANG) != 0) return false;
        if (cpu_ms(pid) >= busy_ms) return true;
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
}

}  // namespace cli_runner
