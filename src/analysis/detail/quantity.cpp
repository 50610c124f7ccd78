#include "quantity.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>

namespace geodome::detail {
namespace {

// Whether two unit names differ in letter case only, and not where case is meaning: an SI
// prefix m (milli) against M (mega) is not a slip to forgive.
bool sameUnitLetters(std::string_view typed, std::string_view name) {
    if (typed.size() != name.size()) {
        return false;
    }
    for (std::size_t i = 0; i < typed.size(); ++i) {
        const char a = typed[i], b = name[i];
        if (a == b) {
            continue;
        }
        if (i == 0 && (b == 'M' || b == 'm') && name.size() > 1) {
            return false;
        }
        if (std::tolower(static_cast<unsigned char>(a)) !=
            std::tolower(static_cast<unsigned char>(b))) {
            return false;
        }
    }
    return true;
}

} // namespace

Error bad(const std::string& what) {
    return Error(ErrorCode::InvalidInput, what);
}

std::optional<double> quantity(std::string_view text, const UnitTable& units, double bare) {
    double v = 0;
    while (!text.empty() && text.back() == ' ') {
        text.remove_suffix(1);
    }
    const char* end = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(text.data(), end, v);
    if (ec != std::errc() || !std::isfinite(v)) {
        return std::nullopt;
    }
    std::string_view suffix(ptr, static_cast<std::size_t>(end - ptr));
    if (!suffix.empty() && suffix.front() == ' ') {
        suffix.remove_prefix(1);
        if (suffix.empty()) {
            return std::nullopt;
        }
    }
    double factor = bare;
    if (!suffix.empty()) {
        auto it = std::find_if(units.begin(), units.end(),
                               [&](const auto& u) { return u.first == suffix; });
        if (it == units.end()) {
            it = std::find_if(units.begin(), units.end(),
                              [&](const auto& u) { return sameUnitLetters(suffix, u.first); });
        }
        if (it == units.end()) {
            return std::nullopt;
        }
        factor = it->second;
    }
    return std::isfinite(v * factor) ? std::optional<double>(v * factor) : std::nullopt;
}

const UnitTable kPressures{
    {"Pa", 1.0}, {"kPa", 1e3}, {"MPa", 1e6}, {"GPa", 1e9}, {"psf", 47.880258980335840}};
const UnitTable kSpeeds{{"m/s", 1.0}, {"km/h", 1 / 3.6}, {"mph", 0.44704}};
const UnitTable kForces{{"N", 1.0}, {"kN", 1e3}, {"lbf", 4.4482216152605}};

std::vector<std::string_view> split(std::string_view s, char by) {
    std::vector<std::string_view> out;
    std::size_t at = 0;
    while (true) {
        const std::size_t next = s.find(by, at);
        out.push_back(s.substr(at, next == std::string_view::npos ? next : next - at));
        if (next == std::string_view::npos) {
            return out;
        }
        at = next + 1;
    }
}

} // namespace geodome::detail
