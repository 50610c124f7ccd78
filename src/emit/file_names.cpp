#include "file_names.hpp"

#include <algorithm>
#include <fmt/format.h>

namespace geodome {

CodePoint decodeUtf8(std::string_view bytes, std::size_t at) {
    const auto b = static_cast<unsigned char>(bytes[at]);
    const std::size_t len = b < 0x80         ? 1
                            : (b >> 5) == 6  ? 2
                            : (b >> 4) == 14 ? 3
                            : (b >> 3) == 30 ? 4
                                             : 0;
    if (len == 0 || at + len > bytes.size()) {
        return {};
    }
    char32_t cp = len == 1 ? b : len == 2 ? (b & 0x1f) : len == 3 ? (b & 0x0f) : (b & 0x07);
    for (std::size_t k = 1; k < len; ++k) {
        const auto c = static_cast<unsigned char>(bytes[at + k]);
        if ((c >> 6) != 2) {
            return {};
        }
        cp = (cp << 6) | (c & 0x3f);
    }
    const char32_t least[] = {0, 0, 0x80, 0x800, 0x10000};
    if (cp < least[len] || cp > 0x10ffff || (cp >= 0xd800 && cp <= 0xdfff)) {
        return {};
    }
    return {cp, len};
}

bool isUtf8(std::string_view bytes) {
    for (std::size_t i = 0; i < bytes.size();) {
        const std::size_t len = decodeUtf8(bytes, i).length;
        if (len == 0) {
            return false;
        }
        i += len;
    }
    return true;
}

bool isHiddenCodePoint(char32_t cp) {
    return (cp >= 0x80 && cp <= 0x9f) || (cp >= 0x200b && cp <= 0x200f) ||
           (cp >= 0x202a && cp <= 0x202e) || (cp >= 0x2060 && cp <= 0x2069) || cp == 0xfeff;
}

std::string fileNameProblem(std::string_view name, std::string_view extension) {
    if (name.empty()) {
        return "an empty file name";
    }
    if (!isUtf8(name)) {
        return "a file name that is not UTF-8 text";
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
    for (std::size_t i = 0; i < name.size();) {
        const CodePoint c = decodeUtf8(name, i);
        if (isHiddenCodePoint(c.value)) {
            return "a file name with an invisible or text-reversing character (U+" +
                   fmt::format("{:04X}", static_cast<unsigned>(c.value)) + ") in it";
        }
        i += c.length;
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
