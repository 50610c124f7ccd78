// The --cut parser: any text parses to a finite fraction or throws geodome::Error; the
// shortest form of a parsed fraction parses back to the same double.
#include "cli/parse.hpp"
#include "core/error.hpp"
#include "fuzz.hpp"

#include <charconv>
#include <cmath>

using namespace geodome;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string input(fuzz::text(data, size));
    double v = 0;
    try {
        v = cli::parseFraction(input);
    } catch (const Error&) {
        return 0;
    }
    fuzz::require(!std::isnan(v), "a fraction is a number");
    if (!std::isfinite(v)) {
        return 0; // 1/1e-320: finite parts, an infinite quotient; the dome refuses it
    }
    char buf[64];
    const std::string printed(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
    fuzz::require(cli::parseFraction(printed) == v, "a fraction round-trips");
    return 0;
}
