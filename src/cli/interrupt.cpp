#include "interrupt.hpp"

#include <atomic>
#include <csignal>
#include <cstring>
#include <string>
#include <unistd.h>

namespace geodome::cli {
namespace {

constexpr int kSignals[] = {SIGINT, SIGTERM, SIGHUP, SIGPIPE, SIGQUIT};
constexpr int kSignalCount = sizeof kSignals / sizeof kSignals[0];
std::atomic<int> caught{0};
std::atomic<pid_t> owner{0};
std::atomic<pid_t> children[kMaxChildren];
std::atomic<bool> hadChildren{false}; // since the outermost guard was made
struct sigaction previous[kSignalCount];
int depth = 0; // guards alive; only the outermost installs and restores

extern "C" void onSignal(int sig) {
    if (::getpid() != owner.load()) { // a child between fork and exec
        ::_exit(128 + sig);
    }
    caught.store(sig);
    for (auto& c : children) {
        const pid_t pid = c.load();
        if (pid > 0) {
            ::kill(pid, childSignal(sig));
        }
    }
}

} // namespace

Interrupted::Interrupted(int sig)
    : std::runtime_error(std::string("interrupted by ") +
                         (sig == SIGINT    ? "SIGINT"
                          : sig == SIGTERM ? "SIGTERM"
                          : sig == SIGHUP  ? "SIGHUP"
                          : sig == SIGPIPE ? "SIGPIPE (the output's reader went away)"
                          : sig == SIGQUIT ? "SIGQUIT"
                                           : "a signal") +
                         (hadChildren.load() ? "; stopped the renders and removed their temporaries"
                                             : "; removed the temporaries")),
      signal(sig) {}

int childSignal(int sig) {
    return sig == SIGPIPE || sig == SIGQUIT ? SIGTERM : sig;
}

InterruptGuard::InterruptGuard() {
    if (depth++ > 0) {
        return;
    }
    owner.store(::getpid());
    caught.store(0);
    hadChildren.store(false);
    struct sigaction sa;
    std::memset(&sa, 0, sizeof sa);
    sa.sa_handler = onSignal; // no SA_RESTART: a blocking waitpid returns with EINTR
    sigemptyset(&sa.sa_mask);
    for (int i = 0; i < kSignalCount; ++i) {
        ::sigaction(kSignals[i], &sa, &previous[i]);
    }
}

InterruptGuard::~InterruptGuard() {
    if (--depth > 0) {
        return;
    }
    for (int i = 0; i < kSignalCount; ++i) {
        ::sigaction(kSignals[i], &previous[i], nullptr);
    }
}

int pendingSignal() {
    return caught.load();
}

void throwIfInterrupted() {
    if (const int sig = caught.load()) {
        throw Interrupted(sig);
    }
}

void watchChild(pid_t pid) {
    hadChildren.store(true);
    for (auto& c : children) {
        pid_t empty = 0;
        if (c.compare_exchange_strong(empty, pid)) {
            break;
        }
    }
    if (const int sig = caught.load()) { // caught before the child was listed
        ::kill(pid, childSignal(sig));
    }
}

void forgetChild(pid_t pid) {
    for (auto& c : children) {
        pid_t p = pid;
        c.compare_exchange_strong(p, 0);
    }
}

} // namespace geodome::cli
