// The one owner of starting child programs (openscad, prusa-slicer), apart from what a render
// or a slice does with their output.
//
// A build folder is untrusted, so a child runs confined (issue 21): bubblewrap (bwrap, found
// on PATH) gives it the system read-only (/usr, /etc and the /bin, /lib links), the build
// folder read-only at /in (its working folder), its own temporary folder writable at /out, a
// fresh /tmp, and no network, no home, no other process and no terminal. The folders are
// handed over as open descriptors, so renaming or swapping them by name changes nothing.
// A .scad that imports a file outside the folder fails there, naming it. Without the
// sandbox (--no-sandbox), the child runs in the folder itself, and /out is
// /proc/self/fd/4, the temporary folder's descriptor.
#pragma once

#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <sys/types.h>
#include <vector>

namespace geodome::cli {

/// A child program missing, not starting, or failing (exit 5).
class ToolError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

/// The first executable called name in an absolute PATH folder (a relative entry, such as
/// an empty one, is skipped: it would find programs in whatever folder geodome runs in).
std::optional<std::string> onPath(const std::string& name);

/// Where children run.
struct Sandbox {
    std::string bwrap; // the bubblewrap to confine them with; "" runs them unconfined
};

/// The sandbox to use: bwrap from PATH, or none with confine false. Throws ToolError if bwrap
/// is missing, saying how to get it or to pass --no-sandbox.
Sandbox findSandbox(bool confine);

/// How a child names the folder it reads and the one it writes.
std::string childInput(const Sandbox& s);
std::string childOutput(const Sandbox& s);

/// Starts program (an absolute path) with args, confined as s says: readFolder seen at
/// childInput, writeFolder at childOutput, standard output and error into log, no standard
/// input; with cpu >= 0, on one CPU, the cpu-th (counted round) this process may use, and
/// without address space randomization (else prusa-slicer's threads, and where its paths sit
/// in memory, give G-code that differs from run to run, by seconds on a plate). The child's
/// pid, or -1 with errno.
pid_t spawnChild(const Sandbox& s, const std::string& program, const std::vector<std::string>& args,
                 int readFolder, int writeFolder, int log, int cpu = -1);

/// How many CPUs this process may use, at least 1.
int usableCpus();

/// Checks that the sandbox starts here (user namespaces allowed, bwrap working), by running
/// /usr/bin/true in it with these folders. Throws ToolError naming bwrap's complaint.
void checkSandbox(const Sandbox& s, int readFolder, int writeFolder);

/// How many children this process has started (the fuzz target checks it stays 0).
std::size_t childrenStarted();

/// Text from a file or a child (openscad's log, a prices line, a path), made safe for a
/// terminal: control characters (C0, DEL, C1), invalid UTF-8 and the invisible format and
/// bidirectional controls (U+200B-U+200F, U+202A-U+202E, U+2060-U+2069, U+FEFF) are shown
/// escaped, as \x1b or \u{202e}; everything else is kept (issue 35).
std::string terminalSafe(std::string_view text);

} // namespace geodome::cli
