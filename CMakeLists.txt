cmake_minimum_required(VERSION 3.25)
project(geodome VERSION 0.1.0 LANGUAGES CXX)

option(GEODOME_WERROR "Treat compiler warnings as errors (CI turns this on)" OFF)
option(GEODOME_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(GEODOME_BUILD_TESTS "Build the tests" ON)
option(GEODOME_FUZZ "Build the fuzz targets for libFuzzer (clang), with ASan and UBSan" OFF)
option(GEODOME_BUILD_BENCH "Build the benchmarks (bench/)" ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()
# Line tables only (-g1), not full debug information: backtraces and profiles keep their
# files and lines, and the build takes a third less time. A value given on the command line
# stays.
if(CMAKE_CXX_FLAGS_RELWITHDEBINFO STREQUAL "-O2 -g -DNDEBUG")
  set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O2 -g1 -DNDEBUG" CACHE STRING
    "Flags used by the CXX compiler during RELWITHDEBINFO builds." FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 2 REQUIRED)

# Flags every geodome target takes: warnings, and no fused multiply-add contraction, so the
# same input gives byte-identical output on every machine.
add_library(geodome_options INTERFACE)
add_library(geodome::options ALIAS geodome_options)
target_compile_options(geodome_options INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wold-style-cast -Wcast-align
  -Woverloaded-virtual -Wnull-dereference -Wformat=2 -Wimplicit-fallthrough
  -ffp-contract=off
  # GCC 12 sees a null dereference in CLI11's own detail::split (StringTools.hpp:50), and in
  # Eigen's SparseCompressedBase::nonZeros where viewAsCholmod inlines it, wherever they are
  # inlined: false positives in system headers. Targets that use them set
  # GEODOME_NULL_DEREFERENCE_OFF to turn that one warning off.
  $<$<AND:$<CXX_COMPILER_ID:GNU>,$<BOOL:$<TARGET_PROPERTY:GEODOME_NULL_DEREFERENCE_OFF>>>:-Wno-null-dereference>)
if(GEODOME_WERROR)
  target_compile_options(geodome_options INTERFACE -Werror)
endif()
if(GEODOME_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "GEODOME_FUZZ needs clang: -DCMAKE_CXX_COMPILER=clang++")
  endif()
  target_compile_options(geodome_options INTERFACE
    -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(geodome_options INTERFACE -fsanitize=address,undefined)
endif()
if(GEODOME_SANITIZE)
  # At -O1, as the sanitizers' documentation suggests: the tests run several times faster
  # than at -O0, and every check still fires. Line tables only (-g1): reports keep their
  # file and line, and the build is much faster.
  target_compile_options(geodome_options INTERFACE
    -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer
    "$<$<CONFIG:Debug>:-O1;-g1>")
  target_link_options(geodome_options INTERFACE -fsanitize=address,undefined)
endif()

# Geometry core: no fmt, JSON, files or argv.
add_library(geodome_core
  src/core/adjacency.cpp
  src/core/geodesic.cpp
  src/core/base_net.cpp
  src/core/measure.cpp
  src/core/primary_triangle.cpp)
add_library(geodome::core ALIAS geodome_core)
target_include_directories(geodome_core PUBLIC src)
target_link_libraries(geodome_core PRIVATE geodome::options)

# Fabrication: domes, struts, hubs, panels, cutting plans. No fmt, JSON, files or argv.
# Folders where a concern has several files: layout/ (sheets, polygons, their spatial
# index), net/ (the paper net).
add_library(geodome_fab src/fab/bolts.cpp src/fab/cutlist.cpp src/fab/dome.cpp src/fab/fit.cpp src/fab/hubs/flat_plate.cpp src/fab/hubs/plate.cpp src/fab/hubs/socket.cpp src/fab/frame_mesh.cpp
  src/fab/layout/layout.cpp src/fab/layout/polygon2d.cpp src/fab/layout/detail/convex_hull.cpp
  src/fab/layout/detail/occupied.cpp src/fab/net/net.cpp src/fab/units.cpp
  src/fab/detail/row_grouper.cpp src/fab/detail/shelter.cpp)
add_library(geodome::fab ALIAS geodome_fab)
find_package(Threads REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
# Boost.Geometry's rtree (header-only, Debian libboost-dev): the sheets' spatial index.
find_package(Boost 1.74 REQUIRED)
target_link_libraries(geodome_fab PUBLIC geodome::core Threads::Threads PRIVATE geodome::options
  Eigen3::Eigen Boost::headers)

# Analysis: will the frame stand? Stands on the fabrication layer (core -> fab -> analysis);
# its solvers stay private: Eigen, CHOLMOD (SuiteSparse's sparse Cholesky, Debian
# libsuitesparse-dev) and Spectra (eigenvalues for buckling, Debian libspectra-dev).
list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
find_package(CHOLMOD REQUIRED)
find_package(spectra 1.0 REQUIRED CONFIG)
# One file per job: the model, the loads (a file per code), the solver, buckling, the verdict
# and sizing (fmt for the verdict's words).
add_library(geodome_analysis src/analysis/model.cpp src/analysis/loads/load_case.cpp
  src/analysis/loads/en1991_1_3_snow.cpp src/analysis/loads/en1991_1_4_wind.cpp
  src/analysis/solver.cpp src/analysis/supernodal.cpp src/analysis/buckling.cpp src/analysis/verdict.cpp
  src/analysis/joints.cpp
  src/analysis/detail/quantity.cpp)
add_library(geodome::analysis ALIAS geodome_analysis)
target_link_libraries(geodome_analysis PUBLIC geodome::fab PRIVATE geodome::options
  fmt::fmt Eigen3::Eigen CHOLMOD::CHOLMOD Spectra::Spectra)
set_target_properties(geodome_analysis PROPERTIES GEODOME_NULL_DEREFERENCE_OFF ON)

# templates/ built into the program (emit/templates.hpp reads them).
file(GLOB GEODOME_TEMPLATES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/templates/*.scad
  ${PROJECT_SOURCE_DIR}/templates/*.in ${PROJECT_SOURCE_DIR}/templates/*.svg
  ${PROJECT_SOURCE_DIR}/templates/*.js ${PROJECT_SOURCE_DIR}/templates/*.css)
# three.js for the report page's 3D view: Debian's libjs-three, built into the program.
find_file(GEODOME_THREE_JS three.min.js PATHS /usr/share/javascript/three NO_DEFAULT_PATH REQUIRED)
find_file(GEODOME_ORBIT_JS OrbitControls.js PATHS /usr/share/javascript/three/examples/js/controls
  NO_DEFAULT_PATH REQUIRED)
set(GEODOME_EMBEDDED ${PROJECT_BINARY_DIR}/embedded_templates.cpp)
add_custom_command(OUTPUT ${GEODOME_EMBEDDED}
  COMMAND ${CMAKE_COMMAND} -DOUT=${GEODOME_EMBEDDED} -DDIR=${PROJECT_SOURCE_DIR}/templates
    "-DEXTRA=${GEODOME_THREE_JS}|${GEODOME_ORBIT_JS}"
    -P ${PROJECT_SOURCE_DIR}/cmake/embed_templates.cmake
  DEPENDS ${GEODOME_TEMPLATES} ${PROJECT_SOURCE_DIR}/cmake/embed_templates.cmake
    ${GEODOME_THREE_JS} ${GEODOME_ORBIT_JS}
  COMMENT "Embedding templates/ and three.js" VERBATIM)
# Each template is one string literal, three.js one of 850 KB: clang's -Wpedantic warns of
# any over 64 KB (GCC's does not), and both compilers take them.
set_source_files_properties(${GEODOME_EMBEDDED} PROPERTIES
  COMPILE_OPTIONS "$<$<CXX_COMPILER_ID:Clang>:-Wno-overlength-strings>")

# Emitters: text formats built from the core's and the fabrication layer's data.
add_library(geodome_emit src/emit/analysis_writer.cpp src/emit/gltf_writer.cpp src/emit/report_writer.cpp
  src/emit/mesh_writer.cpp src/emit/cutlist_writer.cpp src/emit/file_names.cpp
  src/emit/scad_project.cpp src/emit/stl.cpp src/emit/svg_writer.cpp src/emit/templates.cpp
  src/emit/dxf_writer.cpp src/emit/svg_reader.cpp src/emit/pdf_writer.cpp src/emit/bom_writer.cpp
  ${GEODOME_EMBEDDED})
target_include_directories(geodome_emit PUBLIC src)
add_library(geodome::emit ALIAS geodome_emit)
find_package(TinyGLTF REQUIRED)
# dxflib (Debian's libdxflib-dev) ships a pkg-config file and no CMake package.
find_package(PkgConfig REQUIRED)
pkg_check_modules(DXFLIB REQUIRED IMPORTED_TARGET dxflib)
target_link_libraries(geodome_emit PUBLIC geodome::core geodome::fab geodome::analysis
  nlohmann_json::nlohmann_json
  PRIVATE fmt::fmt geodome::options TinyGLTF::TinyGLTF PkgConfig::DXFLIB)

# The command line: one file per command (src/cli/), in a library the fuzz targets link too.
find_package(OpenSSL REQUIRED) # SHA-256 for the build manifest
set(GEODOME_CLI_SOURCES src/cli/analyze.cpp src/cli/args.cpp src/cli/build.cpp src/cli/build_folder.cpp
  src/cli/docs.cpp
  src/cli/cutlist.cpp src/cli/export.cpp src/cli/fit.cpp src/cli/info.cpp src/cli/interrupt.cpp
  src/cli/child.cpp src/cli/folder.cpp src/cli/manifest.cpp src/cli/openscad_runner.cpp
  src/cli/slicer_profiles.cpp src/cli/plates.cpp
  src/cli/options.cpp src/cli/parse.cpp src/cli/render.cpp)
add_library(geodome_cli STATIC ${GEODOME_CLI_SOURCES})
add_library(geodome::cli ALIAS geodome_cli)
# CLI11 is header-only and slow to parse (about 6 s a file here, at any -O), and most
# command files include it: the library compiles as one unity file, so it is parsed once.
# (A precompiled header was slower: loading it cost as much.) Names in anonymous
# namespaces must therefore differ across src/cli files.
set_target_properties(geodome_cli PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0
  GEODOME_NULL_DEREFERENCE_OFF ON)
# The vendor bundles' reader includes no CLI11: compiled on its own, its helpers' names free.
set_source_files_properties(src/cli/slicer_profiles.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
target_link_libraries(geodome_cli PUBLIC geodome::core geodome::fab geodome::emit fmt::fmt
  CLI11::CLI11 PRIVATE OpenSSL::Crypto geodome::options)
target_compile_definitions(geodome_cli PRIVATE GEODOME_VERSION="${PROJECT_VERSION}")

# The commit the program is built from, for --version: read when CMake configures, and
# CMake configures again whenever a commit moves HEAD (.git/logs/HEAD changes).
set(GEODOME_COMMIT "unknown")
find_package(Git QUIET)
if(GIT_FOUND AND EXISTS ${PROJECT_SOURCE_DIR}/.git)
  execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --short=12 HEAD
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} OUTPUT_VARIABLE GEODOME_COMMIT
    OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE git_failed)
  if(git_failed OR GEODOME_COMMIT STREQUAL "")
    set(GEODOME_COMMIT "unknown")
  endif()
  if(EXISTS ${PROJECT_SOURCE_DIR}/.git/logs/HEAD)
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
      ${PROJECT_SOURCE_DIR}/.git/logs/HEAD)
  endif()
endif()

add_executable(geodome src/cli/main.cpp)
target_link_libraries(geodome PRIVATE geodome::cli geodome::options)
target_compile_definitions(geodome PRIVATE GEODOME_VERSION="${PROJECT_VERSION}"
  GEODOME_COMMIT="${GEODOME_COMMIT}")
set_target_properties(geodome PROPERTIES GEODOME_NULL_DEREFERENCE_OFF ON)

# The package's maintainer, set at configure time: -DGEODOME_MAINTAINER="Name <email>", else
# DEBFULLNAME and DEBEMAIL, else the author of the source tree's last commit.
set(GEODOME_MAINTAINER "" CACHE STRING "the .deb's maintainer: Name <email>")
set(geodome_maintainer "${GEODOME_MAINTAINER}")
if(NOT geodome_maintainer AND DEFINED ENV{DEBFULLNAME} AND DEFINED ENV{DEBEMAIL})
  set(geodome_maintainer "$ENV{DEBFULLNAME} <$ENV{DEBEMAIL}>")
endif()
if(NOT geodome_maintainer)
  execute_process(COMMAND git -C ${PROJECT_SOURCE_DIR} log -1 "--format=%an <%ae>"
    OUTPUT_VARIABLE geodome_maintainer OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
endif()
if(NOT geodome_maintainer MATCHES "^[^<>]+ <[^<>@ ]+@[^<>@ ]+>$")
  message(WARNING "no maintainer for the .deb: cpack will refuse until one is set with "
    "-DGEODOME_MAINTAINER=\"Name <email>\"")
  set(geodome_maintainer "")
endif()
# The changelog's newest entry is this version.
file(STRINGS packaging/changelog.in geodome_changelog_head LIMIT_COUNT 1)
if(NOT geodome_changelog_head MATCHES "^geodome \\(${PROJECT_VERSION}\\) ")
  message(FATAL_ERROR "packaging/changelog.in does not begin with version ${PROJECT_VERSION}: "
    "${geodome_changelog_head}")
endif()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS packaging/changelog.in)
file(READ packaging/changelog.in geodome_changelog)
string(REPLACE "@GEODOME_MAINTAINER@" "${geodome_maintainer}" geodome_changelog
  "${geodome_changelog}")
file(WRITE ${PROJECT_BINARY_DIR}/changelog.new "${geodome_changelog}")
file(COPY_FILE ${PROJECT_BINARY_DIR}/changelog.new ${PROJECT_BINARY_DIR}/changelog ONLY_IF_DIFFERENT)
# The man page and the bash completion, written by the program from its own definitions;
# the man page and the changelog gzipped with -n (no name or time in the header), as Debian
# wants them and so that the same build gives the same bytes.
add_custom_command(OUTPUT ${PROJECT_BINARY_DIR}/geodome.1 ${PROJECT_BINARY_DIR}/geodome.bash
  ${PROJECT_BINARY_DIR}/geodome.1.gz
  COMMAND geodome --help-man > ${PROJECT_BINARY_DIR}/geodome.1
  COMMAND geodome --help-bash-completion > ${PROJECT_BINARY_DIR}/geodome.bash
  COMMAND gzip -9n -c ${PROJECT_BINARY_DIR}/geodome.1 > ${PROJECT_BINARY_DIR}/geodome.1.gz
  DEPENDS geodome VERBATIM)
add_custom_command(OUTPUT ${PROJECT_BINARY_DIR}/changelog.gz
  COMMAND gzip -9n -c ${PROJECT_BINARY_DIR}/changelog > ${PROJECT_BINARY_DIR}/changelog.gz
  DEPENDS ${PROJECT_BINARY_DIR}/changelog VERBATIM)
add_custom_target(geodome_docs ALL DEPENDS ${PROJECT_BINARY_DIR}/geodome.1
  ${PROJECT_BINARY_DIR}/geodome.bash ${PROJECT_BINARY_DIR}/geodome.1.gz
  ${PROJECT_BINARY_DIR}/changelog.gz)

# cmake --install build [--prefix P]: the program, the OpenSCAD library where OpenSCAD
# looks for libraries, the JSON Schemas, the man page, the completion and the examples.
include(GNUInstallDirs)
install(TARGETS geodome RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES templates/geodome.scad DESTINATION ${CMAKE_INSTALL_DATADIR}/openscad/libraries/geodome)
install(DIRECTORY schema/ DESTINATION ${CMAKE_INSTALL_DATADIR}/geodome/schema
  FILES_MATCHING PATTERN "*.json")
install(FILES ${PROJECT_BINARY_DIR}/geodome.1.gz DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
install(FILES packaging/copyright ${PROJECT_BINARY_DIR}/changelog.gz
  DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(FILES ${PROJECT_BINARY_DIR}/geodome.bash DESTINATION
  ${CMAKE_INSTALL_DATADIR}/bash-completion/completions RENAME geodome)
install(DIRECTORY examples/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/examples)

# cpack -G DEB: a Debian package whose dependencies dpkg-shlibdeps finds from the binary.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME geodome)
set(CPACK_PACKAGE_VENDOR "the geodome developers")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
  "geodesic domes and Goldberg polyhedra for makers: cut lists, hubs, panels, nets")
set(CPACK_PACKAGE_DESCRIPTION "geodome turns a geodesic polyhedron GD(m,n) of any class, or
its dual the Goldberg polyhedron GP(m,n), into what a maker needs to build
it: strut and hub cut lists, hub angles, panel outlines, dome cuts with a
riser wall and a door, OpenSCAD hubs rendered to STL, SVG panel sheets and
glueable paper nets, a structural check, a report page and a glTF model.")
set(CPACK_PACKAGE_CONTACT "${geodome_maintainer}")
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "${geodome_maintainer}")
set(CPACK_STRIP_FILES ON)
# At cpack time: no package without a maintainer.
file(WRITE ${PROJECT_BINARY_DIR}/CPackProject.cmake
  "if(NOT CPACK_DEBIAN_PACKAGE_MAINTAINER)\n"
  "  message(FATAL_ERROR \"the .deb has no maintainer: configure with "
  "-DGEODOME_MAINTAINER='Name <email>'\")\n"
  "endif()\n")
set(CPACK_PROJECT_CONFIG_FILE ${PROJECT_BINARY_DIR}/CPackProject.cmake)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "openscad, bubblewrap")
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "calculix-ccx, prusa-slicer")
include(CPack)

if(GEODOME_BUILD_BENCH)
  add_executable(geodome_bench_core bench/bench_core.cpp)
  target_link_libraries(geodome_bench_core PRIVATE geodome::core geodome::emit fmt::fmt
    geodome::options)
  foreach(bench cutlist layout analysis)
    add_executable(geodome_bench_${bench} bench/bench_${bench}.cpp)
    target_link_libraries(geodome_bench_${bench} PRIVATE geodome::core geodome::fab
      geodome::analysis fmt::fmt
      geodome::options)
  endforeach()
endif()

if(GEODOME_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(GEODOME_BUILD_TESTS OR GEODOME_FUZZ)
  add_subdirectory(fuzz)
endif()
