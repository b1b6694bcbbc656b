#include "rotorsim/io/csv_writer.hpp"

#include <cmath>
#include <utility>

namespace rotorsim {

CsvWriter::CsvWriter(const std::string& path, const std::vector<std::string>& columns)
    : path_(path), columns_(columns) {
  f_ = std::fopen(path.c_str(), "w");
  if (!f_) throw std::runtime_error("cannot open " + path + " for writing");
  for (std::size_t i = 0; i < columns.size(); ++i) std::fprintf(f_, "%s%s", i ? "," : "", columns[i].c_str());
  std::fputc('\n', f_);
}

CsvWriter::~CsvWriter() {
  if (f_) std::fclose(f_);
}

CsvWriter::CsvWriter(CsvWriter&& o) noexcept
    : f_(std::exchange(o.f_, nullptr)), path_(std::move(o.path_)), columns_(std::move(o.columns_)),
      sink_(std::move(o.sink_)), to_file_(o.to_file_) {}

CsvWriter& CsvWriter::operator=(CsvWriter&& o) noexcept {
  if (this != &o) {
    if (f_) std::fclose(f_);
    f_ = std::exchange(o.f_, nullptr);
    path_ = std::move(o.path_);
    columns_ = std::move(o.columns_);
    sink_ = std::move(o.sink_);
    to_file_ = o.to_file_;
  }
  return *this;
}

void CsvWriter::row(const double* v, int ints) {
  const std::size_t n = columns_.size();
  for (std::size_t i = 0; i < n; ++i)
    if (!std::isfinite(v[i]))
      throw NonFiniteOutput("non-finite value in " + path_ + " column " + columns_[i]);
  if (sink_) sink_(*this, v, ints);
  if (!to_file_) return;
  // Columns before the integer ones (time, psi) are written first, then the integers.
  for (std::size_t i = 0; i < n; ++i) {
    if (i) std::fputc(',', f_);
    const bool is_int = static_cast<int>(i) >= 2 && static_cast<int>(i) < 2 + ints;
    if (is_int)
      std::fprintf(f_, "%lld", static_cast<long long>(std::llround(v[i])));
    else
      std::fprintf(f_, "%.12g", v[i] == 0.0 ? 0.0 : v[i]);  // no "-0"
  }
  std::fputc('\n', f_);
}

void CsvWriter::flush() {
  if (f_) std::fflush(f_);
}

}  // namespace rotorsim
