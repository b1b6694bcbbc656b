// CSV output with one header row; every value is checked finite before it is written, so no NaN or
// infinity ever reaches a file silently (a non-finite value raises NonFiniteOutput instead).
#pragma once
#include <cstdio>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace rotorsim {

struct NonFiniteOutput : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class CsvWriter {
public:
  CsvWriter() = default;
  CsvWriter(const std::string& path, const std::vector<std::string>& columns);
  ~CsvWriter();
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;
  CsvWriter(CsvWriter&& o) noexcept;
  CsvWriter& operator=(CsvWriter&& o) noexcept;

  /// Write one row. Columns 2 .. 2+ints−1 (after time_s, psi_deg: blade, element) are integers.
  void row(const double* values, int ints = 0);
  void flush();
  const std::string& path() const { return path_; }
  const std::vector<std::string>& columns() const { return columns_; }

  /// Every row is also handed to `sink` (e.g. the harmonic analysis of a periodic revolution); with file
  /// output off, rows reach only the sink.
  using RowSink = std::function<void(const CsvWriter&, const double* values, int ints)>;
  void setSink(RowSink sink) { sink_ = std::move(sink); }
  void setFileOutput(bool on) { to_file_ = on; }

private:
  std::FILE* f_ = nullptr;
  std::string path_;
  std::vector<std::string> columns_;
  RowSink sink_;
  bool to_file_ = true;
};

}  // namespace rotorsim
