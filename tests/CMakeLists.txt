find_package(GTest REQUIRED)

# A native-function module, loaded by native_test through `csmp --load`.
add_library(csmp_example_module MODULE native/example_module.cpp)
target_include_directories(csmp_example_module PRIVATE ${CMAKE_SOURCE_DIR})
include(GoogleTest)

# One test program per pipeline stage, plus the deck runner (tests/decks/**).
file(GLOB CSMP_UNIT_TESTS CONFIGURE_DEPENDS unit/*_test.cpp)
foreach(src ${CSMP_UNIT_TESTS})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src} unit/test_support.cpp)
  target_include_directories(${name} PRIVATE unit)
  target_link_libraries(${name} PRIVATE csmp_core GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE CSMP_DECKS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/decks"
                                             CSMP_BINARY="$<TARGET_FILE:csmp>"
                                             CSMP_EXAMPLE_MODULE="$<TARGET_FILE:csmp_example_module>")
  add_dependencies(${name} csmp csmp_example_module)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endforeach()
foreach(t mat_writer_test output_safety_test)
  target_link_libraries(${t} PRIVATE PkgConfig::MATIO)
endforeach()

# The F/A-18 gain schedules, three ways (tests/fa18).
add_subdirectory(fa18)

# Every finding of the fuzzer (tests/fuzz/regressions) replayed through the fuzz target's code
# with an ordinary main: each must end, cleanly, within the time-out (a hang was a finding).
if(NOT CSMP_FUZZ)
  add_executable(fuzz_replay fuzz/fuzz_deck.cpp fuzz/replay_main.cpp
                             ${CMAKE_SOURCE_DIR}/interpreter/cli/bundled_modules.cpp)
  target_link_libraries(fuzz_replay PRIVATE csmp_core fa18_schedules)
  file(GLOB CSMP_FUZZ_REGRESSIONS CONFIGURE_DEPENDS fuzz/regressions/*)
  add_test(NAME fuzz_regressions COMMAND fuzz_replay ${CSMP_FUZZ_REGRESSIONS})
  set_tests_properties(fuzz_regressions PROPERTIES TIMEOUT 120)
endif()
