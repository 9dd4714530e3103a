cmake_minimum_required(VERSION 3.25)
project(csmp VERSION 0.1.0 LANGUAGES CXX)

# csmp: an interpreter for IBM's CSMP continuous-system simulation language.
# Pipeline stages live in interpreter/<stage>/, the block library in stdlib/.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# The libraries are linked into the Python module (python/) too: position-independent code
# (not in the WebAssembly build, which links statically).
if(NOT EMSCRIPTEN)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(CSMP_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(CSMP_BUILD_TESTS "Build the test suite" ON)

if(EMSCRIPTEN)
  # The WebAssembly build (tools/build-web, emcmake): no CLI, matio, tests or fuzzing. Debian's
  # header-only Boost, fmt (FMT_HEADER_ONLY) and nlohmann json are seen through symlinks in the
  # build tree, never /usr/include itself (its glibc headers would shadow emscripten's libc).
  set(CSMP_BUILD_TESTS OFF)
  set(CSMP_WEB_INCLUDE ${CMAKE_BINARY_DIR}/host-include)
  file(MAKE_DIRECTORY ${CSMP_WEB_INCLUDE})
  foreach(dir boost fmt nlohmann eigen3)
    if(NOT EXISTS /usr/include/${dir})
      message(FATAL_ERROR "/usr/include/${dir} is missing (tools/setup --web installs it)")
    endif()
    file(CREATE_LINK /usr/include/${dir} ${CSMP_WEB_INCLUDE}/${dir} SYMBOLIC)
  endforeach()
  foreach(target Boost::boost fmt::fmt nlohmann_json::nlohmann_json)
    add_library(${target} INTERFACE IMPORTED)
    target_include_directories(${target} INTERFACE ${CSMP_WEB_INCLUDE})
  endforeach()
  target_compile_definitions(fmt::fmt INTERFACE FMT_HEADER_ONLY)
  add_library(Eigen3::Eigen INTERFACE IMPORTED)
  target_include_directories(Eigen3::Eigen INTERFACE ${CSMP_WEB_INCLUDE}/eigen3)
  # Spirit X3 reports expectation failures by throwing, and csmp catches its own errors: C++
  # exceptions on (emscripten's default aborts at the first throw): wasm's own exceptions
  # (Chrome 95, Firefox 100, Safari 15.2, node 17), a module 16% smaller and runs 25% faster
  # than with -fexceptions, emulated through JS calls, which any browser runs.
  set(CSMP_WEB_EXCEPTIONS -fwasm-exceptions CACHE STRING "-fwasm-exceptions or -fexceptions")
  add_compile_options(${CSMP_WEB_EXCEPTIONS})
  add_link_options(${CSMP_WEB_EXCEPTIONS})
  # emcc's JS optimizer needs Debian's acorn (node-acorn), which a node not from Debian (e.g.
  # NodeSource's) finds only through NODE_PATH.
  set(CMAKE_CXX_LINKER_LAUNCHER ${CMAKE_COMMAND} -E env NODE_PATH=/usr/share/nodejs)
else()
find_package(Boost 1.74 REQUIRED)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
# Eigen (Debian's libeigen3-dev, header-only): eigenvalues for control-law analysis.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(PkgConfig REQUIRED)
# Debian's libmatio-dev: the tests read csmp's --mat files back with it (csmp writes MAT v5
# itself, so the program does not load matio and HDF5 at start-up).
pkg_check_modules(MATIO REQUIRED IMPORTED_TARGET matio)
endif()

# SUNDIALS CVODE (METHOD STIFF, CVADAMS): Debian 12's libsundials-dev 6.4 names its targets
# SUNDIALS::cvode_shared, ...; SUNDIALS 7 names them SUNDIALS::cvode, ...; the static build of
# Debian's source for WebAssembly (tools/build-web) SUNDIALS::cvode_static, ...
find_package(SUNDIALS 6.4 REQUIRED CONFIG)
set(CSMP_SUNDIALS_LIBS)
foreach(part cvode nvecserial sunmatrixdense sunlinsoldense sunnonlinsolfixedpoint)
  if(TARGET SUNDIALS::${part})
    list(APPEND CSMP_SUNDIALS_LIBS SUNDIALS::${part})
  elseif(TARGET SUNDIALS::${part}_shared)
    list(APPEND CSMP_SUNDIALS_LIBS SUNDIALS::${part}_shared)
  elseif(TARGET SUNDIALS::${part}_static)
    list(APPEND CSMP_SUNDIALS_LIBS SUNDIALS::${part}_static)
  else()
    message(FATAL_ERROR "SUNDIALS has no ${part} library (tools/setup installs libsundials-dev)")
  endif()
endforeach()

# The fuzz targets (tests/fuzz, tools/fuzz): clang's libFuzzer over the whole pipeline
# (fuzz_deck) and the sweep's readers (fuzz_sweep), with ASan and UBSan; every other target is
# instrumented for coverage.
option(CSMP_FUZZ "Build the libFuzzer target tests/fuzz (clang only)" OFF)
if(CSMP_FUZZ)
  set(CSMP_SANITIZE ON)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
if(CSMP_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
add_compile_options(-Wall -Wextra)

file(GLOB CSMP_CORE_SOURCES CONFIGURE_DEPENDS
  interpreter/cards/*.cpp interpreter/diag/*.cpp interpreter/ast/*.cpp interpreter/parse/*.cpp
  interpreter/sema/*.cpp interpreter/sort/*.cpp interpreter/lower/*.cpp interpreter/run/*.cpp
  interpreter/output/*.cpp interpreter/pipeline/*.cpp interpreter/fortran/*.cpp interpreter/io/*.cpp
  interpreter/explain/*.cpp interpreter/native/*.cpp stdlib/*.cpp)

# Compile mode's generated sources start with the inline blocks and the calling convention,
# verbatim (interpreter/native/prelude.hpp): pasted into a source file here.
file(READ stdlib/inline_blocks.hpp CSMP_PRELUDE_BLOCKS)
file(READ interpreter/native/abi.hpp CSMP_PRELUDE_ABI)
configure_file(cmake/native_prelude.cpp.in ${CMAKE_BINARY_DIR}/generated/native_prelude.cpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
  stdlib/inline_blocks.hpp interpreter/native/abi.hpp cmake/native_prelude.cpp.in)
list(APPEND CSMP_CORE_SOURCES ${CMAKE_BINARY_DIR}/generated/native_prelude.cpp)

# Start-up (docs/performance.md): loading libstdc++ and libfmt as shared libraries costs a
# process about 3 ms here, twice what the rest of a small deck's run takes. The programs link
# libstdc++ statically and use fmt header-only (the sanitizer builds keep the shared ones).
option(CSMP_STATIC_RUNTIME "Link csmp with libstdc++ statically and fmt header-only" ON)
if(CSMP_STATIC_RUNTIME AND NOT EMSCRIPTEN AND NOT CSMP_SANITIZE)
  set(CSMP_FMT fmt::fmt-header-only)
else()
  set(CSMP_FMT fmt::fmt)
endif()

add_library(csmp_core STATIC ${CSMP_CORE_SOURCES})
target_include_directories(csmp_core PUBLIC interpreter ${CMAKE_SOURCE_DIR})
target_link_libraries(csmp_core PUBLIC Boost::boost ${CSMP_FMT} ${CSMP_SUNDIALS_LIBS}
                                        ${CMAKE_DL_LIBS})

target_compile_definitions(csmp_core PUBLIC CSMP_VERSION="${PROJECT_VERSION}")

# The F/A-18 model's native gain schedules (models/fa18/schedules), bundled into csmp.
add_subdirectory(models/fa18/schedules)

# The library API (interpreter/api/csmp.hpp): what the CLI, the browser build and the Python
# module call. It adds the bundled native modules and the writers a host asks for.
# Control-law analysis (interpreter/analysis, issue 26) stands beside the API it serves.
file(GLOB CSMP_API_SOURCES CONFIGURE_DEPENDS interpreter/api/*.cpp interpreter/sweep/*.cpp
  interpreter/analysis/*.cpp)
add_library(csmp_api STATIC ${CSMP_API_SOURCES})
target_link_libraries(csmp_api PUBLIC csmp_core fa18_schedules Eigen3::Eigen)

if(EMSCRIPTEN)
  # csmp.js + csmp.wasm (web/wasm/README.md): the library API for the page's worker and node.
  # --bind is 3.1.6's spelling of -lembind, TOTAL_STACK of STACK_SIZE (the recursive-descent
  # parser and the sort recurse); node reads the .wasm from disk (cmake/csmp_web_pre.js).
  add_executable(csmp_web web/wasm/bindings.cpp)
  target_link_libraries(csmp_web PRIVATE csmp_api nlohmann_json::nlohmann_json)
  set_target_properties(csmp_web PROPERTIES OUTPUT_NAME csmp)
  target_link_options(csmp_web PRIVATE --bind -sMODULARIZE=1 -sEXPORT_NAME=createCsmp
    -sENVIRONMENT=web,worker,node -sALLOW_MEMORY_GROWTH=1 -sTOTAL_STACK=16MB
    -sINITIAL_MEMORY=32MB --pre-js ${CMAKE_SOURCE_DIR}/cmake/csmp_web_pre.js)
  set_property(TARGET csmp_web APPEND PROPERTY LINK_DEPENDS ${CMAKE_SOURCE_DIR}/cmake/csmp_web_pre.js)
else()
file(GLOB CSMP_CLI_SOURCES CONFIGURE_DEPENDS interpreter/cli/*.cpp)
add_executable(csmp ${CSMP_CLI_SOURCES})
target_link_libraries(csmp PRIVATE csmp_api CLI11::CLI11)
if(CSMP_FMT STREQUAL "fmt::fmt-header-only")
  target_link_options(csmp PRIVATE -static-libstdc++ -static-libgcc)
endif()

# `mpirun -n P csmp sweep`: csmp loads libcsmp_mpi.so (beside it) only under an MPI launcher,
# so csmp itself never links MPI (interpreter/sweep/mpi.hpp). Built when an MPI is installed
# (tools/setup installs Debian's OpenMPI).
enable_language(C)
find_package(MPI COMPONENTS C QUIET)
if(MPI_C_FOUND)
  add_library(csmp_mpi MODULE interpreter/sweep/mpi_module.c)
  target_link_libraries(csmp_mpi PRIVATE MPI::MPI_C)
  set_target_properties(csmp_mpi PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
  add_dependencies(csmp csmp_mpi)
else()
  message(STATUS "No MPI found: csmp sweep runs in one process (tools/setup installs OpenMPI)")
endif()
endif()

# The Python module (python/): when pybind11 is installed; not in the sanitizer builds (the
# interpreter would have to preload ASan) nor the wasm build.
option(CSMP_BUILD_PYTHON "Build the Python module in python/" ON)
if(CSMP_BUILD_PYTHON AND NOT EMSCRIPTEN AND NOT CSMP_SANITIZE)
  add_subdirectory(python)
endif()

if(CSMP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(CSMP_FUZZ)
  add_executable(fuzz_deck tests/fuzz/fuzz_deck.cpp)
  target_link_libraries(fuzz_deck PRIVATE csmp_api)
  target_link_options(fuzz_deck PRIVATE -fsanitize=fuzzer)
  add_executable(fuzz_sweep tests/fuzz/fuzz_sweep.cpp)
  target_link_libraries(fuzz_sweep PRIVATE csmp_api)
  target_link_options(fuzz_sweep PRIVATE -fsanitize=fuzzer)
endif()

# The benchmarks (bench/run runs them): built with everything, so they never stop compiling.
option(CSMP_BUILD_BENCH "Build the benchmarks in bench/" ON)
if(CSMP_BUILD_BENCH AND NOT EMSCRIPTEN)
  add_executable(csmp_bench bench/pipeline_bench.cpp)
  target_link_libraries(csmp_bench PRIVATE csmp_core)
  add_executable(csmp_run_bench bench/run_bench.cpp)
  target_link_libraries(csmp_run_bench PRIVATE csmp_api)
  # The stiff decks' problems written directly against CVODE (bench/stiff/run compares them).
  enable_language(C)
  foreach(problem robertson vdpol)
    add_executable(stiff_${problem} bench/stiff/${problem}.c)
    target_link_libraries(stiff_${problem} PRIVATE ${CSMP_SUNDIALS_LIBS} m)
  endforeach()
  if(CSMP_BUILD_TESTS)
    add_subdirectory(bench) # the benchmarks' smoke runs as CTest tests (bench_smoke*)
  endif()
endif()
