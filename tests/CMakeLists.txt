find_package(doctest REQUIRED)

# The shared invariant checker and doctest's main, linked by every test program.
add_library(geodome_testlib STATIC test_main.cpp invariants.cpp cli_harness.cpp)
target_link_libraries(geodome_testlib PUBLIC geodome::core doctest::doctest geodome::options)
target_compile_definitions(geodome_testlib PRIVATE GEODOME_CLI="$<TARGET_FILE:geodome>")

function(geodome_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE geodome_testlib geodome::emit nlohmann_json::nlohmann_json
    geodome::options)
  target_compile_definitions(${name} PRIVATE
    GEODOME_CLI="$<TARGET_FILE:geodome>")
  target_compile_definitions(${name} PRIVATE GEODOME_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_test(NAME ${name} COMMAND ${name} ${${name}_ARGS})
endfunction()

if(GEODOME_SANITIZE)
  # Measuring every support-free hub is openscad's geometry, not geodome's code (which the
  # other cases run): the sanitizer build leaves it to the normal build, for CI's time.
  set(test_scad_ARGS "--test-case-exclude=support-free*")
endif()

geodome_test(test_isometric test_isometric.cpp)
geodome_test(test_base_net test_base_net.cpp)
geodome_test(test_polyhedra test_polyhedra.cpp)
geodome_test(test_mesh_writer test_mesh_writer.cpp)
geodome_test(test_cli test_cli.cpp)
add_dependencies(test_cli geodome)
geodome_test(test_fab test_fab.cpp)
target_link_libraries(test_fab PRIVATE geodome::fab)
geodome_test(test_scad test_scad.cpp)
target_link_libraries(test_scad PRIVATE geodome::fab geodome::cli)
add_dependencies(test_scad geodome)

find_package(pugixml REQUIRED)
geodome_test(test_svg test_svg.cpp)
target_link_libraries(test_svg PRIVATE geodome::fab pugixml::pugixml)
add_dependencies(test_svg geodome)
geodome_test(test_build_folder test_build_folder.cpp)
add_dependencies(test_build_folder geodome)
geodome_test(test_shelter test_shelter.cpp)
target_link_libraries(test_shelter PRIVATE geodome::fab)
add_dependencies(test_shelter geodome)
geodome_test(test_analysis test_analysis.cpp)
target_link_libraries(test_analysis PRIVATE geodome::analysis Eigen3::Eigen CHOLMOD::CHOLMOD)
add_dependencies(test_analysis geodome)
add_test(NAME test_examples COMMAND ${PROJECT_SOURCE_DIR}/tests/test_examples.sh
  $<TARGET_FILE:geodome> ${PROJECT_SOURCE_DIR}/examples)
# Issue 36: every command of docs/guide.md runs, and each picture there is what it makes.
add_test(NAME test_guide COMMAND ${PROJECT_SOURCE_DIR}/tests/test_guide.sh
  $<TARGET_FILE:geodome>)
add_test(NAME test_install COMMAND ${PROJECT_SOURCE_DIR}/tests/test_install.sh
  ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
# cpack and cmake --install of this same build must not run beside each other.
set_tests_properties(test_install PROPERTIES RUN_SERIAL ON)
add_test(NAME test_report COMMAND ${PROJECT_SOURCE_DIR}/tests/test_report.sh
  $<TARGET_FILE:geodome> ${PROJECT_SOURCE_DIR})
# Issue 21: a shared build folder is data. The swapper is the attacker of its races.
add_executable(geodome_test_swapper swapper.cpp)
geodome_test(test_trust test_trust.cpp)
add_dependencies(test_trust geodome geodome_test_swapper)
target_compile_definitions(test_trust PRIVATE
  GEODOME_SWAPPER="$<TARGET_FILE:geodome_test_swapper>")
# Issue 25: DXF beside every drawing, read by ezdxf and drawn by LibreCAD.
add_test(NAME test_dxf COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_dxf.sh
  $<TARGET_FILE:geodome> ${PROJECT_SOURCE_DIR})
# Issue 22: every file of a folder, and info and cutlist with the same options, give the
# same dome.
add_test(NAME test_agree COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/agree.py
  $<TARGET_FILE:geodome> ${CMAKE_CURRENT_BINARY_DIR}/agree)
