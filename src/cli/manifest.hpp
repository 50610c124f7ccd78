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
    /// Files being written now, with the hash each will have: written into the manifest
    /// before the files, so that a geodome killed midway (kill -9) leaves a folder whose
    /// every file the manifest still owns, in its old bytes or its new ones (issue 35).
    /// Ascending by name, each once; empty in a finished folder (and then not in the JSON).
    std::vector<ManifestFile> pending;

    const ManifestFile* find(std::string_view name) const;
    /// Whether name is listed, in files or pending.
    bool lists(std::string_view name) const;
    /// Whether bytes of this hash at name are geodome's: what files or pending record.
    bool owns(std::string_view name, std::string_view sha256) const;
    /// Every name in files or pending, ascending, each once.
    std::vector<std::string> names() const;
    /// Adds name, or updates its hash, keeping files sorted; it is no longer pending.
    void record(const std::string& name, std::string_view bytes) {
        recordHash(name, sha256Hex(bytes));
    }
    void recordHash(const std::string& name, const std::string& sha256);
    /// Name is about to be written with this hash (see pending).
    void expect(const std::string& name, const std::string& sha256);
};

/// Two-space indented JSON with a final newline; the same manifest gives the same bytes.
std::string manifestText(const Manifest& m);

/// Throws Error(InvalidInput) saying what is wrong: not JSON, another schema, a file name
/// that is not plain (issue 15: no accepted name leaves the folder), a bad hash.
Manifest parseManifest(std::string_view text);

} // namespace geodome::cli
