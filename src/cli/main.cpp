// geodome's command line: the only place that reads argv and decides where files go. Each
// command lives in its own file (export.cpp, info.cpp, cutlist.cpp, build.cpp, render.cpp);
// this registers them, runs the one asked for and turns errors into exit codes.
//
// Exit codes: 0 done; 1 internal error; 2 bad input or usage; 3 too large for memory;
// 4 an output could not be written (standard output too: a full disk, a closed pipe);
// 5 openscad is missing or a render failed; 6 the frame is a mechanism; 7 the folder is in
// use by another geodome; 128 + N stopped by signal N (130 SIGINT, 143 SIGTERM, 129 SIGHUP,
// 141 SIGPIPE, 131 SIGQUIT) after removing its temporaries. Every error is one line on
// stderr.
#include "args.hpp"
#include "docs.hpp"
#include "folder.hpp"
#include "interrupt.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <malloc.h>
#include <new>
#include <string>
#include <sys/mman.h>
#include <system_error>
#include <unistd.h>
#include <vector>

namespace geodome::cli {
namespace {

enum Exit {
    kOk = 0,
    kInternal = 1,
    kBadInput = 2,
    kTooLarge = 3,
    kOutput = 4,
    kTool = 5,
    kMechanism = 6,
    kBusy = 7
};

int run(int argc, char** argv) {
    CLI::App app{"geodome: geodesic domes and Goldberg polyhedra, GD(m,n) and GP(m,n), for "
                 "makers"};
    app.require_subcommand(1);
    app.set_version_flag("--version", "geodome " GEODOME_VERSION " (commit " GEODOME_COMMIT ")");
    const std::vector<Command> commands{addExportCommand(app),  addInfoCommand(app),
                                        addCutlistCommand(app), addBuildCommand(app),
                                        addRenderCommand(app),  addAnalyzeCommand(app)};
    std::string names;
    for (const Command& c : commands) {
        names += (names.empty() ? "" : ", ") + c.app->get_name();
    }
    const std::string first = argc > 1 ? argv[1] : "";
    // What the build makes the man page and the completion from (not in --help).
    if (first == "--help-man" || first == "--help-bash-completion") {
        const std::string text =
            first == "--help-man" ? manPage(app, GEODOME_VERSION) : bashCompletion(app);
        std::fwrite(text.data(), 1, text.size(), stdout);
        return std::fflush(stdout) == 0 ? kOk : kOutput;
    }
    const bool known = std::any_of(commands.begin(), commands.end(),
                                   [&](const Command& c) { return c.app->get_name() == first; });
    if (first.empty()) {
        throw Usage("name a command: " + names);
    }
    if (first[0] != '-' && !known) {
        throw Usage("unknown command '" + first + "': the commands are " + names);
    }
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        throw Usage(e.what());
    }
    for (const Command& c : commands) {
        if (*c.app) {
            c.run();
        }
    }
    // Every write is checked, standard output's too: a full disk or a closed pipe is exit 4.
    std::cout.flush();
    if (!std::cout || std::fflush(stdout) != 0 || std::ferror(stdout)) {
        throw OutputError(std::string("cannot write to standard output: ") +
                          (errno == ENOSPC ? "the disk is full" : std::strerror(errno)));
    }
    return kOk;
}

} // namespace
} // namespace geodome::cli

namespace {

// A large dome allocates and frees arrays of hundreds of megabytes, one stage after another,
// and on a virtual machine the kernel is slow to hand out fresh pages: 4 KiB page faults
// were half of `cutlist gp 100 100`'s time. So:
// - Freed memory stays in the heap, to be reused (glibc would unmap large blocks and trim the
//   heap, and every stage would fault them in again). The program is short-lived.
// - One thread's heap for all threads, and that heap grown in steps of 512 MiB (address
//   space, not memory) at once, so that one madvise asks for transparent huge pages for
//   all of it: one fault per 2 MiB touched. Memory past the first step, or everywhere
//   where transparent huge pages are off, is faulted in as before.
void tuneHeap() {
    constexpr std::size_t kStep = std::size_t{512} << 20, kHuge = std::size_t{2} << 20;
    mallopt(M_MMAP_THRESHOLD, 1 << 30);
    mallopt(M_TRIM_THRESHOLD, 1 << 30);
    mallopt(M_ARENA_MAX, 1);
    mallopt(M_TOP_PAD, static_cast<int>(kStep));
    const auto before = reinterpret_cast<std::uintptr_t>(sbrk(0));
    void* volatile grow = std::malloc(kHuge); // volatile: not elided with its free
    std::free(grow);
    const auto after = reinterpret_cast<std::uintptr_t>(sbrk(0));
    const std::uintptr_t begin = (before + kHuge - 1) / kHuge * kHuge, end = after / kHuge * kHuge;
    if (end > begin) {
        madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE); // a hint: may fail
    }
}

} // namespace

int main(int argc, char** argv) {
    using namespace geodome::cli;
    tuneHeap();
    auto fail = [](int code, const std::string& what) {
        std::fflush(stdout);
        std::fprintf(stderr, "geodome: error: %s\n", what.c_str());
        return code;
    };
    try {
        return run(argc, argv);
    } catch (const Usage& e) {
        return fail(kBadInput, std::string(e.what()) + " (see geodome --help)");
    } catch (const geodome::Error& e) {
        return fail(e.code() == geodome::ErrorCode::TooLarge ? kTooLarge : kBadInput, e.what());
    } catch (const geodome::Mechanism& e) {
        return fail(kMechanism, e.what());
    } catch (const OutputError& e) {
        return fail(kOutput, e.what());
    } catch (const FolderBusy& e) {
        return fail(kBusy, e.what());
    } catch (const ToolError& e) {
        return fail(kTool, e.what());
    } catch (const Interrupted& e) {
        return fail(128 + e.signal, e.what());
    } catch (const std::bad_alloc&) {
        return fail(kTooLarge, "out of memory");
    } catch (const std::system_error& e) {
        // fmt's failed write to standard output, or a file system call's error.
        return fail(kOutput, std::string("cannot write: ") + e.what());
    } catch (const std::exception& e) {
        return fail(kInternal, std::string("internal error: ") + e.what());
    }
}
