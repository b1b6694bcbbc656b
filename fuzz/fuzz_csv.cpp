// libFuzzer target: the CSV table readers, the plain table (rotorsim::readCsvTable) and the airfoil polar
// built on it (rotorsim::readCsvPolar), on the same scratch file.
#include <cstddef>
#include <cstdint>

#include "fuzz_support.hpp"
#include "rotorsim/io/airfoil_files.hpp"
#include "rotorsim/io/csv_table.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = rotorsim_fuzz::scratchFile("fuzz.csv", data, size);
  rotorsim_fuzz::expectInputError([&] { (void)rotorsim::readCsvTable(path); });
  rotorsim_fuzz::expectInputError([&] { (void)rotorsim::readCsvPolar(path); });
  return 0;
}
