// Running the geodome program the way a user does, from a test: a real process, with its
// standard output, standard error and exit code.
#pragma once

#include <cstddef>
#include <filesystem>
#include <map>
#include <string>

namespace geodome::test {

struct Run {
    int code = -1;
    std::string out, err;
};

/// build/geodome with these arguments; env is prefixed to the shell command (VAR=value ...).
Run runGeodome(const std::string& args, const std::string& env = "");

/// A folder of this test process's own, emptied when first asked for.
std::filesystem::path scratch();

std::string slurp(const std::filesystem::path& file);

/// Newlines in s.
std::size_t lines(const std::string& s);

/// Writes text to file (for setting up a folder as a maker or an attacker would).
void writeFile(const std::filesystem::path& file, const std::string& text);

/// Every entry below root (links as links, "-> target"; folders as "<folder>"), with its
/// bytes: a snapshot to compare; empty if root is not there.
std::map<std::string, std::string> snapshot(const std::filesystem::path& root);

} // namespace geodome::test
