// parseLength and formatLength: any text either parses to a finite length or throws
// geodome::Error; a parsed length printed with 17 digits parses back to the same double;
// formatLength never fails on it.
#include "core/error.hpp"
#include "fab/units.hpp"
#include "fuzz.hpp"

#include <charconv>
#include <cmath>
#include <string>

using namespace geodome;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size == 0) {
        return 0;
    }
    // The first byte picks the output unit.
    const Unit units = static_cast<Unit>(data[0] % 5);
    const std::string_view input = fuzz::text(data + 1, size - 1);
    double v = 0;
    try {
        v = parseLength(input, units, "--radius");
    } catch (const Error&) {
        return 0;
    }
    fuzz::require(std::isfinite(v), "a parsed length is finite");
    char buf[64];
    const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 17);
    const std::string printed(buf, r.ptr);
    try {
        // Bare, a number is in the output units already: exactly the same double.
        fuzz::require(parseLength(printed, units, "--radius") == v, "a length round-trips");
        // With its unit it is converted there and back: the same to rounding.
        const double back = parseLength(printed + std::string(unitName(units)), units, "x");
        fuzz::require(std::abs(back - v) <= 4e-16 * std::abs(v), "a length with its unit");
    } catch (const Error&) {
        fuzz::require(false, "a printed length parses");
    }
    fuzz::require(!formatLength(v, units).empty(), "formatLength says something");
    return 0;
}
