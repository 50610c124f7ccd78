#include "output_file.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <system_error>
#include <unistd.h>

namespace geodome::cli {

void writeFileAtomically(const std::filesystem::path& path,
                         const std::function<void(std::ostream&)>& fill) {
    namespace fs = std::filesystem;
    const fs::path tmp = path.string() + ".tmp-" + std::to_string(::getpid());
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
