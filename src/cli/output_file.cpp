#include "output_file.hpp"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <sys/stat.h>
#include <system_error>
#include <unistd.h>

namespace geodome::cli {
namespace {

mode_t currentUmask() {
    static const mode_t mask = [] {
        const mode_t m = ::umask(0);
        ::umask(m);
        return m;
    }();
    return mask;
}

} // namespace

Entry entryAt(const std::filesystem::path& path) {
    struct stat st;
    if (::lstat(path.c_str(), &st) != 0) {
        return Entry::None;
    }
    return S_ISLNK(st.st_mode)   ? Entry::Link
           : S_ISREG(st.st_mode) ? Entry::File
           : S_ISDIR(st.st_mode) ? Entry::Folder
                                 : Entry::Other;
}

std::string readFile(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

void writeFileAtomically(const std::filesystem::path& path,
                         const std::function<void(std::ostream&)>& fill) {
    namespace fs = std::filesystem;
    // A fresh name beside path (mkstemp: created exclusively, never through a link).
    const fs::path folder = path.has_parent_path() ? path.parent_path() : fs::path(".");
    std::string name = (folder / ("." + path.filename().string() + ".tmp-XXXXXX")).string();
    const int fd = ::mkstemp(name.data());
    if (fd < 0) {
        throw OutputError("cannot write " + path.string() + ": " + std::strerror(errno));
    }
    ::fchmod(fd, 0666 & ~currentUmask());
    ::close(fd);
    const fs::path tmp = name;
    auto fail = [&](const std::string& why) {
        std::error_code ignored;
        fs::remove(tmp, ignored);
        throw OutputError("cannot write " + path.string() + ": " + why);
    };
    if (fs::is_directory(path)) {
        fail("it is a folder");
    }
    {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        if (!out) {
            fail(std::strerror(errno));
        }
        try {
            fill(out);
        } catch (...) {
            out.close();
            std::error_code ignored;
            fs::remove(tmp, ignored);
            throw;
        }
        out.flush();
        if (!out) {
            fail("write failed (disk full?)");
        }
    }
    std::error_code ec;
    fs::rename(tmp, path, ec);
    if (ec) {
        fail(ec.message());
    }
}

} // namespace geodome::cli
