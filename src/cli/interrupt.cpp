#include "interrupt.hpp"

#include <atomic>
#include <csignal>
#include <cstring>
#include <string>
#include <unistd.h>

namespace geodome::cli {
namespace {

constexpr int kSignals[] = {SIGINT, SIGTERM, SIGHUP};
std::atomic<int> caught{0};
std::atomic<pid_t> owner{0};
std::atomic<pid_t> children[kMaxChildren];
struct sigaction previous[3];
int depth = 0; // guards alive; only the outermost installs and restores

extern "C" void onSignal(int sig) {
    if (::getpid() != owner.load()) { // a child between fork and exec
        ::_exit(128 + sig);
    }
    caught.store(sig);
    for (auto& c : children) {
        const pid_t pid = c.load();
        if (pid > 0) {
            ::kill(pid, sig);
        }
    }
}

} // namespace

Interrupted::Interrupted(int sig)
    : std::runtime_error(std::string("interrupted by ") +
                         (sig == SIGINT    ? "SIGINT"
                          : sig == SIGTERM ? "SIGTERM"
                          : sig == SIGHUP  ? "SIGHUP"
                                           : "a signal") +
                         "; stopped the renders and removed their temporaries"),
      signal(sig) {}

InterruptGuard::InterruptGuard() {
    if (depth++ > 0) {
        return;
    }
    owner.store(::getpid());
    caught.store(0);
    struct sigaction sa;
    std::memset(&sa, 0, sizeof sa);
    sa.sa_handler = onSignal; // no SA_RESTART: a blocking waitpid returns with EINTR
    sigemptyset(&sa.sa_mask);
    for (int i = 0; i < 3; ++i) {
        ::sigaction(kSignals[i], &sa, &previous[i]);
    }
}

InterruptGuard::~InterruptGuard() {
    if (--depth > 0) {
        return;
    }
    for (int i = 0; i < 3; ++i) {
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
    for (auto& c : children) {
        pid_t empty = 0;
        if (c.compare_exchange_strong(empty, pid)) {
            break;
        }
    }
    if (const int sig = caught.load()) { // caught before the child was listed
        ::kill(pid, sig);
    }
}

void forgetChild(pid_t pid) {
    for (auto& c : children) {
        pid_t p = pid;
        c.compare_exchange_strong(p, 0);
    }
}

} // namespace geodome::cli
