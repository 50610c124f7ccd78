#include "units.hpp"

#include "core/error.hpp"

#include <charconv>
#include <cmath>

namespace geodome {

namespace {

char lower(char c) {
    return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c;
}

bool sameLetters(std::string_view a, std::string_view b) {
    if (a.size() != b.size()) {
        return false;
    }
    for (std::size_t i = 0; i < a.size(); ++i) {
        if (lower(a[i]) != lower(b[i])) {
            return false;
        }
    }
    return true;
}

} // namespace

std::optional<Unit> parseUnit(std::string_view name) {
    // Letter case does not matter: no length unit here is told apart by it (M is not mega).
    const std::pair<std::string_view, Unit> names[] = {{"mm", Unit::Millimetre},
                                                       {"cm", Unit::Centimetre},
                                                       {"m", Unit::Metre},
                                                       {"in", Unit::Inch},
                                                       {"inch", Unit::Inch},
                                                       {"inches", Unit::Inch},
                                                       {"\"", Unit::Inch},
                                                       {"\u2033", Unit::Inch},
                                                       {"''", Unit::Inch},
                                                       {"ft", Unit::Foot},
                                                       {"foot", Unit::Foot},
                                                       {"feet", Unit::Foot},
                                                       {"'", Unit::Foot},
                                                       {"\u2032", Unit::Foot},
                                                       {"metre", Unit::Metre},
                                                       {"metres", Unit::Metre},
                                                       {"meter", Unit::Metre},
                                                       {"meters", Unit::Metre},
                                                       {"millimetre", Unit::Millimetre},
                                                       {"millimetres", Unit::Millimetre},
                                                       {"millimeter", Unit::Millimetre},
                                                       {"millimeters", Unit::Millimetre},
                                                       {"centimetre", Unit::Centimetre},
                                                       {"centimetres", Unit::Centimetre},
                                                       {"centimeter", Unit::Centimetre},
                                                       {"centimeters", Unit::Centimetre}};
    for (const auto& [n, u] : names) {
        if (sameLetters(name, n)) {
            return u;
        }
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

namespace {

bool isSpace(char c) {
    return c == ' ' || c == '\t';
}

bool isDigit(char c) {
    return c >= '0' && c <= '9';
}

// The digits of a whole number at t[pos], if there are any: their end.
std::size_t digitsEnd(std::string_view t, std::size_t pos) {
    while (pos < t.size() && isDigit(t[pos])) {
        ++pos;
    }
    return pos;
}

// A fraction N/D of whole numbers at t[pos] (D not 0): its value and end.
std::optional<std::pair<double, std::size_t>> fractionAt(std::string_view t, std::size_t pos) {
    const std::size_t slash = digitsEnd(t, pos);
    if (slash == pos || slash >= t.size() || t[slash] != '/') {
        return std::nullopt;
    }
    const std::size_t end = digitsEnd(t, slash + 1);
    if (end == slash + 1) {
        return std::nullopt;
    }
    double n = 0, d = 0;
    std::from_chars(t.data() + pos, t.data() + slash, n);
    std::from_chars(t.data() + slash + 1, t.data() + end, d);
    if (d == 0) {
        return std::nullopt;
    }
    return std::pair{n / d, end};
}

// One number as people write it, at t[pos]: 2.5, 1e3, 3/4, or 1 1/2 (a whole number, a
// space, a fraction). Unsigned: the caller reads one sign for the whole length.
std::optional<double> numberAt(std::string_view t, std::size_t& pos) {
    if (pos >= t.size() || !(isDigit(t[pos]) || t[pos] == '.')) {
        return std::nullopt;
    }
    if (const auto f = fractionAt(t, pos)) {
        pos = f->second;
        return f->first;
    }
    double v = 0;
    const auto [ptr, ec] = std::from_chars(t.data() + pos, t.data() + t.size(), v);
    if (ec != std::errc() || !std::isfinite(v)) {
        return std::nullopt;
    }
    const std::size_t end = static_cast<std::size_t>(ptr - t.data());
    const bool whole = digitsEnd(t, pos) == end;
    pos = end;
    std::size_t next = pos;
    while (next < t.size() && isSpace(t[next])) {
        ++next;
    }
    if (whole && next > pos) {
        if (const auto f = fractionAt(t, next)) {
            pos = f->second;
            return v + f->first;
        }
    }
    return v;
}

// The unit's text at t[pos]: up to the next digit, space, sign or end.
std::string_view unitAt(std::string_view t, std::size_t& pos) {
    const std::size_t from = pos;
    while (pos < t.size() && !isDigit(t[pos]) && !isSpace(t[pos]) && t[pos] != '.' &&
           t[pos] != '-' && t[pos] != '+') {
        ++pos;
    }
    return t.substr(from, pos - from);
}

void skipSpaces(std::string_view t, std::size_t& pos) {
    while (pos < t.size() && isSpace(t[pos])) {
        ++pos;
    }
}

constexpr const char* kForms = "2.5m, 2500mm, 8ft, 6'6\", 6ft6in, 1 1/2in";

} // namespace

LengthReading readLength(std::string_view text, std::string_view what) {
    const std::string shown(text);
    auto notALength = [&] {
        return Error(ErrorCode::InvalidInput,
                     std::string(what) + " must be a length, a number with an optional unit (" +
                         kForms + "): got '" + shown + "'");
    };
    std::size_t pos = 0;
    skipSpaces(text, pos);
    std::size_t last = text.size();
    while (last > pos && isSpace(text[last - 1])) {
        --last;
    }
    const std::string_view t = text.substr(0, last);
    bool negative = false;
    if (pos < t.size() && (t[pos] == '-' || t[pos] == '+')) {
        negative = t[pos] == '-';
        ++pos;
    }
    const auto first = numberAt(t, pos);
    if (!first) {
        throw notALength();
    }
    const std::size_t beforeSpace = pos;
    skipSpaces(t, pos);
    const std::string_view firstUnit = unitAt(t, pos);
    LengthReading r;
    r.value = *first;
    if (firstUnit.empty()) {
        if (pos != t.size() || beforeSpace != t.size()) {
            throw notALength();
        }
        r.value = negative ? -r.value : r.value;
        return r;
    }
    const auto u = parseUnit(firstUnit);
    if (!u && firstUnit.front() == '/') {
        throw Error(ErrorCode::InvalidInput,
                    std::string(what) +
                        " has a fraction that is not whole numbers over a "
                        "denominator other than 0 (3/4in, 1 1/2in): got '" +
                        shown + "'");
    }
    if (!u) {
        throw Error(ErrorCode::InvalidInput,
                    std::string(what) + " has an unknown unit '" + std::string(firstUnit) +
                        "' (use mm, cm, m, in or ft, in any letter case; feet and inches as "
                        "6'6\" or 6ft6in): got '" +
                        shown + "'");
    }
    r.unit = *u;
    skipSpaces(t, pos);
    if (pos != t.size()) {
        // Feet and then inches: 6'6", 6' 6", 6ft6in, 6 ft 6 1/2 in, 6'6 (inches implied).
        if (*u != Unit::Foot) {
            throw Error(ErrorCode::InvalidInput, std::string(what) +
                                                     " has more after its unit; only feet may be "
                                                     "followed by inches (6'6\"): got '" +
                                                     shown + "'");
        }
        const auto inches = numberAt(t, pos);
        if (!inches) {
            throw notALength();
        }
        skipSpaces(t, pos);
        const std::string_view second = unitAt(t, pos);
        skipSpaces(t, pos);
        if (pos != t.size() || (!second.empty() && parseUnit(second) != Unit::Inch)) {
            throw Error(ErrorCode::InvalidInput,
                        std::string(what) +
                            " has feet followed by something other than inches "
                            "(6'6\", 6ft6in): got '" +
                            shown + "'");
        }
        r.inches = r.value * 12 + *inches;
        r.value += *inches / 12;
        r.mixed = true;
    }
    if (!std::isfinite(r.value)) {
        throw Error(ErrorCode::InvalidInput,
                    std::string(what) + " is far too large: got '" + shown + "'");
    }
    r.value = negative ? -r.value : r.value;
    r.inches = negative ? -r.inches : r.inches;
    return r;
}

std::optional<Unit> typedUnit(std::string_view text) {
    try {
        const LengthReading r = readLength(text, "");
        return r.unit;
    } catch (const Error&) {
        return std::nullopt;
    }
}

double lengthIn(const LengthReading& r, Unit units, std::string_view what, std::string_view text) {
    if (!r.unit || *r.unit == units) {
        return r.value; // no conversion to round (or to overflow: 1e308cm in cm)
    }
    double converted = 0; // feet and inches are 12 to 1 exactly: 6'6" is 78 in, not 77.99...
    if (r.mixed && units == Unit::Inch) {
        converted = r.inches;
    } else if (*r.unit == Unit::Foot && units == Unit::Inch) {
        converted = r.value * 12;
    } else if (*r.unit == Unit::Inch && units == Unit::Foot) {
        converted = r.value / 12;
    } else {
        converted = r.value * millimetresPer(*r.unit) / millimetresPer(units);
    }
    if (!std::isfinite(converted)) {
        throw Error(ErrorCode::InvalidInput,
                    std::string(what) + " is far too large: got '" + std::string(text) + "'");
    }
    return converted;
}

void checkLengthRange(double v, Unit units, std::string_view what, LengthRange range,
                      std::string_view text) {
    const double mm = v * millimetresPer(units);
    if ((range.zero && v == 0) || (mm >= range.least && mm <= range.most)) {
        return;
    }
    throw Error(ErrorCode::InvalidInput, std::string(what) + " must be " +
                                             (range.zero ? "0 or " : "") + "from " +
                                             formatLength(range.least, Unit::Millimetre) + " to " +
                                             formatLength(range.most, Unit::Millimetre) +
                                             ": got '" + std::string(text) + "'");
}

double parseLength(std::string_view text, Unit units, std::string_view what) {
    return lengthIn(readLength(text, what), units, what, text);
}

double parseLength(std::string_view text, Unit units, std::string_view what, LengthRange range) {
    const double v = parseLength(text, units, what);
    checkLengthRange(v, units, what, range, text);
    return v;
}

double parsePartLength(std::string_view text, Unit units, std::string_view what,
                       LengthRange range) {
    const LengthReading reading = readLength(text, what);
    const double v = reading.value;
    const bool bare = !reading.unit;
    if (bare && v != 0 && std::abs(v) < 0.1) {
        throw Error(ErrorCode::InvalidInput, std::string(what) + " " + std::string(text) +
                                                 " is read as " + std::string(text) +
                                                 " mm (a bare part length is millimetres), which "
                                                 "nothing can be cut to; for " +
                                                 formatLength(v, Unit::Metre) + " write " +
                                                 std::string(text) + "m, or give the millimetres");
    }
    if (bare) {
        return parseLength(std::string(text) + " mm", units, what, range);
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
