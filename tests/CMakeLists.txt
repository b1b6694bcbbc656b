# Tests, registered with ctest under labels (ARCHITECTURE.md):
#   unit          tests/unit/*.cpp          -> test_unit           (+ install.consumer, see below)
#   verification  tests/verification/*.cpp  -> test_verification
#   regression    tests/regression/*.cpp    -> test_regression     (and tests/regression/CMakeLists.txt, if any)
#   smoke         every cases/*.yaml runs:     smoke.<name>
# Run one label with `ctest --test-dir build -L unit`. Each Catch2 TEST_CASE becomes its own ctest test named
# "<label>.<test case name>" (Catch2 v2 cannot map tags to labels, hence one executable per label).
# Shared helpers: tests/support/ is on every test's include path ("NAME.hpp"); its *.cpp, if any, make the
# static library rotorsim_test_support, linked into every test executable.
# Test sources can use, as string literals:
#   ROTORSIM_SOURCE_DIR      the project's source directory (cases/, tests/data/, ...)
#   ROTORSIM_BINARY          the rotorsim executable
#   ROTORSIM_TEST_OUTPUT_DIR a scratch directory in the build tree for files a test writes
find_package(Catch2 2.13 REQUIRED)
include(Catch)

set(ROTORSIM_TEST_TIMEOUT 600 CACHE STRING "Timeout (s) of each ctest test")
set(ROTORSIM_TEST_OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR}/test_out)
file(MAKE_DIRECTORY ${ROTORSIM_TEST_OUTPUT_DIR})

file(GLOB ROTORSIM_TEST_SUPPORT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
if(ROTORSIM_TEST_SUPPORT_SOURCES)
  add_library(rotorsim_test_support STATIC ${ROTORSIM_TEST_SUPPORT_SOURCES})
  target_link_libraries(rotorsim_test_support PUBLIC rotorsim_lib Catch2::Catch2)
  target_include_directories(rotorsim_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/support)
endif()

function(rotorsim_add_test_label label)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${label}/*.cpp)
  if(NOT sources)
    return()
  endif()
  set(target test_${label})
  add_executable(${target} ${sources})
  target_link_libraries(${target} PRIVATE rotorsim_lib Catch2::Catch2WithMain)
  if(TARGET rotorsim_test_support)
    target_link_libraries(${target} PRIVATE rotorsim_test_support)
  endif()
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/support)
  target_compile_definitions(${target} PRIVATE
    ROTORSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    ROTORSIM_BINARY="$<TARGET_FILE:rotorsim>"
    ROTORSIM_TEST_OUTPUT_DIR="${ROTORSIM_TEST_OUTPUT_DIR}")
  add_dependencies(${target} rotorsim)  # tests may run the executable
  catch_discover_tests(${target}
    TEST_PREFIX "${label}."
    WORKING_DIRECTORY ${ROTORSIM_TEST_OUTPUT_DIR}
    PROPERTIES LABELS ${label} TIMEOUT ${ROTORSIM_TEST_TIMEOUT})
endfunction()

foreach(label IN ITEMS unit verification regression)
  rotorsim_add_test_label(${label})
endforeach()
# tests/unit/test_resolved_case_writer.cpp parses run.yaml's echo back with yaml-cpp
if(TARGET test_unit)
  target_link_libraries(test_unit PRIVATE yaml-cpp)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/regression/CMakeLists.txt)
  add_subdirectory(regression)  # e.g. cases/ outputs against stored reference CSVs (label regression)
endif()

# ---- smoke: every case in cases/ runs -------------------------------------------------------------------
file(GLOB ROTORSIM_CASES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/cases/*.yaml)
foreach(case IN LISTS ROTORSIM_CASES)
  get_filename_component(name ${case} NAME_WLE)
  add_test(NAME smoke.${name}
    COMMAND $<TARGET_FILE:rotorsim> run ${case} -o ${PROJECT_BINARY_DIR}/smoke_out/${name}
    WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
  set_tests_properties(smoke.${name} PROPERTIES LABELS smoke TIMEOUT ${ROTORSIM_TEST_TIMEOUT})
endforeach()

# ---- unit: the installed package works from another project ---------------------------------------------
# cmake --install into a staging prefix in the build tree, then configure, build and run tests/install_consumer
# against it with find_package(rotorsim). One translation unit; takes a few seconds.
set(consumer_flags "")
if(ROTORSIM_SANITIZE)
  list(JOIN ROTORSIM_SANITIZE_FLAGS " " consumer_flags)  # the staged library is instrumented
endif()
add_test(NAME install.consumer
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DCONFIG=$<CONFIG>
    -DSTAGE_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_stage
    -DCONSUMER_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/install_consumer
    -DCONSUMER_BINARY_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_consumer
    -DGENERATOR=${CMAKE_GENERATOR}
    -DMAKE_PROGRAM=${CMAKE_MAKE_PROGRAM}
    -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
    -DCXX_FLAGS=${consumer_flags}
    -DEXPECTED_VERSION=${PROJECT_VERSION}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/install_consumer/run_install_test.cmake)
set_tests_properties(install.consumer PROPERTIES LABELS unit TIMEOUT ${ROTORSIM_TEST_TIMEOUT})

# python: one ctest test per tests/python/test_*.py (pytest), with the build tree's package, the rotorsim
# executable (ROTORSIM_EXE) and the source tree (ROTORSIM_SOURCE_DIR). Registered when the package is built.
if(TARGET _rotorsim)
  file(GLOB ROTORSIM_PYTESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py)
  foreach(t IN LISTS ROTORSIM_PYTESTS)
    get_filename_component(stem ${t} NAME_WE)
    string(REGEX REPLACE "^test_" "" name ${stem})
    add_test(NAME python.${name}
      COMMAND ${ROTORSIM_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${t}
      WORKING_DIRECTORY ${ROTORSIM_TEST_OUTPUT_DIR})
    set_tests_properties(python.${name} PROPERTIES LABELS python TIMEOUT ${ROTORSIM_TEST_TIMEOUT}
      ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;ROTORSIM_EXE=$<TARGET_FILE:rotorsim>;ROTORSIM_SOURCE_DIR=${PROJECT_SOURCE_DIR};ROTORSIM_TEST_OUTPUT_DIR=${ROTORSIM_TEST_OUTPUT_DIR};MPLBACKEND=Agg;PYTHONDONTWRITEBYTECODE=1")
  endforeach()
  # docs/tutorial.md's script, whole, into the build tree (its figures too: docs/figures is not touched)
  add_test(NAME python.tutorial
    COMMAND ${ROTORSIM_PYTHON_EXECUTABLE} ${PROJECT_SOURCE_DIR}/docs/tutorial/seed_rotor_tutorial.py
            ${ROTORSIM_TEST_OUTPUT_DIR}/tutorial ${ROTORSIM_TEST_OUTPUT_DIR}/tutorial/figures
    WORKING_DIRECTORY ${ROTORSIM_TEST_OUTPUT_DIR})
  set_tests_properties(python.tutorial PROPERTIES LABELS python TIMEOUT ${ROTORSIM_TEST_TIMEOUT}
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;MPLBACKEND=Agg;PYTHONDONTWRITEBYTECODE=1")
endif()
