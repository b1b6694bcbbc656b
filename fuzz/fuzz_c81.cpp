// libFuzzer target: the C81 airfoil table reader (rotorsim::readC81). The reader takes a path, so each input
// is written to one scratch file per process first.
#include <cstddef>
#include <cstdint>

#include "fuzz_support.hpp"
#include "rotorsim/io/airfoil_files.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = rotorsim_fuzz::scratchFile("fuzz.c81", data, size);
  rotorsim_fuzz::expectInputError([&] { (void)rotorsim::readC81(path); });
  return 0;
}
