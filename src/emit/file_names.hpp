// The one rule for every file name that a build folder supplies (parts.csv, the manifest):
// a plain name inside the folder, so that a shared folder can never make geodome read or
// write anything outside itself.
#pragma once

#include <string>
#include <string_view>

namespace geodome {

/// Whether bytes are well-formed UTF-8 (no overlong forms, surrogates or code points past
/// U+10FFFF): what JSON may hold.
bool isUtf8(std::string_view bytes);

/// Why `name` is not a plain file name ending in `extension` (".stl"), or "" if it is.
/// Plain: 1 to 255 bytes of UTF-8; no '/', '\\', "..", NUL or other control character; not starting
/// with '.' (geodome's temporaries) or '-' (it would read as an option).
std::string fileNameProblem(std::string_view name, std::string_view extension);

} // namespace geodome
