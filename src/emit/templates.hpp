// The OpenSCAD and SVG templates of templates/, built into the program, and the one way
// C++ fills them: @NAME@ placeholders replaced by data.
#pragma once

#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace geodome {

/// The text of templates/<name>; throws std::logic_error for an unknown name.
std::string_view templateText(std::string_view name);

/// Replaces each @KEY@ with values[KEY]. Throws std::logic_error if the text names a key
/// that values lacks, or values holds a key the text never names.
std::string fillTemplate(std::string_view text, const std::map<std::string, std::string>& values);

namespace detail {
const std::vector<std::pair<std::string_view, std::string_view>>& embeddedTemplates();
}

} // namespace geodome
