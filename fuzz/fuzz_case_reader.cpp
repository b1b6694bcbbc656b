// libFuzzer target: the case reader on arbitrary text (rotorsim::readCaseText). Any input must give a case
// or an InputError with a one-line message; anything else (a crash, a sanitizer report, another exception,
// a hang, a leak) is a finding. The file name points into a folder that does not exist, so table keys
// resolve to nothing and no file is read.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_support.hpp"
#include "rotorsim/io/case_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  rotorsim_fuzz::expectInputError([&] { (void)rotorsim::readCaseText(text, "/nonexistent/fuzz.yaml"); });
  return 0;
}
