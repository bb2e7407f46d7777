# Fuzz targets (DESIGN.md's inputs a user controls). Every build replays the
# committed corpus through each target as a ctest test, so a finding added
# there stays a regression test. With PAPILIO_FUZZ=ON (clang, libFuzzer) each
# target is also built as a fuzzer:  build-fuzz/tests/fuzz/papilio_fuzz_NAME
#   -max_total_time=60 tests/fuzz/corpus/NAME   (cmake/setup.sh test runs each briefly)
set(papilio_fuzz_targets
  "scene_file\;papilio_io_scene"
  "set_override\;papilio_io_scene"
  "frame_list\;papilio_base"
  "frame_pattern\;papilio_io_frames"
  "model_import\;papilio_io_model"
  "guide_csv\;papilio_io_guide"
  "control_file\;papilio_io_controls")
foreach(entry ${papilio_fuzz_targets})
  list(GET entry 0 name)
  list(GET entry 1 lib)
  set(sources ${CMAKE_CURRENT_SOURCE_DIR}/${name}_fuzz.cpp)
  # The --frames parser lives in clip/, whose library links everything: build just its file.
  if(name STREQUAL "frame_list")
    list(APPEND sources ${PAPILIO_SOURCE_DIR}/src/clip/frame_range.cpp)
  endif()
  add_executable(papilio_fuzz_${name}_replay ${sources} ${CMAKE_CURRENT_SOURCE_DIR}/replay_main.cpp)
  target_link_libraries(papilio_fuzz_${name}_replay PRIVATE ${lib} papilio_options)
  target_include_directories(papilio_fuzz_${name}_replay PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  add_test(NAME FuzzCorpus.${name}
           COMMAND papilio_fuzz_${name}_replay ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  set_tests_properties(FuzzCorpus.${name} PROPERTIES LABELS fuzz)
  if(PAPILIO_FUZZ)
    add_executable(papilio_fuzz_${name} ${sources})
    target_link_libraries(papilio_fuzz_${name} PRIVATE ${lib} papilio_options)
    target_include_directories(papilio_fuzz_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_options(papilio_fuzz_${name} PRIVATE -fsanitize=fuzzer)
  endif()
endforeach()
