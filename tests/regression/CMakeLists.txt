# Regression data (label regression, Release only in CI): every cases/*.yaml's outputs against the stored
# outputs of the 0.1 release in tests/data/reference/<case>/, with the tolerances of
# tests/data/reference/tolerances.yaml (tests/data/reference/README.md). Regenerate on purpose with
# bash scripts/update_reference_outputs.sh build/rotorsim, and review the diff.
#
# Each case runs once: its smoke test (smoke.<case>, tests/CMakeLists.txt) writes smoke_out/<case>/, then
# regression.<case> compares that folder. ctest fixtures order them:
#   regression.<case>.clean  (removes smoke_out/<case>/, so a file the run no longer writes cannot pass
#                             stale; FIXTURES_SETUP regression_clean.<case>)
#   smoke.<case>             (FIXTURES_REQUIRED regression_clean.<case>, FIXTURES_SETUP smoke_out.<case>)
#   regression.<case>        (FIXTURES_REQUIRED smoke_out.<case>)
# so `ctest -L regression` also runs the smoke tests it needs. The smoke tests are defined in the parent
# directory after this file is processed, and set_tests_properties only reaches tests of its own directory
# (CMake 3.25): their fixture properties are set by a call deferred to the end of the parent directory.
#
# compare/ is a subfolder so that tests/CMakeLists.txt's glob of tests/regression/*.cpp (the Catch2
# executable test_regression) does not pick the comparator up; it has its own main() and needs only yaml-cpp.

add_executable(rotorsim_compare_outputs compare/compare_outputs.cpp)
target_link_libraries(rotorsim_compare_outputs PRIVATE yaml-cpp)

set(reference_dir ${PROJECT_SOURCE_DIR}/tests/data/reference)
set(tolerances ${reference_dir}/tolerances.yaml)

file(GLOB regression_cases CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/cases/*.yaml)
foreach(case IN LISTS regression_cases)
  get_filename_component(name ${case} NAME_WLE)
  set(out ${PROJECT_BINARY_DIR}/smoke_out/${name})
  add_test(NAME regression.${name}.clean COMMAND ${CMAKE_COMMAND} -E rm -rf ${out})
  set_tests_properties(regression.${name}.clean PROPERTIES
    LABELS regression FIXTURES_SETUP regression_clean.${name})
  # a case without a reference folder fails here (regenerate the reference data)
  add_test(NAME regression.${name}
    COMMAND rotorsim_compare_outputs --tolerances ${tolerances} --case ${name} ${reference_dir}/${name} ${out})
  set_tests_properties(regression.${name} PROPERTIES
    LABELS regression FIXTURES_REQUIRED smoke_out.${name} TIMEOUT ${ROTORSIM_TEST_TIMEOUT})
  # (EVAL: a deferred call's arguments are expanded when it runs, so ${name} is substituted now)
  cmake_language(EVAL CODE "
    cmake_language(DEFER DIRECTORY [[${CMAKE_CURRENT_SOURCE_DIR}/..]] CALL set_tests_properties [[smoke.${name}]]
      PROPERTIES FIXTURES_SETUP [[smoke_out.${name}]] FIXTURES_REQUIRED [[regression_clean.${name}]])")
endforeach()

# The net can fail: the comparator passes a reference folder against itself, and
# check_comparator.sh perturbs copies of it (a value beyond and within its tolerance, a missing column, row,
# file, a changed text, extra columns and files) and checks each verdict and report.
set(self_case seed_rotor_hover_trim)
add_test(NAME regression.compare.reference_against_itself
  COMMAND rotorsim_compare_outputs --tolerances ${tolerances} ${reference_dir}/${self_case}
          ${reference_dir}/${self_case})
add_test(NAME regression.compare.detects_changes
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/compare/check_comparator.sh $<TARGET_FILE:rotorsim_compare_outputs>
          ${tolerances} ${reference_dir}/${self_case} ${CMAKE_CURRENT_BINARY_DIR}/check_comparator)
set_tests_properties(regression.compare.reference_against_itself regression.compare.detects_changes
  PROPERTIES LABELS regression TIMEOUT ${ROTORSIM_TEST_TIMEOUT})
