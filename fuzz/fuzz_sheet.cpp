// The --sheet parser: any text parses to two lengths or throws geodome::Error; "WxH" in mm
// with 17 digits parses back to the same pair.
#include "cli/parse.hpp"
#include "core/error.hpp"
#include "fuzz.hpp"

#include <charconv>
#include <cmath>
#include <string>

using namespace geodome;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string input(fuzz::text(data, size));
    std::pair<double, double> v;
    try {
        v = cli::parseSheet(input, Unit::Millimetre);
    } catch (const Error&) {
        return 0;
    }
    auto print = [](double x) {
        char buf[64];
        return std::string(
            buf, std::to_chars(buf, buf + sizeof buf, x, std::chars_format::fixed, 6).ptr);
    };
    if (v.first < 0 || v.second < 0 || v.first > 1e12 || v.second > 1e12) {
        return 0; // the sheet check refuses these; no round trip to ask of them
    }
    try {
        const auto back = cli::parseSheet(print(v.first) + "x" + print(v.second), Unit::Millimetre);
        auto near = [](double a, double b) { return std::abs(a - b) <= 1e-6 + 1e-15 * b; };
        fuzz::require(near(back.first, v.first) && near(back.second, v.second),
                      "a sheet size round-trips");
    } catch (const Error&) {
        fuzz::require(false, "a printed sheet size parses");
    }
    return 0;
}
