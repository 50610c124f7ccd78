#include "folder.hpp"

#include "core/error.hpp"

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <dirent.h>
#include <fcntl.h>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <sstream>
#include <streambuf>
#include <sys/file.h>
#include <sys/random.h>
#include <sys/stat.h>
#include <sys/statvfs.h>
#include <sys/sysmacros.h>
#include <unistd.h>

namespace geodome::cli {
namespace fs = std::filesystem;
namespace {

constexpr const char* kReplaced = ".geodome-replaced";

std::string errnoText() {
    return std::strerror(errno);
}

// 12 random hex digits: a temporary's name no one can guess ahead.
std::string randomSuffix() {
    unsigned char bytes[6] = {};
    std::size_t got = 0;
    while (got < sizeof bytes) {
        const ssize_t n = ::getrandom(bytes + got, sizeof bytes - got, 0);
        if (n < 0 && errno != EINTR) {
            throw OutputError("cannot name a temporary file: getrandom: " + errnoText());
        }
        got += n > 0 ? static_cast<std::size_t>(n) : 0;
    }
    static const char* hex = "0123456789abcdef";
    std::string out;
    for (unsigned char b : bytes) {
        out += hex[b >> 4];
        out += hex[b & 15];
    }
    return out;
}

// A stream onto a file descriptor (which it does not own); a failed write sets badbit and
// keeps errno in error().
class FdBuf : public std::streambuf {
  public:
    explicit FdBuf(int fd) : fd_(fd) { setp(buf_, buf_ + sizeof buf_); }
    int error() const { return error_; }

  protected:
    int_type overflow(int_type c) override {
        if (!flush()) {
            return traits_type::eof();
        }
        if (!traits_type::eq_int_type(c, traits_type::eof())) {
            *pptr() = traits_type::to_char_type(c);
            pbump(1);
        }
        return traits_type::not_eof(c);
    }
    int sync() override { return flush() ? 0 : -1; }

  private:
    bool flush() {
        const char* p = pbase();
        while (p < pptr()) {
            const ssize_t n = ::write(fd_, p, static_cast<std::size_t>(pptr() - p));
            if (n < 0) {
                if (errno == EINTR) {
                    continue;
                }
                error_ = errno;
                return false;
            }
            p += n;
        }
        setp(buf_, buf_ + sizeof buf_);
        return true;
    }
    int fd_;
    int error_ = 0;
    char buf_[1 << 16];
};

// Fills fd through a stream; the errno of a failed write, or 0.
int fillFd(int fd, const std::function<void(std::ostream&)>& fill) {
    FdBuf buf(fd);
    std::ostream out(&buf);
    fill(out);
    out.flush();
    if (!out) {
        return buf.error() ? buf.error() : EIO;
    }
    return 0;
}

// The process holding a flock on the file with this device and inode, from /proc/locks
// ("1: FLOCK  ADVISORY  WRITE 4144 08:01:1234 0 EOF"); 0 if none is listed.
long lockHolder(dev_t dev, ino_t ino) {
    std::ifstream in("/proc/locks");
    std::string line;
    while (std::getline(in, line)) {
        std::istringstream s(line);
        std::string index, kind, mode, access, id;
        long pid = 0;
        if (!(s >> index >> kind >> mode >> access >> pid >> id) || kind != "FLOCK") {
            continue;
        }
        unsigned major = 0, minor = 0;
        unsigned long long inode = 0;
        if (std::sscanf(id.c_str(), "%x:%x:%llu", &major, &minor, &inode) == 3 &&
            major == ::major(dev) && minor == ::minor(dev) && inode == ino) {
            return pid;
        }
    }
    return 0;
}

// Removes every entry of the folder open as fd (files, links, and folders in it, through
// their own handles), leaving fd's folder itself.
void emptyFolder(int fd) {
    const std::optional<std::vector<std::string>> listed = entryNames(fd);
    const std::vector<std::string> names = listed.value_or(std::vector<std::string>{});
    for (const std::string& n : names) {
        if (::unlinkat(fd, n.c_str(), 0) == 0 || errno != EISDIR) {
            continue;
        }
        const int sub = ::openat(fd, n.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
        if (sub >= 0) {
            emptyFolder(sub);
            ::close(sub);
            ::unlinkat(fd, n.c_str(), AT_REMOVEDIR);
        }
    }
}

// Closes a descriptor when it goes.
struct FdCloser {
    int fd;
    ~FdCloser() { ::close(fd); }
};

// 1 MiB, 64 KiB, 100 bytes: a limit for a message.
std::string sizeText(std::size_t bytes) {
    if (bytes >= (std::size_t{1} << 20) && bytes % (std::size_t{1} << 20) == 0) {
        return std::to_string(bytes >> 20) + " MiB";
    }
    if (bytes >= 1024 && bytes % 1024 == 0) {
        return std::to_string(bytes >> 10) + " KiB";
    }
    return std::to_string(bytes) + " bytes";
}

// Reads fd, a plain file of `size` bytes as fstat saw it, to its end and closes it, at most
// limit bytes: over that before reading, past it while reading (a file that grows, a /proc
// file) or on a failed read, `why` says so ("is 3221225472 bytes, over the 1 MiB geodome
// reads") and nothing is returned.
std::string readWhole(int fd, off_t size, std::size_t limit, std::string& why) {
    const FdCloser closer{fd};
    if (static_cast<unsigned long long>(size) > limit) {
        why = fmt::format("is {} bytes, over the {} geodome reads", size, sizeText(limit));
        return {};
    }
    std::string out;
    char buf[1 << 16];
    for (;;) {
        const ssize_t got = ::read(fd, buf, sizeof buf);
        if (got < 0 && errno == EINTR) {
            continue;
        }
        if (got < 0) {
            why = "cannot be read: " + errnoText();
            return {};
        }
        if (got == 0) {
            return out;
        }
        out.append(buf, static_cast<std::size_t>(got));
        if (out.size() > limit) {
            why = "grew past the " + sizeText(limit) + " geodome reads";
            return {};
        }
    }
}

bool sameFile(const struct stat& a, const struct stat& b) {
    return a.st_dev == b.st_dev && a.st_ino == b.st_ino;
}

// path without trailing "/" and "/." components: "T/./" is "T", "/" stays "/", "." stays ".".
std::string folderItself(std::string path) {
    for (;;) {
        if (path.size() > 1 && path.back() == '/') {
            path.pop_back();
        } else if (path.size() > 2 && path.ends_with("/.")) {
            path.resize(path.size() - 2);
        } else {
            break;
        }
    }
    return path;
}

// The process that made a temporary named "...tmp-<pid>-<hex>" or "<prefix><pid>-<hex>",
// from the digits after `from`; 0 if the name carries none.
long pidIn(std::string_view name, std::size_t from) {
    long pid = 0;
    std::size_t i = from;
    for (; i < name.size() && i < from + 10 && name[i] >= '0' && name[i] <= '9'; ++i) {
        pid = pid * 10 + (name[i] - '0');
    }
    const bool shaped = i > from && i < name.size() && name[i] == '-' &&
                        name.size() - i - 1 == 12 &&
                        name.find_first_not_of("0123456789abcdef", i + 1) == std::string_view::npos;
    return shaped ? pid : 0;
}

// Whether a process of this pid still runs (EPERM: it does, as another user).
bool alive(long pid) {
    return pid > 0 && (::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM);
}

} // namespace

std::optional<std::vector<std::string>> entryNames(int folder) {
    // A descriptor of its own: a dup would share (and leave at the end) the offset of folder.
    const int copy = ::openat(folder, ".", O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    DIR* d = copy < 0 ? nullptr : ::fdopendir(copy);
    if (!d) {
        if (copy >= 0) {
            ::close(copy);
        }
        return std::nullopt;
    }
    std::vector<std::string> names;
    while (const dirent* e = ::readdir(d)) {
        const std::string n = e->d_name;
        if (n != "." && n != "..") {
            names.push_back(n);
        }
    }
    ::closedir(d);
    std::sort(names.begin(), names.end());
    return names;
}

Folder Folder::open(const std::string& given, bool create) {
    if (given.empty()) {
        throw OutputError("no folder was named");
    }
    // "T/", "T/." and "T/./" name T itself: without the tail, lstat and O_NOFOLLOW see T
    // (a link is refused), where with it the kernel would follow the link first (issue 35).
    const std::string path = folderItself(given);
    struct stat st;
    if (::lstat(path.c_str(), &st) == 0 && S_ISLNK(st.st_mode)) {
        std::error_code ec;
        const std::string target = fs::read_symlink(path, ec).string();
        struct stat to;
        const bool there = ::stat(path.c_str(), &to) == 0;
        throw OutputError("cannot use folder " + path + ": it is a symbolic link to " + target +
                          (there ? "; name that folder itself" : ", which does not exist"));
    }
    if (create) {
        std::error_code ec;
        fs::create_directories(path, ec);
        if (ec && ::lstat(path.c_str(), &st) != 0) {
            throw OutputError("cannot write to folder " + path + ": " + ec.message());
        }
    }
    const int fd = ::open(path.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
    if (fd < 0) {
        const std::string why = errno == ENOTDIR ? std::string("it is not a folder")
                                : errno == ELOOP ? std::string("it is a symbolic link")
                                                 : errnoText();
        throw OutputError((create ? "cannot write to folder " : "cannot open folder ") + path +
                          ": " + why);
    }
    Folder f(fd, path);
    if (create && ::faccessat(fd, ".", W_OK, AT_EACCESS) != 0) {
        throw OutputError("cannot write to folder " + path + ": " + errnoText());
    }
    return f;
}

Folder::Folder(Folder&& other) noexcept : fd_(other.fd_), path_(std::move(other.path_)) {
    other.fd_ = -1;
}

Folder& Folder::operator=(Folder&& other) noexcept {
    if (this != &other) {
        if (fd_ >= 0) {
            ::close(fd_);
        }
        fd_ = other.fd_;
        path_ = std::move(other.path_);
        other.fd_ = -1;
    }
    return *this;
}

Folder::~Folder() {
    if (fd_ >= 0) {
        ::close(fd_);
    }
}

std::string Folder::shown(std::string_view name) const {
    return (fs::path(path_) / std::string(name)).string();
}

Entry Folder::entry(std::string_view name) const {
    struct stat st;
    if (::fstatat(fd_, std::string(name).c_str(), &st, AT_SYMLINK_NOFOLLOW) != 0) {
        return Entry::None;
    }
    return S_ISLNK(st.st_mode)   ? Entry::Link
           : S_ISREG(st.st_mode) ? Entry::File
           : S_ISDIR(st.st_mode) ? Entry::Folder
                                 : Entry::Other;
}

std::optional<std::string> Folder::read(std::string_view name, std::size_t limit) const {
    const std::string n(name);
    auto refuse = [&](const std::string& why) -> std::optional<std::string> {
        throw Error(ErrorCode::InvalidInput, shown(name) + " " + why);
    };
    struct stat before;
    if (::fstatat(fd_, n.c_str(), &before, AT_SYMLINK_NOFOLLOW) != 0) {
        if (errno == ENOENT) {
            return std::nullopt;
        }
        return refuse("cannot be read: " + errnoText());
    }
    if (S_ISLNK(before.st_mode)) {
        return refuse("is a symbolic link; geodome reads only plain files in a build folder");
    }
    if (!S_ISREG(before.st_mode)) {
        return refuse("is not a plain file; geodome reads only plain files in a build folder");
    }
    const int fd =
        ::openat(fd_, n.c_str(), O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
    if (fd < 0) {
        return refuse("cannot be read: " + errnoText());
    }
    struct stat st;
    if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode) || !sameFile(st, before)) {
        ::close(fd);
        return refuse("changed while geodome read it; is another program changing the folder?");
    }
    std::string why;
    std::string out = readWhole(fd, st.st_size, limit, why);
    return why.empty() ? std::optional<std::string>(std::move(out)) : refuse(why);
}

void Folder::write(std::string_view name, std::string_view bytes) const {
    write(name, [&](std::ostream& out) { out.write(bytes.data(), std::streamsize(bytes.size())); });
}

void Folder::write(std::string_view name, const std::function<void(std::ostream&)>& fill) const {
    const std::string n(name);
    auto fail = [&](const std::string& why) {
        throw OutputError("cannot write " + shown(name) + ": " + why);
    };
    if (entry(n) == Entry::Folder) {
        fail("it is a folder");
    }
    // A fresh temporary beside it, made here and never through a link.
    std::string tmp;
    int fd = -1;
    for (int attempt = 0; fd < 0 && attempt < 100; ++attempt) {
        tmp = "." + n.substr(0, 200) + ".tmp-" + std::to_string(::getpid()) + "-" + randomSuffix();
        fd = ::openat(fd_, tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
        if (fd < 0 && errno != EEXIST) {
            fail(errnoText());
        }
    }
    if (fd < 0) {
        fail("no fresh temporary name");
    }
    struct stat written;
    ::fstat(fd, &written);
    // Removes the temporary if it is still the file written (else it is not ours to remove).
    auto dropTemp = [&] {
        struct stat now;
        if (::fstatat(fd_, tmp.c_str(), &now, AT_SYMLINK_NOFOLLOW) == 0 && sameFile(now, written)) {
            ::unlinkat(fd_, tmp.c_str(), 0);
        }
    };
    int error = 0;
    try {
        error = fillFd(fd, fill);
    } catch (...) {
        dropTemp();
        ::close(fd);
        throw;
    }
    if (error == 0 && ::fsync(fd) != 0) {
        error = errno;
    }
    // The descriptor stays open until the name is checked: a file closed while unlinked
    // frees its inode, and a link made then could get the same number.
    const auto closeFd = [&] {
        const int closed = ::close(fd);
        fd = -1;
        return closed;
    };
    if (error != 0) {
        dropTemp();
        closeFd();
        fail(error == ENOSPC ? "the disk is full" : std::strerror(error));
    }
    if (::renameat(fd_, tmp.c_str(), fd_, n.c_str()) != 0) {
        const int why = errno;
        dropTemp();
        closeFd();
        fail(why == ENOENT ? "its temporary was removed while geodome wrote it; is another "
                             "program changing the folder?"
                           : std::strerror(why));
    }
    // The name must now be the file written: if the temporary was swapped for something else
    // (a link out of the folder), that is what the rename put in place, and it goes.
    struct stat placed;
    if (::fstatat(fd_, n.c_str(), &placed, AT_SYMLINK_NOFOLLOW) != 0 || !S_ISREG(placed.st_mode) ||
        !sameFile(placed, written)) {
        if (::fstatat(fd_, n.c_str(), &placed, AT_SYMLINK_NOFOLLOW) == 0 &&
            !S_ISDIR(placed.st_mode) && !sameFile(placed, written)) {
            ::unlinkat(fd_, n.c_str(), 0);
        }
        closeFd();
        fail("its temporary was replaced while geodome wrote it; is another program changing "
             "the folder?");
    }
    if (closeFd() != 0) {
        fail(errnoText());
    }
}

void Folder::remove(std::string_view name) const {
    if (::unlinkat(fd_, std::string(name).c_str(), 0) != 0 && errno != ENOENT) {
        throw OutputError("cannot remove " + shown(name) + ": " + errnoText());
    }
}

std::string Folder::moveAside(const std::vector<std::string>& names,
                              const std::string& stamp) const {
    if (::mkdirat(fd_, kReplaced, 0755) != 0 && errno != EEXIST) {
        throw OutputError("cannot make " + shown(kReplaced) + ": " + errnoText());
    }
    const int top = ::openat(fd_, kReplaced, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
    if (top < 0) {
        throw OutputError("cannot open " + shown(kReplaced) + ": " + errnoText());
    }
    const Folder replaced(top, shown(kReplaced));
    std::string name;
    for (int k = 1;; ++k) {
        name = k == 1 ? stamp : stamp + "-" + std::to_string(k);
        if (::mkdirat(replaced.fd_, name.c_str(), 0755) == 0) {
            break;
        }
        if (errno != EEXIST || k > 1000) {
            throw OutputError("cannot make " + replaced.shown(name) + ": " + errnoText());
        }
    }
    const int sub =
        ::openat(replaced.fd_, name.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
    if (sub < 0) {
        throw OutputError("cannot open " + replaced.shown(name) + ": " + errnoText());
    }
    const Folder into(sub, replaced.shown(name));
    for (const std::string& n : names) {
        if (::renameat(fd_, n.c_str(), into.fd_, n.c_str()) != 0 && errno != ENOENT) {
            throw OutputError("cannot move " + shown(n) + " aside into " + into.path_ + ": " +
                              errnoText());
        }
    }
    return std::string(kReplaced) + "/" + name;
}

void Folder::lock(bool wait) const {
    while (::flock(fd_, LOCK_EX | (wait ? 0 : LOCK_NB)) != 0) {
        if (errno == EINTR) {
            continue;
        }
        if (errno != EWOULDBLOCK) {
            throw OutputError("cannot lock folder " + path_ + ": " + errnoText());
        }
        struct stat st;
        ::fstat(fd_, &st);
        const long pid = lockHolder(st.st_dev, st.st_ino);
        throw FolderBusy(path_ + " is in use by another geodome" +
                         (pid > 0 ? " (process " + std::to_string(pid) + ")" : std::string()) +
                         "; wait for it to finish, or add --wait");
    }
    sweepLeftovers(); // no other geodome writes here now: a killed one's temporaries go
}

std::size_t Folder::sweepLeftovers() const {
    const std::vector<std::string> names = entryNames(fd_).value_or(std::vector<std::string>{});
    constexpr std::string_view render = ".geodome-render-";
    std::size_t swept = 0;
    for (const std::string& n : names) {
        const std::size_t tmp = n.rfind(".tmp-");
        const bool file = n.size() > 1 && n[0] == '.' && tmp != std::string::npos && tmp > 1;
        const bool folder = n.starts_with(render);
        if (!file && !folder) {
            continue;
        }
        const std::size_t from = file ? tmp + 5 : render.size();
        const std::string_view rest = std::string_view(n).substr(from);
        // geodome's before issue 35 named them without a pid: 12 hex digits alone.
        const bool oldStyle =
            rest.size() == 12 && rest.find_first_not_of("0123456789abcdef") == std::string::npos;
        const long pid = pidIn(n, from);
        if ((!oldStyle && pid == 0) || alive(pid)) {
            continue; // not geodome's name, or its writer is still at work
        }
        const Entry kind = entry(n);
        if (file && (kind == Entry::File || kind == Entry::Link)) {
            swept += ::unlinkat(fd_, n.c_str(), 0) == 0;
        } else if (folder && kind == Entry::Folder) {
            const int sub =
                ::openat(fd_, n.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
            if (sub >= 0) {
                emptyFolder(sub);
                ::close(sub);
                swept += ::unlinkat(fd_, n.c_str(), AT_REMOVEDIR) == 0;
            }
        } else if (folder && kind == Entry::Link) {
            swept += ::unlinkat(fd_, n.c_str(), 0) == 0;
        }
    }
    return swept;
}

Folder::TempFolder Folder::makeTemp(std::string_view prefix) const {
    for (int attempt = 0; attempt < 100; ++attempt) {
        const std::string name =
            std::string(prefix) + std::to_string(::getpid()) + "-" + randomSuffix();
        if (::mkdirat(fd_, name.c_str(), 0700) != 0) {
            if (errno == EEXIST) {
                continue;
            }
            throw OutputError("cannot write to folder " + path_ + ": " + errnoText());
        }
        const int fd = ::openat(fd_, name.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
        if (fd < 0) {
            throw OutputError(shown(name) +
                              " was replaced as soon as geodome made it; is another program "
                              "changing the folder?");
        }
        Folder made(fd, shown(name));
        // Still the folder made: ours, private and empty (not one put in its place).
        struct stat st;
        if (::fstat(fd, &st) != 0 || st.st_uid != ::geteuid() || (st.st_mode & 0777) != 0700 ||
            st.st_nlink != 2) {
            throw OutputError(shown(name) +
                              " was replaced as soon as geodome made it; is another program "
                              "changing the folder?");
        }
        return TempFolder(*this, name, std::move(made));
    }
    throw OutputError("cannot make a temporary folder in " + path_);
}

Folder::TempFolder::TempFolder(const Folder& parent, std::string name, Folder folder)
    : parent_(&parent), name_(std::move(name)), folder_(std::move(folder)) {}

Folder::TempFolder::TempFolder(TempFolder&& other) noexcept
    : parent_(other.parent_), name_(std::move(other.name_)), folder_(std::move(other.folder_)) {
    other.parent_ = nullptr;
}

Folder::TempFolder::~TempFolder() {
    if (!parent_ || folder_.fd() < 0) {
        return;
    }
    emptyFolder(folder_.fd());
    struct stat mine, there;
    if (::fstat(folder_.fd(), &mine) == 0 &&
        ::fstatat(parent_->fd(), name_.c_str(), &there, AT_SYMLINK_NOFOLLOW) == 0 &&
        sameFile(mine, there)) {
        ::unlinkat(parent_->fd(), name_.c_str(), AT_REMOVEDIR);
    }
}

unsigned long long Folder::TempFolder::freeBytes() const {
    struct statvfs s;
    if (::fstatvfs(folder_.fd(), &s) != 0) {
        return ~0ULL;
    }
    return static_cast<unsigned long long>(s.f_bavail) * s.f_frsize;
}

std::string utcStamp() {
    const std::time_t now = std::time(nullptr);
    std::tm t{};
    ::gmtime_r(&now, &t);
    char buf[32];
    std::strftime(buf, sizeof buf, "%Y%m%dT%H%M%SZ", &t);
    return buf;
}

std::string readInputFile(const std::string& path, std::size_t limit, const std::string& what) {
    auto refuse = [&](const std::string& why) -> std::string {
        throw Error(ErrorCode::InvalidInput, what + " " + path + " " + why);
    };
    // O_NONBLOCK: a FIFO opens at once instead of waiting for a writer, and is then refused.
    const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
    if (fd < 0) {
        return refuse("cannot be opened: " + errnoText());
    }
    struct stat st;
    if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
        ::close(fd);
        return refuse(S_ISDIR(st.st_mode) ? "is a folder, not a file"
                                          : "is not a plain file (a FIFO, a device?)");
    }
    std::string why;
    std::string out = readWhole(fd, st.st_size, limit, why);
    return why.empty() ? out : refuse(why);
}

void writeOutput(const std::string& path, std::string_view text) {
    writeOutput(path,
                [&](std::ostream& out) { out.write(text.data(), std::streamsize(text.size())); });
}

void writeOutput(const std::string& path, const std::function<void(std::ostream&)>& fill) {
    if (path.empty() || path == "-") {
        std::fflush(stdout);
        const int error = fillFd(STDOUT_FILENO, fill);
        if (error != 0) {
            throw OutputError(std::string("cannot write to standard output: ") +
                              (error == ENOSPC ? "the disk is full" : std::strerror(error)));
        }
        return;
    }
    struct stat st;
    if (::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) {
        if (S_ISDIR(st.st_mode)) {
            throw OutputError("cannot write " + path + ": it is a folder");
        }
        // A FIFO, a terminal, a device, /dev/stdout: written in place, never replaced.
        const int fd = ::open(path.c_str(), O_WRONLY | O_NOCTTY | O_CLOEXEC);
        if (fd < 0) {
            throw OutputError("cannot write " + path + ": " + errnoText());
        }
        int error = fillFd(fd, fill);
        if (::close(fd) != 0 && error == 0) {
            error = errno;
        }
        if (error != 0) {
            throw OutputError("cannot write " + path + ": " +
                              (error == ENOSPC ? "the disk is full" : std::strerror(error)));
        }
        return;
    }
    fs::path target = path;
    std::error_code ec;
    if (fs::is_symlink(target, ec)) {
        target = fs::canonical(target, ec); // the plain file it points to, not the link
        if (ec) {
            throw OutputError("cannot write " + path + ": " + ec.message());
        }
    }
    if (target.filename().empty()) {
        throw OutputError("cannot write " + path + ": it names a folder, not a file");
    }
    const fs::path parent = target.has_parent_path() ? target.parent_path() : fs::path(".");
    const fs::path real = fs::canonical(parent, ec);
    if (ec) {
        throw OutputError("cannot write " + path + ": " + ec.message());
    }
    Folder::open(real.string(), false).write(target.filename().string(), fill);
}

} // namespace geodome::cli
