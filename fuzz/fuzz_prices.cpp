// --prices FILE (issue 35): any bytes, as a file, are read through the bounded reader
// (exactly the bytes up to the limit, a refusal past it) and parsed to prices in
// [0, kMostPrice] or refused with one line that, as the terminal is shown it, holds no
// control or hidden character.
#include "cli/child.hpp"
#include "cli/folder.hpp"
#include "core/error.hpp"
#include "emit/bom_writer.hpp"
#include "emit/file_names.hpp"
#include "fuzz.hpp"

#include <cmath>
#include <cstdio>
#include <string>
#include <unistd.h>

using namespace geodome;

namespace {

// A file of this process's own for the input, made once and removed at exit.
struct InputFile {
    std::string path;
    InputFile() {
        char name[] = "/tmp/geodome-fuzz-prices-XXXXXX";
        const int fd = ::mkstemp(name);
        fuzz::require(fd >= 0, "a temporary file");
        ::close(fd);
        path = name;
    }
    ~InputFile() { ::unlink(path.c_str()); }
};

const std::string& inputFile() {
    static const InputFile file;
    return file.path;
}

void requireShownSafe(const std::string& message) {
    const std::string shown = cli::terminalSafe(message);
    for (std::size_t i = 0; i < shown.size();) {
        const CodePoint c = decodeUtf8(shown, i);
        fuzz::require(c.length > 0, "what the terminal is shown is UTF-8");
        fuzz::require(c.value >= 0x20 && c.value != 0x7f && !isHiddenCodePoint(c.value),
                      "what the terminal is shown holds no control or hidden character");
        i += c.length;
    }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string input(fuzz::text(data, size));
    {
        std::FILE* f = std::fopen(inputFile().c_str(), "wb");
        fuzz::require(f && std::fwrite(input.data(), 1, input.size(), f) == input.size(),
                      "the input is written");
        std::fclose(f);
    }
    // A small limit, so that both sides of it are met.
    constexpr std::size_t kLimit = 64;
    try {
        const std::string read = cli::readInputFile(inputFile(), kLimit, "--prices");
        fuzz::require(size <= kLimit && read == input, "a file within the limit reads whole");
    } catch (const Error& e) {
        fuzz::require(size > kLimit, "only a file past the limit is refused");
        requireShownSafe(e.what());
    }
    try {
        for (const auto& [item, price] :
             parsePrices(cli::readInputFile(inputFile(), 1 << 20, "--prices"))) {
            fuzz::require(std::isfinite(price) && price >= 0 && price <= kMostPrice,
                          "every price is in the stated range");
            fuzz::require(!item.empty(), "every item has a name");
        }
    } catch (const Error& e) {
        requireShownSafe(e.what());
        fuzz::require(std::string(e.what()).find('\n') == std::string::npos,
                      "a refusal is one line");
    }
    return 0;
}
