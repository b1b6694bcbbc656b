# libFuzzer targets for the input readers (docs/fuzzing.md). Opt-in: configure a separate build directory
# with clang, e.g.
#   CC=clang CXX=clang++ cmake -S . -B build-fuzz -DROTORSIM_FUZZ=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo
# scripts/fuzz.sh does that, builds every target and runs each.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "ROTORSIM_FUZZ needs clang (libFuzzer): configure with CXX=clang++")
endif()

set(ROTORSIM_FUZZ_FLAGS -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
  -fno-sanitize-recover=all)

# Only what the readers need: the io readers, the section forms and the airfoil tables (the whole library is
# not instrumented, which keeps the fuzz build short).
set(ROTORSIM_FUZZ_SOURCES
  ${PROJECT_SOURCE_DIR}/src/aero/airfoil_table.cpp
  ${PROJECT_SOURCE_DIR}/src/model/section_properties.cpp
  ${PROJECT_SOURCE_DIR}/src/io/airfoil_files.cpp
  ${PROJECT_SOURCE_DIR}/src/io/csv_table.cpp
  ${PROJECT_SOURCE_DIR}/src/io/yaml_tree.cpp)
file(GLOB ROTORSIM_FUZZ_READER_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/io/case_reader*.cpp)
add_library(rotorsim_fuzz_readers STATIC ${ROTORSIM_FUZZ_SOURCES} ${ROTORSIM_FUZZ_READER_SOURCES})
target_include_directories(rotorsim_fuzz_readers PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_compile_options(rotorsim_fuzz_readers PRIVATE ${ROTORSIM_FUZZ_FLAGS})
target_link_libraries(rotorsim_fuzz_readers PUBLIC Eigen3::Eigen PRIVATE yaml-cpp)

# The seed case of the --set target, embedded as bytes.
set(ROTORSIM_FUZZ_SEED ${PROJECT_SOURCE_DIR}/cases/seed_rotating_beam.yaml)
file(READ ${ROTORSIM_FUZZ_SEED} seed_hex HEX)
string(REGEX REPLACE "([0-9a-f][0-9a-f])" "0x\\1," seed_bytes "${seed_hex}")
string(REGEX REPLACE ",$" "" seed_bytes "${seed_bytes}")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/seed_case.inc "${seed_bytes}\n")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${ROTORSIM_FUZZ_SEED})

foreach(t fuzz_case_reader fuzz_set_override fuzz_c81 fuzz_csv)
  add_executable(${t} ${t}.cpp)
  target_include_directories(${t} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
  target_compile_options(${t} PRIVATE ${ROTORSIM_FUZZ_FLAGS})
  target_link_options(${t} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(${t} PRIVATE rotorsim_fuzz_readers yaml-cpp)
endforeach()
add_custom_target(fuzz DEPENDS fuzz_case_reader fuzz_set_override fuzz_c81 fuzz_csv)
