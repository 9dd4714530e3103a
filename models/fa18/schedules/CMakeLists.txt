# The F/A-18 gain schedules (the listing's FUNCTION subprograms) as native functions:
#   fa18_schedules         static library (csmp can link it and call fa18_register_schedules)
#   fa18_schedules_module  libfa18_schedules.so, loaded with `csmp run --load`
add_library(fa18_schedules STATIC fa18_schedules.cpp)
target_include_directories(fa18_schedules PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_SOURCE_DIR})
set_target_properties(fa18_schedules PROPERTIES POSITION_INDEPENDENT_CODE ON)

# (Not in the WebAssembly build: no dynamic loading there, the schedules are linked in.)
if(NOT EMSCRIPTEN)
  add_library(fa18_schedules_module MODULE fa18_module.cpp)
  target_link_libraries(fa18_schedules_module PRIVATE fa18_schedules)
  set_target_properties(fa18_schedules_module PROPERTIES OUTPUT_NAME fa18_schedules)
endif()
