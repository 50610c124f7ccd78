// Clean interrupts. While an InterruptGuard lives, SIGINT, SIGTERM, SIGHUP (a closed
// terminal), SIGPIPE (a closed pipe: `render DIR | head -1`) and SIGQUIT do not kill geodome
// at once: the handler forwards the signal (SIGTERM for SIGPIPE and SIGQUIT) to every child
// registered with watchChild and records it; the code that owns temporaries notices
// (pendingSignal, throwIfInterrupted), removes them and throws Interrupted, and main exits
// 128 + the signal number (130 for SIGINT, 143 for SIGTERM).
#pragma once

#include <stdexcept>
#include <sys/types.h>

namespace geodome::cli {

struct Interrupted : std::runtime_error {
    explicit Interrupted(int signal);
    int signal;
};

/// The signal a caught one is forwarded to children as.
int childSignal(int signal);

/// Guards nest: an inner one (the renderer's inside a build) changes nothing.
class InterruptGuard {
  public:
    InterruptGuard();
    ~InterruptGuard();
    InterruptGuard(const InterruptGuard&) = delete;
    InterruptGuard& operator=(const InterruptGuard&) = delete;
};

/// The signal caught since the guard was made, or 0.
int pendingSignal();
/// Throws Interrupted if a signal was caught.
void throwIfInterrupted();

/// Children to forward a caught signal to (at most kMaxChildren at once).
inline constexpr int kMaxChildren = 64;
void watchChild(pid_t pid);
void forgetChild(pid_t pid);

} // namespace geodome::cli
