#include "file_names.hpp"

#include <algorithm>

namespace geodome {

std::string fileNameProblem(std::string_view name, std::string_view extension) {
    if (name.empty()) {
        return "an empty file name";
    }
    if (name.size() > 255) {
        return "a file name longer than 255 bytes";
    }
    const bool control = std::any_of(name.begin(), name.end(), [](char c) {
        const auto u = static_cast<unsigned char>(c);
        return u < 0x20 || u == 0x7f;
    });
    if (control) {
        return "a file name with a control character in it";
    }
    if (name.find('/') != std::string_view::npos || name.find('\\') != std::string_view::npos) {
        return "'" + std::string(name) + "' is a path, not a file name in the folder";
    }
    if (name.find("..") != std::string_view::npos) {
        return "'" + std::string(name) + "' has '..' in it";
    }
    if (name.front() == '.' || name.front() == '-') {
        return "'" + std::string(name) + "' starts with '" + name.front() + "'";
    }
    if (name.size() <= extension.size() ||
        name.substr(name.size() - extension.size()) != extension) {
        return "'" + std::string(name) + "' does not end in " + std::string(extension);
    }
    return {};
}

} // namespace geodome
