// The man page (roff) and the bash completion script, from the program's own definitions.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

namespace geodome::cli {

std::string manPage(const CLI::App& app, const std::string& version);
std::string bashCompletion(const CLI::App& app);

} // namespace geodome::cli
