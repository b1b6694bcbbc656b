// libFuzzer target: the `--set key.path=value` parser. The seed case (cases/seed_rotating_beam.yaml,
// embedded at build time) is read with the fuzz input as its one override.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_support.hpp"
#include "rotorsim/io/case_reader.hpp"

namespace {
const char kSeedCase[] = {
#include "seed_case.inc"
    , 0};
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string spec(reinterpret_cast<const char*>(data), size);
  rotorsim_fuzz::expectInputError(
      [&] { (void)rotorsim::readCaseText(kSeedCase, "/nonexistent/seed.yaml", {spec}); });
  return 0;
}
