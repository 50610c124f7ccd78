// The one rule for every file name that a build folder supplies (parts.csv, the manifest):
// a plain name inside the folder, so that a shared folder can never make geodome read or
// write anything outside itself.
#pragma once

#include <string>
#include <string_view>

namespace geodome {

/// A UTF-8 sequence read at a byte: its code point and length; length 0 where the bytes
/// there are not well-formed UTF-8 (overlong, a surrogate, past U+10FFFF, cut short).
struct CodePoint {
    char32_t value = 0;
    std::size_t length = 0;
};
CodePoint decodeUtf8(std::string_view bytes, std::size_t at);

/// A code point that shows nothing, or that reorders the text around it: the C1 controls,
/// zero-width and bidirectional controls (U+200B-U+200F, U+202A-U+202E, U+2060-U+2069) and
/// U+FEFF. A file name may not hold one; a terminal is shown them escaped.
bool isHiddenCodePoint(char32_t cp);

/// Whether bytes are well-formed UTF-8 (no overlong forms, surrogates or code points past
/// U+10FFFF): what JSON may hold.
bool isUtf8(std::string_view bytes);

/// Why `name` is not a plain file name ending in `extension` (".stl"), or "" if it is.
/// Plain: 1 to 255 bytes of UTF-8; no '/', '\\', "..", NUL or other control character, no
/// hidden code point (isHiddenCodePoint); not starting
/// with '.' (geodome's temporaries) or '-' (it would read as an option).
std::string fileNameProblem(std::string_view name, std::string_view extension);

} // namespace geodome
