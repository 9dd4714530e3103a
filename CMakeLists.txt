cmake_minimum_required(VERSION 3.25)
project(csmp VERSION 0.1.0 LANGUAGES CXX)

# csmp: an interpreter for IBM's CSMP continuous-system simulation language.
# Pipeline stages live in interpreter/<stage>/, the block library in stdlib/.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(CSMP_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(CSMP_BUILD_TESTS "Build the test suite" ON)

find_package(Boost 1.74 REQUIRED)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PkgConfig REQUIRED)
# Debian's libmatio-dev: the tests read csmp's --mat files back with it (csmp writes MAT v5
# itself, so the program does not load matio and HDF5 at start-up).
pkg_check_modules(MATIO REQUIRED IMPORTED_TARGET matio)

# SUNDIALS CVODE (METHOD STIFF, CVADAMS): Debian 12's libsundials-dev 6.4 names its targets
# SUNDIALS::cvode_shared, ...; SUNDIALS 7 names them SUNDIALS::cvode, ...
find_package(SUNDIALS 6.4 REQUIRED CONFIG)
set(CSMP_SUNDIALS_LIBS)
foreach(part cvode nvecserial sunmatrixdense sunlinsoldense sunnonlinsolfixedpoint)
  if(TARGET SUNDIALS::${part})
    list(APPEND CSMP_SUNDIALS_LIBS SUNDIALS::${part})
  elseif(TARGET SUNDIALS::${part}_shared)
    list(APPEND CSMP_SUNDIALS_LIBS SUNDIALS::${part}_shared)
  else()
    message(FATAL_ERROR "SUNDIALS has no ${part} library (tools/setup installs libsundials-dev)")
  endif()
endforeach()

# The fuzz target (tests/fuzz, tools/fuzz): clang's libFuzzer over the whole pipeline, with
# ASan and UBSan; every other target is instrumented for coverage.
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
  stdlib/*.cpp)

add_library(csmp_core STATIC ${CSMP_CORE_SOURCES})
target_include_directories(csmp_core PUBLIC interpreter ${CMAKE_SOURCE_DIR})
target_link_libraries(csmp_core PUBLIC Boost::boost fmt::fmt ${CSMP_SUNDIALS_LIBS}
                                        ${CMAKE_DL_LIBS})

target_compile_definitions(csmp_core PUBLIC CSMP_VERSION="${PROJECT_VERSION}")

# The F/A-18 model's native gain schedules (models/fa18/schedules), bundled into csmp.
add_subdirectory(models/fa18/schedules)

add_executable(csmp interpreter/cli/main.cpp interpreter/cli/bundled_modules.cpp)
target_link_libraries(csmp PRIVATE csmp_core fa18_schedules CLI11::CLI11)


if(CSMP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(CSMP_FUZZ)
  add_executable(fuzz_deck tests/fuzz/fuzz_deck.cpp interpreter/cli/bundled_modules.cpp)
  target_link_libraries(fuzz_deck PRIVATE csmp_core fa18_schedules)
  target_link_options(fuzz_deck PRIVATE -fsanitize=fuzzer)
endif()

option(CSMP_BUILD_BENCH "Build the benchmarks in bench/" OFF)
if(CSMP_BUILD_BENCH)
  add_executable(csmp_bench bench/pipeline_bench.cpp)
  target_link_libraries(csmp_bench PRIVATE csmp_core)
  # The stiff decks' problems written directly against CVODE (bench/stiff/run compares them).
  enable_language(C)
  foreach(problem robertson vdpol)
    add_executable(stiff_${problem} bench/stiff/${problem}.c)
    target_link_libraries(stiff_${problem} PRIVATE ${CSMP_SUNDIALS_LIBS} m)
  endforeach()
endif()
