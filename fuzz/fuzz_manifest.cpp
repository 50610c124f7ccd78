// A build folder's manifest (geodome.json): any bytes parse or throw geodome::Error. Every
// file it lists is a plain name in the folder (issue 15), and a parsed manifest written out
// again parses to the same one, byte for byte when written once more.
#include "cli/manifest.hpp"
#include "core/error.hpp"
#include "emit/file_names.hpp"
#include "fuzz.hpp"

using namespace geodome;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    cli::Manifest m;
    try {
        m = cli::parseManifest(fuzz::text(data, size));
    } catch (const Error&) {
        return 0;
    }
    for (const cli::ManifestFile& f : m.files) {
        fuzz::require(fileNameProblem(f.name, "").empty(), "a listed file is a plain name");
        fuzz::require(f.name.find('/') == std::string::npos, "no listed file leaves the folder");
    }
    const std::string once = cli::manifestText(m);
    const std::string twice = cli::manifestText(cli::parseManifest(once));
    fuzz::require(once == twice, "a manifest round-trips");
    return 0;
}
