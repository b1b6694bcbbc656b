# Benchmarks: each bench/NAME.cpp -> executable rotorsim_NAME (bench_beam.cpp -> rotorsim_bench_beam), each with
# its own main() and timing. Never registered with ctest. Run all with
#   cmake --build build --target bench
# ROTORSIM_SOURCE_DIR names the source directory (cases/, data), as in the tests. Benchmark a Release build.
file(GLOB ROTORSIM_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
set(bench_targets "")
set(bench_commands "")
foreach(src IN LISTS ROTORSIM_BENCH_SOURCES)
  get_filename_component(stem ${src} NAME_WE)
  set(target rotorsim_${stem})
  add_executable(${target} ${src})
  target_link_libraries(${target} PRIVATE rotorsim_lib)
  target_compile_definitions(${target} PRIVATE ROTORSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  list(APPEND bench_targets ${target})
  list(APPEND bench_commands COMMAND $<TARGET_FILE:${target}>)
endforeach()
if(bench_targets)
  add_custom_target(bench ${bench_commands} DEPENDS ${bench_targets} WORKING_DIRECTORY ${PROJECT_BINARY_DIR}
    USES_TERMINAL COMMENT "Running the benchmarks")
else()
  add_custom_target(bench COMMAND ${CMAKE_COMMAND} -E echo "bench/ has no *.cpp: nothing to run")
endif()

# bench_sweep.py (issue 14): a sweep's throughput against the cases run one after the other. Its own target:
#   cmake --build build --target bench_sweep
if(TARGET _rotorsim)
  add_custom_target(bench_sweep
    COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${PROJECT_BINARY_DIR}/python ROTORSIM_EXE=$<TARGET_FILE:rotorsim>
            ${ROTORSIM_PYTHON_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/bench_sweep.py
    DEPENDS rotorsim _rotorsim WORKING_DIRECTORY ${PROJECT_BINARY_DIR} USES_TERMINAL
    COMMENT "Sweep throughput (bench/bench_sweep.py)")
endif()

# bench_wake.py (issue 15): a prescribed-wake revolution against a Peters-He one. Its own target:
#   cmake --build build --target bench_wake
add_custom_target(bench_wake
  COMMAND ${CMAKE_COMMAND} -E env ROTORSIM_EXE=$<TARGET_FILE:rotorsim> ROTORSIM_SOURCE_DIR=${PROJECT_SOURCE_DIR}
          python3 ${CMAKE_CURRENT_SOURCE_DIR}/bench_wake.py
  DEPENDS rotorsim WORKING_DIRECTORY ${PROJECT_BINARY_DIR} USES_TERMINAL
  COMMENT "Vortex-wake cost (bench/bench_wake.py)")

# bench_wake_trim.py (issue 15): the free-wake seed hover trim against its 60 s limit and the prescribed-wake
# trim, in the same run. Its own target: cmake --build build --target bench_wake_trim
add_custom_target(bench_wake_trim
  COMMAND ${CMAKE_COMMAND} -E env ROTORSIM_EXE=$<TARGET_FILE:rotorsim> ROTORSIM_SOURCE_DIR=${PROJECT_SOURCE_DIR}
          python3 ${CMAKE_CURRENT_SOURCE_DIR}/bench_wake_trim.py
  DEPENDS rotorsim WORKING_DIRECTORY ${PROJECT_BINARY_DIR} USES_TERMINAL
  COMMENT "Vortex-wake hover trims (bench/bench_wake_trim.py)")
