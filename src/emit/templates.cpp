#include "templates.hpp"

#include <set>
#include <stdexcept>

namespace geodome {

std::string_view templateText(std::string_view name) {
    for (const auto& [n, text] : detail::embeddedTemplates()) {
        if (n == name) {
            return text;
        }
    }
    throw std::logic_error("no template named " + std::string(name));
}

std::string fillTemplate(std::string_view text, const std::map<std::string, std::string>& values) {
    std::string out;
    std::set<std::string> used;
    std::size_t at = 0;
    while (true) {
        const std::size_t open = text.find('@', at);
        if (open == std::string_view::npos) {
            out.append(text.substr(at));
            break;
        }
        const std::size_t close = text.find('@', open + 1);
        const std::string key(
            text.substr(open + 1, close == std::string_view::npos ? 0 : close - open - 1));
        const bool isKey =
            close != std::string_view::npos && !key.empty() &&
            key.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZ_0123456789") == std::string::npos;
        if (!isKey) {
            out.append(text.substr(at, open + 1 - at));
            at = open + 1;
            continue;
        }
        const auto it = values.find(key);
        if (it == values.end()) {
            throw std::logic_error("template placeholder @" + key + "@ has no value");
        }
        out.append(text.substr(at, open - at));
        out.append(it->second);
        used.insert(key);
        at = close + 1;
    }
    for (const auto& [key, value] : values) {
        if (!used.count(key)) {
            throw std::logic_error("template value " + key + " is never used");
        }
    }
    return out;
}

} // namespace geodome
