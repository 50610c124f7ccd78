# Writes OUT, a C++ source holding the text of every template in DIR, so the program needs
# no install path to find templates/. The text's source of truth stays in templates/.
#   cmake -DOUT=embedded_templates.cpp -DDIR=templates -P embed_templates.cmake
file(GLOB FILES "${DIR}/*.scad" "${DIR}/*.in" "${DIR}/*.svg" "${DIR}/*.js" "${DIR}/*.css")
list(SORT FILES)
# EXTRA: more files, separated by |, embedded under their own names (three.js from Debian's
# libjs-three, for the report page).
if(EXTRA)
  string(REPLACE "|" ";" extra "${EXTRA}")
  list(APPEND FILES ${extra})
endif()
set(body "")
foreach(f IN LISTS FILES)
  file(READ "${f}" text)
  get_filename_component(name "${f}" NAME)
  string(APPEND body "    {\"${name}\", R\"geodome_template(${text})geodome_template\"},\n")
endforeach()
file(WRITE "${OUT}.new" "// Generated from templates/ by cmake/embed_templates.cmake; edit those files instead.
#include \"emit/templates.hpp\"

namespace geodome::detail {
const std::vector<std::pair<std::string_view, std::string_view>>& embeddedTemplates() {
    static const std::vector<std::pair<std::string_view, std::string_view>> all = {
${body}    };
    return all;
}
} // namespace geodome::detail
")
file(COPY_FILE "${OUT}.new" "${OUT}" ONLY_IF_DIFFERENT)
file(REMOVE "${OUT}.new")
