// A scratch folder of its own for one test case, under ROTORSIM_TEST_OUTPUT_DIR/GROUP/, removed at the end.
#pragma once
#include <atomic>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#ifndef ROTORSIM_TEST_OUTPUT_DIR
#define ROTORSIM_TEST_OUTPUT_DIR "."
#endif

namespace rotorsim::test {

struct ScratchDir {
  std::filesystem::path dir;
  explicit ScratchDir(const std::string& group) {
    static std::atomic<int> counter{0};
    std::random_device rd;
    dir = std::filesystem::path(ROTORSIM_TEST_OUTPUT_DIR) / group /
          ("t" + std::to_string(rd()) + "_" + std::to_string(counter++));
    std::filesystem::create_directories(dir);
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(dir, ec);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  /// Writes `bytes` to dir/name as they are; returns the path.
  std::string write(const std::string& name, const std::string& bytes) const {
    const std::filesystem::path p = dir / name;
    std::ofstream(p, std::ios::binary) << bytes;
    return p.string();
  }
};

}  // namespace rotorsim::test
