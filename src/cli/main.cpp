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
#include <cctype>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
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

// How far apart two words are: insertions, deletions, substitutions and swaps of neighbours.
std::size_t editDistance(const std::string& a, const std::string& b) {
    std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
    for (std::size_t i = 0; i <= a.size(); ++i) {
        d[i][0] = i;
    }
    for (std::size_t j = 0; j <= b.size(); ++j) {
        d[0][j] = j;
    }
    for (std::size_t i = 1; i <= a.size(); ++i) {
        for (std::size_t j = 1; j <= b.size(); ++j) {
            d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1,
                                d[i - 1][j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
            if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) {
                d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
            }
        }
    }
    return d[a.size()][b.size()];
}

// The known words nearest to a mistyped one: those it begins, else those within a third of
// its letters (dashes aside; at least one edit); the nearest first, at most three.
std::string nearest(const std::string& typed, const std::vector<std::string>& known) {
    const std::size_t letters = typed.size() - std::min(typed.find_first_not_of('-'), typed.size());
    std::vector<std::pair<std::size_t, std::string>> close, begun;
    for (const std::string& k : known) {
        const std::size_t dist = editDistance(typed, k);
        if (letters >= 2 && k.compare(0, typed.size(), typed) == 0) {
            begun.emplace_back(0, k);
        } else if (dist <= std::max<std::size_t>(1, letters / 3)) {
            close.emplace_back(dist, k);
        }
    }
    if (!begun.empty()) {
        close = begun;
    }
    std::stable_sort(close.begin(), close.end(),
                     [](const auto& x, const auto& y) { return x.first < y.first; });
    std::string out;
    for (std::size_t i = 0; i < close.size() && i < 3; ++i) {
        out += (i == 0                                            ? ""
                : i + 1 == std::min<std::size_t>(close.size(), 3) ? " or "
                                                                  : ", ") +
               close[i].second;
    }
    return out;
}

// What each command's arguments are, with an example, for a missing one.
std::string argumentsOf(const std::string& command) {
    if (command == "render") {
        return "render takes the build folder: geodome render dome --only hubs";
    }
    if (command == "build") {
        return "build takes KIND M N (or --from FOLDER/geodome.json): geodome build gd 3 0 "
               "--cut 5/8 --radius 2m -o dome";
    }
    const std::string tail =
        command == "analyze" ? " --cut 1/2 --radius 2m --section emt-1 --material steel --load self"
        : command == "export" ? " --format obj > gd30.obj"
                              : " --radius 2m";
    return command + " takes KIND M N, the kind gd or gp and two whole numbers: geodome " +
           command + " gd 3 0" + tail;
}

// Unknown options, before CLI11 sees them: each is named with the nearest known ones.
void checkOptionNames(const CLI::App& cmd, const std::vector<std::string>& args) {
    std::vector<std::string> longs, shorts;
    for (const CLI::Option* o : cmd.get_options()) {
        for (const std::string& l : o->get_lnames()) {
            longs.push_back("--" + l);
        }
        for (const std::string& sn : o->get_snames()) {
            shorts.push_back("-" + sn);
        }
    }
    for (std::size_t i = 2; i < args.size(); ++i) {
        const std::string& a = args[i];
        if (a == "--") {
            return;
        }
        if (a.size() > 2 && a.compare(0, 2, "--") == 0) {
            const std::string name = a.substr(0, a.find('='));
            if (std::find(longs.begin(), longs.end(), name) == longs.end()) {
                const std::string near = nearest(name, longs);
                throw Usage("unknown option " + name + " for " + cmd.get_name() +
                            (near.empty() ? "" : "; did you mean " + near + "?"));
            }
        } else if (a.size() == 2 && a[0] == '-' && std::isalpha(static_cast<unsigned char>(a[1])) &&
                   std::find(shorts.begin(), shorts.end(), a) == shorts.end()) {
            throw Usage("unknown option " + a + " for " + cmd.get_name());
        }
    }
}

bool isNumber(const std::string& t) {
    return !t.empty() && (std::isdigit(static_cast<unsigned char>(t.back())) != 0) &&
           t.find_first_not_of("0123456789./+-eE") == std::string::npos;
}

bool endsWith(const std::string& t, const std::string& tail) {
    return t.size() >= tail.size() && t.compare(t.size() - tail.size(), tail.size(), tail) == 0;
}

// A value typed with a space before its unit, unquoted: "--radius 2 m" arrives as two words.
// Joined again when the second is a unit (or the inches after feet, or the fraction of a
// mixed number) and the first is a number given to an option, since neither word alone can
// be meant: "--radius 2 m", "--kerf 1 1/8in", "--radius 6ft 6in", "--load snow=1 kPa".
std::vector<std::string> joinSplitValues(const std::vector<std::string>& argv) {
    static const std::vector<std::string> kUnitWords{
        "mm", "cm", "m",   "in",  "ft",  "inch", "inches", "foot", "feet", "\"",
        "'",  "pa", "kpa", "mpa", "gpa", "psf",  "n",      "kn",   "lbf"};
    std::vector<std::string> out;
    for (const std::string& word : argv) {
        std::string t = word;
        if (out.size() >= 2) {
            const std::string& prev = out.back();
            const std::string& option = out[out.size() - 2];
            const bool valueOfOption =
                (option.size() > 1 && option[0] == '-' && !isNumber(option) && option != "-j" &&
                 option != "--jobs") ||
                (prev.compare(0, 2, "--") == 0 && prev.find('=') != std::string::npos);
            std::string lowered = t;
            for (char& c : lowered) {
                c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
            }
            const std::size_t eq = prev.find('=');
            const std::string prevNumber = eq == std::string::npos ? prev : prev.substr(eq + 1);
            const bool unit =
                std::find(kUnitWords.begin(), kUnitWords.end(), lowered) != kUnitWords.end() &&
                !prev.empty() && std::isdigit(static_cast<unsigned char>(prev.back()));
            const bool fraction = prevNumber.find_first_not_of("0123456789") == std::string::npos &&
                                  !prevNumber.empty() && t.find('/') != std::string::npos &&
                                  std::isdigit(static_cast<unsigned char>(t[0])) &&
                                  t.find_first_not_of("0123456789/") != std::string::npos;
            const bool inches = (endsWith(prev, "ft") || endsWith(prev, "'")) &&
                                std::isdigit(static_cast<unsigned char>(t[0])) &&
                                (endsWith(lowered, "in") || endsWith(t, "\""));
            if (valueOfOption && (unit || fraction || inches) && !t.empty()) {
                out.back() += " " + t;
                continue;
            }
        }
        out.push_back(t);
    }
    return out;
}

// The command line with a "gd3" that ran the kind and its index together written apart
// ("geodome info gd 3 0"), if it has one.
std::optional<std::string> withKindApart(const std::vector<std::string>& args) {
    std::string fixed = "geodome";
    bool joined = false;
    for (std::size_t i = 1; i < args.size(); ++i) {
        const std::string& a = args[i];
        const bool kindAndNumber = a.size() > 2 &&
                                   (a.compare(0, 2, "gd") == 0 || a.compare(0, 2, "gp") == 0 ||
                                    a.compare(0, 2, "GD") == 0 || a.compare(0, 2, "GP") == 0) &&
                                   a.find_first_not_of("0123456789", 2) == std::string::npos;
        fixed += " " + (kindAndNumber ? a.substr(0, 2) + " " + a.substr(2) : a);
        joined = joined || kindAndNumber;
    }
    return joined ? std::optional(fixed) : std::nullopt;
}

// Parses args into app's options (CLI11 reads them in reverse); a missing argument says
// what the command takes, with an example. Returns the exit code of --help or --version,
// or nullopt to go on and run the command.
std::optional<int> parseArguments(CLI::App& app, const std::vector<std::string>& args,
                                  const Command* command, const std::string& first) {
    try {
        std::vector<std::string> reversed(args.rbegin(), args.rend() - 1); // CLI11's order
        app.parse(reversed);
    } catch (const CLI::RequiredError& e) {
        // A missing argument: say what the command takes, with an example, and a "gd3" that
        // ran the kind and its index together.
        std::string why = e.what();
        bool positional = false;
        if (command != nullptr) {
            const std::vector<CLI::Option*> options = command->app->get_options();
            positional = std::any_of(options.begin(), options.end(), [](const CLI::Option* o) {
                return o->get_positional() && o->get_required() && o->count() == 0;
            });
        }
        if (positional) {
            const std::optional<std::string> fixed = withKindApart(args);
            why += fixed ? "; write the kind and the numbers apart: " + *fixed
                         : "; " + argumentsOf(first);
        }
        throw Usage(why);
    } catch (const KindJoined& e) {
        // The kind is read as it is parsed, before CLI11 finds the missing index.
        throw Usage(std::string(e.what()) + "; write the kind and the numbers apart: " +
                    withKindApart(args).value_or("geodome"));
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return app.exit(e);
    } catch (const CLI::Success& e) {
        return app.exit(e); // --printer list: listed, nothing else to do
    } catch (const CLI::ParseError& e) {
        throw Usage(e.what());
    }
    return std::nullopt;
}

// fit --apply: the same options, as build, at the radius (or hub offset) fit found; nullopt
// when fit was not asked to apply.
std::optional<std::vector<std::string>> fitApplied(const std::vector<std::string>& args,
                                                   const std::string& first) {
    const std::string radius = fitAppliedRadius(), offset = fitAppliedOffset();
    if (first == "fit" && (!radius.empty() || !offset.empty())) {
        const std::string searched = radius.empty() ? "--hub-offset" : "--radius";
        std::vector<std::string> build{args[0], "build"};
        for (std::size_t i = 2; i < args.size(); ++i) {
            const std::string& a = args[i];
            if (a == "--apply") {
                continue;
            }
            if (a == "--best" || a == "--step" || a == searched ||
                (searched == "--radius" && a == "-r")) {
                ++i; // and its value
                continue;
            }
            if (a.rfind("--best=", 0) == 0 || a.rfind("--step=", 0) == 0 ||
                a.rfind(searched + "=", 0) == 0) {
                continue;
            }
            build.push_back(a);
        }
        build.insert(build.end(), {searched, radius.empty() ? offset : radius});
        return build;
    }
    return std::nullopt;
}

int run(const std::vector<std::string>& argv) {
    // geodome paper ...: build --paper (issue 24), a paper model's net alone.
    if (argv.size() > 1 && argv[1] == "paper") {
        std::vector<std::string> build{argv[0], "build", "--paper"};
        build.insert(build.end(), argv.begin() + 2, argv.end());
        return run(build);
    }
    const std::size_t argc = argv.size();
    CLI::App app{"geodome: geodesic domes and Goldberg polyhedra, GD(m,n) and GP(m,n), for "
                 "makers"};
    app.require_subcommand(1);
    app.set_version_flag("--version", "geodome " GEODOME_VERSION " (commit " GEODOME_COMMIT ")");
    const std::vector<Command> commands{
        addExportCommand(app), addInfoCommand(app),    addCutlistCommand(app), addBuildCommand(app),
        addRenderCommand(app), addAnalyzeCommand(app), addFitCommand(app)};
    std::string names;
    for (const Command& c : commands) {
        names += (names.empty() ? "" : ", ") + c.app->get_name();
    }
    const std::string first = argc > 1 ? argv[1] : std::string();
    // What the build makes the man page and the completion from (not in --help).
    if (first == "--help-man" || first == "--help-bash-completion") {
        const std::string text =
            first == "--help-man" ? manPage(app, GEODOME_VERSION) : bashCompletion(app);
        std::fwrite(text.data(), 1, text.size(), stdout);
        return std::fflush(stdout) == 0 ? kOk : kOutput;
    }
    const auto command = std::find_if(commands.begin(), commands.end(),
                                      [&](const Command& c) { return c.app->get_name() == first; });
    if (first.empty()) {
        throw Usage("name a command: " + names);
    }
    if (first[0] != '-' && command == commands.end()) {
        std::vector<std::string> known;
        for (const Command& c : commands) {
            known.push_back(c.app->get_name());
        }
        const std::string near = nearest(first, known);
        throw Usage("unknown command '" + first + "'" +
                    (near.empty() ? "" : "; did you mean " + near + "?") + " The commands are " +
                    names);
    }
    std::vector<std::string> args = joinSplitValues(argv);
    if (command != commands.end()) {
        checkOptionNames(*command->app, args);
    }
    if (const std::optional<int> done =
            parseArguments(app, args, command != commands.end() ? &*command : nullptr, first)) {
        return *done;
    }
    for (const Command& c : commands) {
        if (*c.app) {
            c.run();
        }
    }
    if (const auto build = fitApplied(args, first)) {
        std::fflush(stdout);
        return run(*build);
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
        // One line, whatever a file or a child put into the message (issue 35).
        std::fprintf(stderr, "geodome: error: %s\n", terminalSafe(what).c_str());
        return code;
    };
    try {
        return run(std::vector<std::string>(argv, argv + argc));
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
        // fmt's failed write to standard output (a long table fills the buffer before the
        // last flush), or a file system call's error.
        if (e.code() == std::errc::no_space_on_device &&
            dynamic_cast<const std::filesystem::filesystem_error*>(&e) == nullptr) {
            return fail(kOutput, "cannot write to standard output: the disk is full");
        }
        return fail(kOutput, std::string("cannot write: ") + e.what());
    } catch (const std::exception& e) {
        return fail(kInternal, std::string("internal error: ") + e.what());
    }
}
