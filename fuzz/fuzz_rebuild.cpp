// build --from with any manifest (issue 21: the manifest is data). The manifest is the
// input, in a folder of its own beside a file of the maker's; the rebuild goes into a
// folder next to them. Whatever the manifest says, the rebuild starts no program (it cannot
// ask for --stl, --openscad or --slice), changes nothing outside its output folder (no -o,
// no --from of its own, no path), and either refuses with one of geodome's errors or
// builds. Domes larger than GD(4,4) are skipped, to keep each run short.
#include "cli/args.hpp"
#include "cli/child.hpp"
#include "fuzz.hpp"

#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <unistd.h>

using namespace geodome;
namespace fs = std::filesystem;

namespace {

const fs::path& root() {
    static const fs::path r = [] {
        std::string t = (fs::temp_directory_path() / "geodome-fuzz-rebuild-XXXXXX").string();
        if (!::mkdtemp(t.data())) {
            std::abort();
        }
        fs::create_directories(fs::path(t) / "in");
        std::ofstream(fs::path(t) / "victim.txt") << "the maker's\n";
        static std::string made = t;
        std::atexit([] {
            std::error_code ec;
            fs::remove_all(made, ec);
        });
        return fs::path(t);
    }();
    return r;
}

// Every entry below dir but out/, with its bytes.
std::map<std::string, std::string> outside(const fs::path& dir) {
    std::map<std::string, std::string> m;
    for (auto it = fs::recursive_directory_iterator(dir); it != fs::recursive_directory_iterator();
         ++it) {
        const std::string rel = fs::relative(it->path(), dir).string();
        if (rel == "out") {
            it.disable_recursion_pending();
            continue;
        }
        std::ostringstream bytes;
        if (it->is_regular_file() && !it->is_symlink()) {
            bytes << std::ifstream(it->path(), std::ios::binary).rdbuf();
        }
        m[rel] = it->is_symlink() ? "link" : bytes.str();
    }
    return m;
}

// A dome too large to build quickly (m or n past 4), or a manifest that is not one: the
// rebuild would refuse it or take long; skip.
bool tooLarge(std::string_view text) {
    const auto j = nlohmann::json::parse(text.begin(), text.end(), nullptr, false);
    if (j.is_discarded() || !j.is_object() || !j.contains("arguments") ||
        !j["arguments"].is_array()) {
        return false; // refused at once
    }
    int positional = 0;
    for (const auto& a : j["arguments"]) {
        if (!a.is_string()) {
            return false;
        }
        const std::string s = a.get<std::string>();
        if (!s.empty() && s[0] != '-' && ++positional >= 2 && positional <= 3 &&
            (s.size() > 1 || s[0] > '4')) {
            return true;
        }
    }
    return false;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text = fuzz::text(data, size);
    if (size > (1 << 16) || tooLarge(text)) {
        return 0;
    }
    const fs::path& r = root();
    fs::remove_all(r / "out");
    std::ofstream(r / "in" / "geodome.json", std::ios::binary | std::ios::trunc)
        .write(text.data(), static_cast<std::streamsize>(text.size()));
    const auto before = outside(r);
    const std::size_t started = cli::childrenStarted();
    const std::string from = (r / "in" / "geodome.json").string(), out = (r / "out").string();
    const char* argv[] = {"geodome", "build", "--from", from.c_str(), "-o", out.c_str()};
    // build's report goes nowhere; standard output is the fuzzer's again after.
    std::fflush(stdout);
    const int saved = ::dup(1), null = ::open("/dev/null", O_WRONLY);
    ::dup2(null, 1);
    try {
        CLI::App app;
        const cli::Command build = cli::addBuildCommand(app);
        app.parse(6, argv);
        build.run();
    } catch (const Error&) {
    } catch (const cli::Usage&) {
    } catch (const cli::OutputError&) {
    } catch (const cli::ToolError&) {
    } catch (const cli::FolderBusy&) {
    } catch (const Mechanism&) {
    } catch (const CLI::ParseError&) {
    }
    std::fflush(stdout);
    ::dup2(saved, 1);
    ::close(saved);
    ::close(null);
    fuzz::require(cli::childrenStarted() == started, "a manifest starts no program");
    fuzz::require(outside(r) == before, "a rebuild changes nothing outside its folder");
    return 0;
}
