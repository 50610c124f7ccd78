#include "units.hpp"

#include "core/error.hpp"

#include <charconv>
#include <cmath>

namespace geodome {

std::optional<Unit> parseUnit(std::string_view name) {
    if (name == "mm") {
        return Unit::Millimetre;
    }
    if (name == "cm") {
        return Unit::Centimetre;
    }
    if (name == "m") {
        return Unit::Metre;
    }
    if (name == "in") {
        return Unit::Inch;
    }
    if (name == "ft") {
        return Unit::Foot;
    }
    return std::nullopt;
}

std::string_view unitName(Unit u) {
    switch (u) {
    case Unit::Millimetre:
        return "mm";
    case Unit::Centimetre:
        return "cm";
    case Unit::Metre:
        return "m";
    case Unit::Inch:
        return "in";
    case Unit::Foot:
        return "ft";
    }
    return "mm";
}

double millimetresPer(Unit u) {
    switch (u) {
    case Unit::Millimetre:
        return 1.0;
    case Unit::Centimetre:
        return 10.0;
    case Unit::Metre:
        return 1000.0;
    case Unit::Inch:
        return 25.4;
    case Unit::Foot:
        return 304.8;
    }
    return 1.0;
}

double parseLength(std::string_view text, Unit units, std::string_view what) {
    const std::string shown(text);
    double value = 0;
    const char* end = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(text.data(), end, value);
    if (ec != std::errc() || !std::isfinite(value)) {
        throw Error(ErrorCode::InvalidInput, std::string(what) +
                                                 " must be a number with an optional unit "
                                                 "(mm, cm, m, in, ft): got '" +
                                                 shown + "'");
    }
    const std::string_view suffix(ptr, static_cast<std::size_t>(end - ptr));
    if (suffix.empty()) {
        return value;
    }
    const auto u = parseUnit(suffix);
    if (!u) {
        throw Error(ErrorCode::InvalidInput,
                    std::string(what) + " has an unknown unit '" + std::string(suffix) +
                        "' (use mm, cm, m, in or ft): got '" + shown + "'");
    }
    if (*u == units) {
        return value; // no conversion to round (or to overflow: 1e308cm in cm)
    }
    const double converted = value * millimetresPer(*u) / millimetresPer(units);
    if (!std::isfinite(converted)) {
        throw Error(ErrorCode::InvalidInput,
                    std::string(what) + " is far too large: got '" + shown + "'");
    }
    return converted;
}

double parseLength(std::string_view text, Unit units, std::string_view what, LengthRange range) {
    const double v = parseLength(text, units, what);
    const double mm = v * millimetresPer(units);
    if ((range.zero && v == 0) || (mm >= range.least && mm <= range.most)) {
        return v;
    }
    throw Error(ErrorCode::InvalidInput, std::string(what) + " must be " +
                                             (range.zero ? "0 or " : "") + "from " +
                                             formatLength(range.least, Unit::Millimetre) + " to " +
                                             formatLength(range.most, Unit::Millimetre) +
                                             ": got '" + std::string(text) + "'");
}

double parsePartLength(std::string_view text, Unit units, std::string_view what,
                       LengthRange range) {
    const double v = parseLength(text, Unit::Millimetre, what);
    const bool bare =
        !text.empty() && text.find_first_of("abcdfghijklmnopqrstuvwxyzABCDFGHIJKLMNOPQRSTUVWXYZ") ==
                             std::string_view::npos;
    if (bare && v != 0 && std::abs(v) < 0.1) {
        throw Error(ErrorCode::InvalidInput, std::string(what) + " " + std::string(text) +
                                                 " is read as " + std::string(text) +
                                                 " mm (a bare part length is millimetres), which "
                                                 "nothing can be cut to; for " +
                                                 formatLength(v, Unit::Metre) + " write " +
                                                 std::string(text) + "m, or give the millimetres");
    }
    if (bare) {
        return parseLength(std::string(text) + "mm", units, what, range);
    }
    try {
        return parseLength(text, units, what, range);
    } catch (const Error& e) {
        // "--socket-depth 30m" out of range, where "30" (millimetres) is in it: say so.
        const std::string number(text.substr(0, text.find_first_not_of("0123456789.+-eE")));
        double mm = 0;
        const auto [ptr, ec] = std::from_chars(number.data(), number.data() + number.size(), mm);
        if (ec == std::errc() && ptr == number.data() + number.size() && mm >= range.least &&
            mm <= range.most) {
            throw Error(ErrorCode::InvalidInput,
                        std::string(e.what()) + "; " + std::string(what) + " " + number + " (" +
                            number +
                            " mm: a bare part length is millimetres) may be what was "
                            "meant");
        }
        throw;
    }
}

std::string formatLength(double value, Unit units) {
    Unit shown = units;
    if (units == Unit::Millimetre || units == Unit::Centimetre || units == Unit::Metre) {
        shown = std::abs(value * millimetresPer(units)) < 1000 ? Unit::Millimetre : Unit::Metre;
    }
    const double v = value * millimetresPer(units) / millimetresPer(shown);
    char buf[64];
    const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 4);
    return std::string(buf, r.ptr) + " " + std::string(unitName(shown));
}

} // namespace geodome
