// A build folder's manifest, geodome.json (schema geodome.build/1): the command that made
// the folder, every option's value, the geodome version, and each file the build wrote with
// its SHA-256. It is what lets a rebuild remove the previous build's files, refuse to
// overwrite a file the maker edited, and rebuild the folder from itself (build --from).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

namespace geodome::cli {

/// The SHA-256 of bytes, as 64 lowercase hex digits.
std::string sha256Hex(std::string_view bytes);

struct ManifestFile {
    std::string name;   // a plain file name in the folder (fileNameProblem)
    std::string sha256; // 64 lowercase hex digits
};

struct Manifest {
    std::string version;                // geodome's, that wrote it
    std::string command;                // for people: the command line, shell-quoted
    std::vector<std::string> arguments; // build's own, without -o, --force and --from
    nlohmann::json options;             // every build option's value, given or default
    std::vector<ManifestFile> files;    // ascending by name, each once

    const ManifestFile* find(std::string_view name) const;
    /// Adds name, or updates its hash, keeping files sorted.
    void record(const std::string& name, std::string_view bytes) {
        recordHash(name, sha256Hex(bytes));
    }
    void recordHash(const std::string& name, const std::string& sha256);
};

/// Two-space indented JSON with a final newline; the same manifest gives the same bytes.
std::string manifestText(const Manifest& m);

/// Throws Error(InvalidInput) saying what is wrong: not JSON, another schema, a file name
/// that is not plain (issue 15: no accepted name leaves the folder), a bad hash.
Manifest parseManifest(std::string_view text);

} // namespace geodome::cli
