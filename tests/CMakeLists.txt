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
  target_link_libraries(${name} PRIVATE csmp_api GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE CSMP_DECKS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/decks"
                                             CSMP_BINARY="$<TARGET_FILE:csmp>"
                                             CSMP_EXAMPLE_MODULE="$<TARGET_FILE:csmp_example_module>")
  add_dependencies(${name} csmp csmp_example_module)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endforeach()
foreach(t cli_test mat_writer_test output_safety_test sweep_test)
  target_link_libraries(${t} PRIVATE PkgConfig::MATIO)
endforeach()

# The F/A-18 gain schedules, three ways (tests/fa18).
add_subdirectory(fa18)

# Every finding of the fuzzer (tests/fuzz/regressions) replayed through the fuzz target's code
# with an ordinary main: each must end, cleanly, within the time-out (a hang was a finding).
if(NOT CSMP_FUZZ)
  add_executable(fuzz_replay fuzz/fuzz_deck.cpp fuzz/replay_main.cpp)
  target_link_libraries(fuzz_replay PRIVATE csmp_api)
  file(GLOB CSMP_FUZZ_REGRESSIONS CONFIGURE_DEPENDS fuzz/regressions/*)
  add_test(NAME fuzz_regressions COMMAND fuzz_replay ${CSMP_FUZZ_REGRESSIONS})
  set_tests_properties(fuzz_regressions PROPERTIES TIMEOUT 120)
  # The same for the sweep target (plan, merge, MPI wire; tests/fuzz/fuzz_sweep.cpp).
  add_executable(fuzz_sweep_replay fuzz/fuzz_sweep.cpp fuzz/replay_main.cpp)
  target_link_libraries(fuzz_sweep_replay PRIVATE csmp_api)
  file(GLOB CSMP_FUZZ_SWEEP_REGRESSIONS CONFIGURE_DEPENDS fuzz/sweep_regressions/*)
  add_test(NAME fuzz_sweep_regressions COMMAND fuzz_sweep_replay ${CSMP_FUZZ_SWEEP_REGRESSIONS})
  set_tests_properties(fuzz_sweep_regressions PROPERTIES TIMEOUT 120)
endif()

# The browser build (tools/build-web makes CSMP_WEB_SITE): the wasm module against the CLI on
# every deck, the page's own logic, and the page in Debian's headless Chromium. Each exits 77
# (skipped) when what it needs of the wasm build, web/node_modules and Chromium is missing, so
# the README's set-up alone (no tools/setup --web) runs the suite with these Skipped.
set(CSMP_WEB_SITE ${CMAKE_SOURCE_DIR}/build-web/site CACHE PATH "the built site (tools/build-web)")
find_program(CSMP_NODE node)
if(CSMP_NODE)
  # The module alone: version(), a STIFF deck (CVODE in wasm), a syntax error as a diagnostic.
  add_test(NAME wasm_smoke COMMAND ${CSMP_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/web/smoke.mjs
                                   ${CSMP_WEB_SITE})
  set_tests_properties(wasm_smoke PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)
  add_test(NAME wasm_matches_cli
           COMMAND ${CSMP_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/web/compare_with_cli.mjs
                   ${CSMP_WEB_SITE} $<TARGET_FILE:csmp>)
  add_test(NAME web_page_in_chromium
           COMMAND ${CSMP_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/web/browser_test.mjs ${CSMP_WEB_SITE}
                   --no-screenshots)
  set_tests_properties(wasm_matches_cli web_page_in_chromium
                       PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900)
  # Chromium wants both cores to itself; the timings it prints are then meaningful.
  set_tests_properties(web_page_in_chromium PROPERTIES RUN_SERIAL TRUE)
  add_test(NAME web_page_logic COMMAND ${CSMP_NODE}
                                       ${CMAKE_CURRENT_SOURCE_DIR}/web/page_logic_test.mjs)
  set_tests_properties(web_page_logic PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)
  # The skips above, proved where the set-up is present too: every tests/web/*.mjs run from a
  # copy of tests/ and web/ without node_modules, against a missing site, must exit 77.
  find_program(CSMP_BASH bash)
  if(CSMP_BASH)
    add_test(NAME web_tests_skip_without_setup
             COMMAND ${CSMP_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/web/skip_without_setup.sh
                     ${CSMP_NODE} ${CMAKE_SOURCE_DIR})
    set_tests_properties(web_tests_skip_without_setup PROPERTIES TIMEOUT 300)
  endif()
endif()

# The Python module (python/): pytest from Debian, one CTest test per file of python/tests,
# and the notebooks of examples/notebooks executed with nbclient (a failing cell fails). A file
# whose every test skips (test_dask.py without python3-distributed, test_mpi.py without mpirun)
# is Skipped: python/tests/run_pytest.py then exits 77 where pytest says 0 (Passed) or, for a
# module skipped whole, 5 (Failed).
if(TARGET _csmp)
  set(CSMP_PYTEST_ENV
      PYTHONPATH=${CSMP_PYTHON_PATH} CSMP_EXE=$<TARGET_FILE:csmp>
      CSMP_SOURCE_DIR=${CMAKE_SOURCE_DIR} CSMP_CACHE_DIR=${CMAKE_BINARY_DIR}/native-cache
      OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
      OMPI_MCA_btl_vader_single_copy_mechanism=none MPLBACKEND=Agg)
  file(GLOB CSMP_PYTESTS CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/python/tests/test_*.py)
  foreach(t ${CSMP_PYTESTS})
    get_filename_component(name ${t} NAME_WE)
    add_test(NAME python_${name}
             COMMAND ${CSMP_PYTHON} ${CMAKE_SOURCE_DIR}/python/tests/run_pytest.py -q
                     -p no:cacheprovider ${t}
             WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
    set_tests_properties(python_${name} PROPERTIES ENVIRONMENT "${CSMP_PYTEST_ENV}" TIMEOUT 600
                                                   SKIP_RETURN_CODE 77)
  endforeach()
  file(GLOB CSMP_NOTEBOOKS CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/examples/notebooks/*.ipynb)
  foreach(nb ${CSMP_NOTEBOOKS})
    get_filename_component(name ${nb} NAME_WE)
    add_test(NAME notebook_${name}
             COMMAND ${CSMP_PYTHON} ${CMAKE_SOURCE_DIR}/python/tests/run_notebook.py ${nb}
             WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
    set_tests_properties(notebook_${name} PROPERTIES ENVIRONMENT "${CSMP_PYTEST_ENV}" TIMEOUT 600)
  endforeach()
endif()
