#include "options.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <fmt/format.h>

namespace geodome::cli {

bool onlyOf(std::string_view v, std::string_view allowed) {
    return !v.empty() && v.size() <= 64 && v.find_first_not_of(allowed) == std::string_view::npos;
}

bool hasShape(std::string_view v, ValueShape shape) {
    constexpr std::string_view digits = "0123456789", letters = "abcdefghijklmnopqrstuvwxyz";
    const std::string number = std::string(digits) + ".eE+-";
    const bool numeric =
        !v.empty() && (std::isdigit(static_cast<unsigned char>(v[0])) ||
                       ((v[0] == '.' || v[0] == '-' || v[0] == '+') && v.size() > 1));
    switch (shape) {
    case ValueShape::Flag:
        return false;
    case ValueShape::Number:
        return numeric && onlyOf(v, number);
    case ValueShape::Numbers: // 0.8,-1.2,-0.4
        return numeric && onlyOf(v, number + ",");
    case ValueShape::Length: // 2.5m, 2 m, 6'6", 1 1/2in
        return numeric &&
               onlyOf(v, number + std::string(letters) + "ABCDEFGHIJKLMNOPQRSTUVWXYZ/'\" ");
    case ValueShape::Sheet: // 600x400, 24x12in, or a paper size: A4, letter-landscape
        return (numeric &&
                onlyOf(v, number + std::string(letters) + "ABCDEFGHIJKLMNOPQRSTUVWXYZ/'\" ")) ||
               (std::isalpha(static_cast<unsigned char>(v[0])) &&
                onlyOf(v, std::string(letters) + "ABCDEFGHIJKLMNOPQRSTUVWXYZ" +
                              std::string(digits) + "- "));
    case ValueShape::Word:
        return std::islower(static_cast<unsigned char>(v[0])) &&
               onlyOf(v, std::string(letters) + std::string(digits) + "-");
    case ValueShape::Fraction:
        return numeric && onlyOf(v, std::string(digits) + "./");
    case ValueShape::Text:
        return v[0] != '-' && onlyOf(v, std::string(letters) + std::string(digits) +
                                            "ABCDEFGHIJKLMNOPQRSTUVWXYZ.,:=@/+_%*-");
    }
    return false;
}

std::string wordList(const std::vector<std::string>& words) {
    std::string out;
    for (std::size_t i = 0; i < words.size(); ++i) {
        out += (i == 0 ? "" : i + 1 == words.size() ? " or " : ", ") + words[i];
    }
    return out;
}

CLI::Option* Declarations::declare(CLI::Option* o, ValueShape shape) {
    shapes_[o->get_name()] = shape;
    return o;
}

CLI::Option* Declarations::partLength(const std::string& name, Length& to, LengthRange range,
                                      const std::string& help, const std::string& fallback) {
    const std::string what = name.substr(0, name.find(','));
    return value<Length>(
        name, to, [what, range](const std::string& t) { return Length::part(t, what, range); },
        ValueShape::Length, help, fallback);
}

CLI::Option* Declarations::domeLength(const std::string& name, Length& to, LengthRange range,
                                      const std::string& help, const std::string& fallback) {
    const std::string what = name.substr(0, name.find(','));
    return value<Length>(
        name, to, [what, range](const std::string& t) { return Length::dome(t, what, range); },
        ValueShape::Length, help, fallback);
}

double readNumber(const std::string& text, const std::string& what, double least, double most) {
    double x = 0;
    const auto* e = text.data() + text.size();
    const auto [p, err] = std::from_chars(text.data(), e, x);
    if (err != std::errc() || p != e || !(x >= least && x <= most)) {
        throw Error(
            ErrorCode::InvalidInput,
            fmt::format("{} must be a number from {} to {}: got '{}'", what, least, most, text));
    }
    return x;
}

CLI::Option* Declarations::number(const std::string& name, double& to, double least, double most,
                                  const std::string& help, const std::string& fallback,
                                  const std::string& what) {
    const std::string shown = what.empty() ? name : what;
    return value<double>(
        name, to,
        [shown, least, most](const std::string& text) {
            return readNumber(text, shown, least, most);
        },
        ValueShape::Number, help, fallback);
}

CLI::Option* Declarations::whereOrHow(CLI::Option* o) {
    whereOrHow_.insert(o);
    return o;
}

bool Declarations::isWhereOrHow(const CLI::Option* o) const {
    return whereOrHow_.count(o) > 0 || o->get_name() == "--help" || o->get_name() == "-h,--help";
}

std::optional<ValueShape> Declarations::manifestShape(std::string_view name) const {
    for (const CLI::Option* o : cmd_->get_options()) {
        if (o->get_positional() || isWhereOrHow(o) || o->get_lnames().empty() ||
            "--" + o->get_lnames().front() != name) {
            continue;
        }
        const auto it = shapes_.find(o->get_name());
        if (it != shapes_.end()) {
            return it->second;
        }
        // An undeclared flag carries no value; an undeclared value is not the manifest's.
        return o->get_items_expected_max() == 0 ? std::optional(ValueShape::Flag) : std::nullopt;
    }
    return std::nullopt;
}

} // namespace geodome::cli
