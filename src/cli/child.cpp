#include "child.hpp"

#include "emit/file_names.hpp"

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <fmt/format.h>
#include <sched.h>
#include <sstream>
#include <sys/personality.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

namespace geodome::cli {
namespace fs = std::filesystem;
namespace {

std::atomic<std::size_t> started{0};

// The fds a child gets: its folders as 3 (read) and 4 (write).
constexpr int kReadFd = 3, kWriteFd = 4;

bool isExecutable(const fs::path& p) {
    std::error_code ec;
    return fs::is_regular_file(p, ec) && ::access(p.c_str(), X_OK) == 0;
}

// bwrap's arguments for the system, read-only: /usr and /etc, and the top-level links into
// /usr (/bin, /lib, /lib64 on a merged-/usr system) as links, or as folders where they are.
std::vector<std::string> systemBinds() {
    std::vector<std::string> out{"--ro-bind", "/usr", "/usr", "--ro-bind", "/etc", "/etc"};
    for (const char* top : {"/bin", "/sbin", "/lib", "/lib32", "/lib64", "/libx32"}) {
        std::error_code ec;
        if (fs::is_symlink(top, ec)) {
            out.insert(out.end(), {"--symlink", fs::read_symlink(top, ec).string(), top});
        } else if (fs::is_directory(top, ec)) {
            out.insert(out.end(), {"--ro-bind", top, top});
        }
    }
    out.insert(out.end(), {"--ro-bind-try", "/var/cache/fontconfig", "/var/cache/fontconfig"});
    return out;
}

std::vector<std::string> sandboxArgs(const Sandbox& s, const std::string& program) {
    std::vector<std::string> a{s.bwrap,
                               "--unshare-all",
                               "--die-with-parent",
                               "--new-session",
                               "--clearenv",
                               "--setenv",
                               "PATH",
                               "/usr/local/bin:/usr/bin:/bin",
                               "--setenv",
                               "HOME",
                               "/tmp",
                               "--setenv",
                               "LC_ALL",
                               "C.UTF-8"};
    const auto sys = systemBinds();
    a.insert(a.end(), sys.begin(), sys.end());
    a.insert(a.end(), {"--proc", "/proc", "--dev", "/dev", "--tmpfs", "/tmp"});
    // A program named outside the system (--openscad ~/bin/openscad): that file too.
    if (!program.starts_with("/usr/")) {
        a.insert(a.end(), {"--ro-bind", program, program});
    }
    a.insert(a.end(), {"--ro-bind-fd", std::to_string(kReadFd), "/in", "--bind-fd",
                       std::to_string(kWriteFd), "/out", "--chdir", "/in", "--"});
    a.push_back(program);
    return a;
}

} // namespace

std::optional<std::string> onPath(const std::string& name) {
    const char* path = std::getenv("PATH");
    std::istringstream dirs(path ? path : "");
    std::string dir;
    while (std::getline(dirs, dir, ':')) {
        if (dir.empty() || dir.front() != '/') {
            continue;
        }
        const fs::path candidate = fs::path(dir) / name;
        if (isExecutable(candidate)) {
            return candidate.string();
        }
    }
    return std::nullopt;
}

Sandbox findSandbox(bool confine) {
    if (!confine) {
        return {};
    }
    if (auto found = onPath("bwrap")) {
        return {*found};
    }
    throw ToolError("openscad and prusa-slicer run confined by bubblewrap, which was not found on "
                    "PATH: install it (apt-get install bubblewrap, or tools/setup), or render "
                    "unconfined with --no-sandbox");
}

std::string childInput(const Sandbox& s) {
    return s.bwrap.empty() ? "." : "/in";
}

std::string childOutput(const Sandbox& s) {
    return s.bwrap.empty() ? "/proc/self/fd/" + std::to_string(kWriteFd) : "/out";
}

pid_t spawnChild(const Sandbox& s, const std::string& program, const std::vector<std::string>& args,
                 int readFolder, int writeFolder, int log, int cpu) {
    // The cpu-th CPU this process may use (counted round), chosen before the fork.
    cpu_set_t one;
    CPU_ZERO(&one);
    if (cpu >= 0) {
        cpu_set_t allowed;
        CPU_ZERO(&allowed);
        if (::sched_getaffinity(0, sizeof allowed, &allowed) == 0 && CPU_COUNT(&allowed) > 0) {
            int k = cpu % CPU_COUNT(&allowed);
            for (int c = 0; c < CPU_SETSIZE; ++c) {
                if (CPU_ISSET(c, &allowed) && k-- == 0) {
                    CPU_SET(c, &one);
                    break;
                }
            }
        }
    }
    std::vector<std::string> all =
        s.bwrap.empty() ? std::vector<std::string>{program} : sandboxArgs(s, program);
    all.insert(all.end(), args.begin(), args.end());
    std::vector<const char*> argv;
    for (const std::string& a : all) {
        argv.push_back(a.c_str());
    }
    argv.push_back(nullptr);
    ++started;
    const pid_t pid = ::fork();
    if (pid != 0) {
        return pid;
    }
    // The child: only async-signal-safe calls from here to exec.
    // Its own handle on the read folder (a new open file description: the build's lock
    // stays with geodome), the write folder, the log, and nothing else.
    const int in = ::openat(readFolder, ".", O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    const int out = ::fcntl(writeFolder, F_DUPFD_CLOEXEC, 10);
    const int logFd = ::fcntl(log, F_DUPFD_CLOEXEC, 10);
    const int null = ::open("/dev/null", O_RDONLY | O_CLOEXEC);
    if (in < 0 || out < 0 || logFd < 0 || null < 0 || ::dup2(null, 0) < 0 || ::dup2(logFd, 1) < 0 ||
        ::dup2(logFd, 2) < 0 || ::dup2(in, kReadFd) < 0 || ::dup2(out, kWriteFd) < 0) {
        ::_exit(126);
    }
    ::close_range(kWriteFd + 1, ~0U, 0);
    sigset_t none;
    sigemptyset(&none);
    ::sigprocmask(SIG_SETMASK, &none, nullptr);
    ::signal(SIGPIPE, SIG_DFL);
    if (s.bwrap.empty() && ::fchdir(kReadFd) != 0) {
        ::_exit(126);
    }
    if (cpu >= 0 && CPU_COUNT(&one) == 1 && ::sched_setaffinity(0, sizeof one, &one) != 0) {
        ::_exit(126);
    }
    // The same addresses every run too: prusa-slicer orders some paths by where they sit in
    // memory, so on one CPU its G-code still differed from run to run under ASLR.
    if (cpu >= 0 && ::personality(static_cast<unsigned long>(::personality(0xffffffff)) |
                                  ADDR_NO_RANDOMIZE) < 0) {
        ::_exit(126);
    }
    ::execv(argv[0], const_cast<char* const*>(argv.data()));
    const char* why = std::strerror(errno);
    const char* head = "ERROR: cannot run ";
    (void)!::write(2, head, std::strlen(head));
    (void)!::write(2, argv[0], std::strlen(argv[0]));
    (void)!::write(2, ": ", 2);
    (void)!::write(2, why, std::strlen(why));
    (void)!::write(2, "\n", 1);
    ::_exit(127);
}

int usableCpus() {
    cpu_set_t allowed;
    CPU_ZERO(&allowed);
    return ::sched_getaffinity(0, sizeof allowed, &allowed) == 0 ? std::max(1, CPU_COUNT(&allowed))
                                                                 : 1;
}

void checkSandbox(const Sandbox& s, int readFolder, int writeFolder) {
    if (s.bwrap.empty()) {
        return;
    }
    char name[] = "/tmp/geodome-sandbox-XXXXXX";
    const int log = ::mkstemp(name);
    if (log < 0) {
        throw ToolError(std::string("cannot check the sandbox: ") + std::strerror(errno));
    }
    ::unlink(name);
    const pid_t pid = spawnChild(s, "/usr/bin/true", {}, readFolder, writeFolder, log);
    int status = 0;
    while (pid > 0 && ::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    std::string said(512, '\0');
    const ssize_t got = ::pread(log, said.data(), said.size(), 0);
    ::close(log);
    said.resize(got > 0 ? static_cast<std::size_t>(got) : 0);
    said = said.substr(0, said.find('\n'));
    if (pid < 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        throw ToolError("the sandbox for openscad and prusa-slicer does not start here" +
                        (said.empty() ? std::string() : " (" + said + ")") +
                        "; render unconfined with --no-sandbox, if you trust this folder");
    }
}

std::size_t childrenStarted() {
    return started.load();
}

std::string terminalSafe(std::string_view text) {
    std::string out;
    out.reserve(text.size());
    for (std::size_t i = 0; i < text.size();) {
        const CodePoint c = decodeUtf8(text, i);
        if (c.length == 0 || c.value < 0x20 || c.value == 0x7f) {
            out += fmt::format("\\x{:02x}", static_cast<unsigned char>(text[i]));
            ++i;
            continue;
        }
        if (isHiddenCodePoint(c.value)) {
            out += fmt::format("\\u{{{:04x}}}", static_cast<unsigned>(c.value));
        } else {
            out.append(text.substr(i, c.length));
        }
        i += c.length;
    }
    return out;
}

} // namespace geodome::cli
