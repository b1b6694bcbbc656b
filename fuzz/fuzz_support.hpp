// Shared by the fuzz targets: what counts as a correct answer to hostile input, and a scratch file for the
// readers that take a path.
#pragma once
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "rotorsim/core/errors.hpp"

namespace rotorsim_fuzz {

/// Runs f: returning, or throwing an InputError whose message is one line with a non-empty message, is
/// correct; any other exception or a broken message aborts, so libFuzzer records the input.
template <class F>
void expectInputError(F&& f) {
  try {
    f();
  } catch (const rotorsim::InputError& e) {
    const std::string w = e.what();
    for (const char c : w)
      if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
        std::fprintf(stderr, "control byte in an InputError message\n");
        std::abort();
      }
    if (e.message().empty()) {
      std::fprintf(stderr, "empty InputError message: %s\n", w.c_str());
      std::abort();
    }
    if (e.file() != "--set" && e.line() < 1) {
      std::fprintf(stderr, "InputError without LINE:COL: %s\n", w.c_str());
      std::abort();
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "unexpected exception (not an InputError): %s\n", e.what());
    std::abort();
  }
}

/// `data` written to a file of this process in the temporary directory (overwritten by every input).
inline std::string scratchFile(const char* name, const std::uint8_t* data, std::size_t size) {
  static const std::string path =
      (std::filesystem::temp_directory_path() / ("rotorsim-fuzz-" + std::to_string(getpid()) + "-" + name))
          .string();
  std::ofstream(path, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

}  // namespace rotorsim_fuzz
