# Fuzz targets: every parser of text that a user or a file supplies, each with a property
# (fuzz_*.cpp say which). Under GEODOME_FUZZ (clang) each is a libFuzzer program that
# tools/fuzz runs for a bounded time; otherwise each is built with standalone_main.cpp. In
# every build ctest replays each target's corpus, the seeds and every crash kept as a
# regression.
set(GEODOME_FUZZ_TARGETS length fraction sheet parts_csv stl manifest analysis_args rebuild
  prices)
add_custom_target(fuzz_all)
if(NOT GEODOME_FUZZ)
  add_library(geodome_fuzz_replay OBJECT standalone_main.cpp)
  target_link_libraries(geodome_fuzz_replay PRIVATE geodome::options)
endif()
foreach(t ${GEODOME_FUZZ_TARGETS})
  if(GEODOME_FUZZ)
    add_executable(fuzz_${t} fuzz_${t}.cpp)
    target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
    # -runs=0: run each input of the corpus once, then stop.
    add_test(NAME fuzz_${t} COMMAND fuzz_${t} -runs=0 ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${t})
  else()
    add_executable(fuzz_${t} fuzz_${t}.cpp $<TARGET_OBJECTS:geodome_fuzz_replay>)
    add_test(NAME fuzz_${t} COMMAND fuzz_${t} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${t})
  endif()
  target_include_directories(fuzz_${t} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(fuzz_${t} PRIVATE geodome::cli geodome::options)
  add_dependencies(fuzz_all fuzz_${t})
endforeach()
