#include "parse.hpp"

#include "core/error.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <string_view>

namespace geodome::cli {

std::int64_t parseIndex(const std::string& name, const std::string& text) {
    std::int64_t v = 0;
    const char* end = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(text.data(), end, v);
    if (ec == std::errc::result_out_of_range) {
        throw Error(ErrorCode::TooLarge, name + " is far too large: got " + text);
    }
    if (ec != std::errc() || ptr != end) {
        throw Error(ErrorCode::InvalidInput,
                    "m and n must be whole numbers >= 0, not both 0: got " + name + "=" + text);
    }
    return v;
}

double parseFraction(const std::string& text, const std::string& option, const std::string& shape) {
    auto number = [&](std::string_view t) {
        double v = 0;
        const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
        if (ec != std::errc() || ptr != t.data() + t.size() || !std::isfinite(v)) {
            throw Error(ErrorCode::InvalidInput,
                        option + " must be " + shape + ": got '" + text + "'");
        }
        return v;
    };
    const auto slash = text.find('/');
    if (slash == std::string::npos) {
        return number(text);
    }
    const double den = number(std::string_view(text).substr(slash + 1));
    if (den == 0) {
        throw Error(ErrorCode::InvalidInput,
                    option + " has a zero denominator: got '" + text + "'");
    }
    return number(std::string_view(text).substr(0, slash)) / den;
}

Length Length::of(double value, Unit u) {
    Length l;
    l.reading_.value = value;
    l.reading_.unit = u;
    l.typed_ = u;
    l.text_ = std::to_string(value) + std::string(unitName(u));
    l.set_ = true;
    return l;
}

Length Length::part(const std::string& text, const std::string& what, LengthRange range) {
    parsePartLength(text, Unit::Millimetre, what, range); // every refusal, as it says them
    Length l;
    l.reading_ = readLength(text, what);
    l.typed_ = l.reading_.unit;
    if (!l.reading_.unit) {
        l.reading_.unit = Unit::Millimetre; // a bare part length is millimetres
    }
    l.text_ = text;
    l.what_ = what;
    l.range_ = range;
    l.set_ = true;
    return l;
}

Length Length::dome(const std::string& text, const std::string& what, LengthRange range) {
    Length l;
    l.reading_ = readLength(text, what);
    l.typed_ = l.reading_.unit;
    l.text_ = text;
    l.what_ = what;
    l.range_ = range;
    l.checkRange_ = true;
    l.set_ = true;
    if (l.reading_.unit) { // its range can be checked now, in any unit
        l.in(*l.reading_.unit);
    }
    return l;
}

double Length::in(Unit u) const {
    const double v = lengthIn(reading_, u, what_, text_);
    if (checkRange_) {
        checkLengthRange(v, u, what_, range_, text_);
    }
    return v;
}

namespace {

// Paper by name, portrait (W < H), in mm: ISO 216 A0-A5, and the North American sizes.
struct NamedSheet {
    const char* name;
    double width, height;
};
constexpr NamedSheet kNamedSheets[] = {
    {"A0", 841, 1189},        {"A1", 594, 841},        {"A2", 420, 594},
    {"A3", 297, 420},         {"A4", 210, 297},        {"A5", 148, 210},
    {"Letter", 215.9, 279.4}, {"Legal", 215.9, 355.6}, {"Tabloid", 279.4, 431.8}};

std::optional<std::pair<double, double>> namedSheet(std::string text) {
    for (char& c : text) {
        c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    }
    bool landscape = false;
    for (const char* suffix : {"-landscape", " landscape", "-portrait", " portrait"}) {
        const std::string sfx(suffix);
        if (text.size() > sfx.size() &&
            text.compare(text.size() - sfx.size(), sfx.size(), sfx) == 0) {
            landscape = sfx.find("landscape") != std::string::npos;
            text.resize(text.size() - sfx.size());
            break;
        }
    }
    for (const NamedSheet& n : kNamedSheets) {
        std::string name(n.name);
        for (char& c : name) {
            c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        }
        if (name == text) {
            return landscape ? std::pair{n.height, n.width} : std::pair{n.width, n.height};
        }
    }
    return std::nullopt;
}

} // namespace

Sizes Sizes::read(const std::string& text, const std::string& option, const std::string& shape,
                  const std::vector<std::string>& sides, bool paper) {
    Sizes s;
    s.text_ = text;
    if (paper) {
        if (const auto named = namedSheet(text)) {
            for (const double mm : {named->first, named->second}) {
                LengthReading r;
                r.value = mm;
                r.unit = Unit::Millimetre;
                s.sides_.push_back(r);
                s.names_.push_back(text);
            }
            return s;
        }
    }
    std::vector<std::string> parts;
    for (std::size_t from = 0;;) {
        const std::size_t x = text.find_first_of("xX", from);
        parts.push_back(text.substr(from, x - from));
        if (x == std::string::npos) {
            break;
        }
        from = x + 1;
    }
    const auto malformed = [&] {
        return Error(ErrorCode::InvalidInput,
                     option + " must be " + shape + ": got '" + text + "'");
    };
    if (parts.size() != sides.size()) {
        throw malformed();
    }
    std::vector<LengthReading> read;
    for (std::size_t i = 0; i < parts.size(); ++i) {
        try {
            read.push_back(readLength(parts[i], option + " " + sides[i]));
        } catch (const Error&) {
            throw malformed();
        }
    }
    // A bare side takes the last side's unit (24x12in), else mm.
    const Unit shared = read.back().unit.value_or(Unit::Millimetre);
    for (std::size_t i = 0; i < parts.size(); ++i) {
        const std::string side =
            read[i].unit ? parts[i] : parts[i] + " " + std::string(unitName(shared));
        const std::string what = option + " " + sides[i];
        LengthReading r = readLength(side, what);
        checkLengthRange(lengthIn(r, Unit::Millimetre, what, side), Unit::Millimetre, what,
                         ranges::kSheetSide, side);
        s.sides_.push_back(r);
        s.names_.push_back(side);
    }
    return s;
}

std::vector<double> Sizes::in(Unit u) const {
    std::vector<double> out;
    for (std::size_t i = 0; i < sides_.size(); ++i) {
        out.push_back(lengthIn(sides_[i], u, names_[i], names_[i]));
    }
    return out;
}

Sizes readSheet(const std::string& text) {
    return Sizes::read(text, "--sheet",
                       "WxH, like 600x400 or 24x12in, or a paper size: A0-A5, Letter, "
                       "Legal, Tabloid (A4-landscape turns it)",
                       {"width", "height"}, true);
}

std::pair<double, double> parseSheet(const std::string& text, Unit units) {
    const std::vector<double> v = readSheet(text).in(units);
    return {v[0], v[1]};
}

} // namespace geodome::cli
