# The benchmarks as CTest tests, in a smoke mode: each benchmark of bench/ once, on a tiny
# workload, with this build's binaries, so that none can rot unnoticed. They check that it
# runs and prints its figures (and the facts the benchmark documents: Lua's final values are
# csmp's, csmp's STIFF run is the C program's CVODE run, every sweep variant gives the same
# bytes), never a time. About 12 s in all on 2 cores.
find_program(CSMP_BENCH_BASH bash)
if(CSMP_BENCH_BASH)
  # bench/run --smoke: the F/A-18 listing and Van der Pol (csmp_run_bench), Lua 5.4 and LuaJIT,
  # the front end (csmp_bench), start-up. Exit 77 (Skipped) when lua5.4 or luajit is missing.
  add_test(NAME bench_smoke
           COMMAND ${CSMP_BENCH_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/run --smoke ${CMAKE_BINARY_DIR})
  set_tests_properties(bench_smoke PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)
  # bench/stiff/run and bench/sweep/run through bench/smoke, which checks what they print.
  foreach(b stiff sweep)
    add_test(NAME bench_smoke_${b}
             COMMAND ${CSMP_BENCH_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/smoke ${b} ${CMAKE_BINARY_DIR})
    set_tests_properties(bench_smoke_${b} PROPERTIES TIMEOUT 120)
  endforeach()
endif()
