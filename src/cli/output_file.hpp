// Output files that are never left half-written: write to a temporary in the same folder,
// then rename over the target.
#pragma once

#include <filesystem>
#include <functional>
#include <ostream>
#include <stdexcept>
#include <string>

namespace geodome::cli {

class OutputError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

/// What a name in a folder is, without following a link (lstat).
enum class Entry { None, File, Link, Folder, Other };
Entry entryAt(const std::filesystem::path& path);

/// The bytes of a file ("" if it cannot be read).
std::string readFile(const std::filesystem::path& path);

/// Calls fill with a stream to a temporary next to path; on success renames it to path.
/// On any failure removes the temporary and throws OutputError naming path.
void writeFileAtomically(const std::filesystem::path& path,
                         const std::function<void(std::ostream&)>& fill);

} // namespace geodome::cli
