// The one owner of writing into a folder: a build folder, an --csv folder, the folder of an
// -o file. A shared build folder is data, and anyone who can write to it while geodome runs
// is treated as an attacker, so (issue 21):
// - the folder is opened once (O_DIRECTORY | O_NOFOLLOW) and every name in it is reached
//   through that handle (openat, renameat, unlinkat, mkdirat), never by a path again;
// - a file is written to a fresh temporary (O_CREAT | O_EXCL | O_NOFOLLOW), written and
//   fsynced through that same descriptor, renamed into place, and checked to be the inode
//   that was written: a name swapped for a link meanwhile is removed and the write fails;
// - reads open with O_NOFOLLOW | O_NONBLOCK and take only plain files (a FIFO cannot hang
//   geodome), up to a stated size;
// - a build takes the folder's lock (flock on the folder itself, so nothing is left behind),
//   and a second writer is told who holds it;
// - a file the maker changed is moved aside into .geodome-replaced/<UTC time>/, never lost.
// git's lockfile.c and tempfile.c play this part for every git command that writes.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <ostream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace geodome::cli {

/// An output that could not be written (exit 4).
class OutputError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

/// The folder is locked by another geodome (exit 7).
class FolderBusy : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

/// What a name in a folder is, without following a link.
enum class Entry { None, File, Link, Folder, Other };

class Folder {
  public:
    /// Opens path as a folder, making it (and missing parents) first if create. Throws
    /// OutputError if it is a link (naming where it points), not a folder, or cannot be
    /// opened.
    static Folder open(const std::string& path, bool create);

    Folder(Folder&& other) noexcept;
    Folder& operator=(Folder&& other) noexcept;
    Folder(const Folder&) = delete;
    Folder& operator=(const Folder&) = delete;
    ~Folder();

    int fd() const { return fd_; }
    /// The path it was opened by, for messages only.
    const std::string& path() const { return path_; }
    /// path/name, for messages only.
    std::string shown(std::string_view name) const;

    Entry entry(std::string_view name) const;
    /// The bytes of name, or nullopt if there is none. Throws Error(InvalidInput) if it is
    /// anything but a plain file (a link, a FIFO, a folder) or larger than limit.
    std::optional<std::string> read(std::string_view name, std::size_t limit) const;
    /// Writes bytes as name, atomically (see the top of this file). Throws OutputError.
    void write(std::string_view name, std::string_view bytes) const;
    /// The same, with fill writing the bytes to a stream (a large mesh is never held whole).
    /// An exception from fill removes the temporary and goes on.
    void write(std::string_view name, const std::function<void(std::ostream&)>& fill) const;
    /// Removes name (a file or link, never what a link points to). Throws OutputError.
    void remove(std::string_view name) const;
    /// Moves each name into .geodome-replaced/<stamp>/ (made here, a fresh folder: stamp,
    /// or stamp-2, ...). Returns that folder's path relative to this one.
    std::string moveAside(const std::vector<std::string>& names, const std::string& stamp) const;

    /// Takes the folder's lock for the life of this Folder (released when it closes). With
    /// wait, waits for it; else throws FolderBusy naming the process that holds it.
    void lock(bool wait) const;
    /// With the lock held: removes what a geodome killed mid-write left behind, its
    /// .NAME.tmp-PID-HEX files and .geodome-render-PID-HEX folders, where process PID is
    /// gone (and the older names without a pid). Returns how many it removed.
    std::size_t sweepLeftovers() const;

    /// A fresh private folder inside this one (mode 0700, a random name after prefix),
    /// removed with its files when the TempFolder goes.
    class TempFolder;
    TempFolder makeTemp(std::string_view prefix) const;

  private:
    Folder(int fd, std::string path) : fd_(fd), path_(std::move(path)) {}
    int fd_ = -1;
    std::string path_;
};

class Folder::TempFolder {
  public:
    TempFolder(TempFolder&& other) noexcept;
    TempFolder(const TempFolder&) = delete;
    TempFolder& operator=(const TempFolder&) = delete;
    TempFolder& operator=(TempFolder&&) = delete;
    ~TempFolder();
    const Folder& folder() const { return folder_; }
    int fd() const { return folder_.fd(); }
    /// Free bytes on its file system (to tell a full disk from a failed render).
    unsigned long long freeBytes() const;

  private:
    friend class Folder;
    TempFolder(const Folder& parent, std::string name, Folder folder);
    const Folder* parent_;
    std::string name_;
    Folder folder_;
};

/// The names in the folder open as folder (not . and ..), sorted; nullopt if it cannot be
/// read. Through a descriptor of its own, so folder's own reading position is untouched.
std::optional<std::vector<std::string>> entryNames(int folder);

/// The current UTC time as 20261216T023154Z, for .geodome-replaced/.
std::string utcStamp();

/// The bytes of a file the user named (--prices FILE): a plain file only (a FIFO, a device
/// or a folder is refused at once, never waited on), read up to limit and refused past it,
/// also when it grows while read. Throws Error(InvalidInput) as "<what> <path> <why>".
std::string readInputFile(const std::string& path, std::size_t limit, const std::string& what);

/// Writes text to an -o FILE the user named: to standard output for "" and "-"; in place
/// for anything that is not a plain file (a FIFO, a device, /dev/stdout); else atomically
/// through the folder that holds it (a link to a plain file: the file it points to).
void writeOutput(const std::string& path, std::string_view text);
void writeOutput(const std::string& path, const std::function<void(std::ostream&)>& fill);

} // namespace geodome::cli
