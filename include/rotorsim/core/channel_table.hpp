// ChannelTable: results in memory, as named channels with units. One table per output kind (the stem of
// its CSV file in CASE_FORMAT.md: "tip", "root_loads", "pitch_link" …); its columns are the channels, each
// name carrying its unit as CONVENTIONS.md asks ("time_s", "u3_m", "force_N"); rows in time order.
// Key columns that count (blade, element, mode …) are stored as doubles and marked as integers, so that a
// writer prints them without a fraction. Every value is checked finite when it is added: no NaN or infinity
// ever reaches a result silently (NonFiniteOutput instead).
#pragma once
#include <algorithm>
#include <cmath>
#include <deque>
#include <initializer_list>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace rotorsim {

struct NonFiniteOutput : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class ChannelTable {
public:
  ChannelTable() = default;
  /// Columns first_int … first_int + ints − 1 hold integers (CASE_FORMAT.md: blade, element after time_s,
  /// psi_deg, so first_int = 2 by default).
  ChannelTable(std::string name, std::vector<std::string> columns, int ints = 0, int first_int = 2)
      : name_(std::move(name)), columns_(std::move(columns)), ints_(ints), first_int_(first_int) {}

  const std::string& name() const { return name_; }
  const std::vector<std::string>& columns() const { return columns_; }
  std::size_t columnCount() const { return columns_.size(); }
  std::size_t rows() const { return columns_.empty() ? 0 : values_.size() / columns_.size(); }
  bool empty() const { return values_.empty(); }
  bool isInteger(std::size_t col) const {
    const int c = static_cast<int>(col);
    return c >= first_int_ && c < first_int_ + ints_;
  }

  /// Index of a column; throws std::out_of_range naming the table if there is none.
  std::size_t column(std::string_view name) const {
    const auto it = std::find(columns_.begin(), columns_.end(), name);
    if (it == columns_.end())
      throw std::out_of_range("channel table " + name_ + " has no column " + std::string(name));
    return static_cast<std::size_t>(it - columns_.begin());
  }
  bool hasColumn(std::string_view name) const {
    return std::find(columns_.begin(), columns_.end(), name) != columns_.end();
  }
  double operator()(std::size_t row, std::size_t col) const { return values_[row * columns_.size() + col]; }
  double at(std::size_t row, std::string_view col) const { return (*this)(row, column(col)); }
  std::span<const double> row(std::size_t i) const {
    return {values_.data() + i * columns_.size(), columns_.size()};
  }
  /// Every value of one column, in row order.
  std::vector<double> channel(std::string_view col) const {
    const std::size_t c = column(col), n = rows();
    std::vector<double> v(n);
    for (std::size_t i = 0; i < n; ++i) v[i] = (*this)(i, c);
    return v;
  }
  /// Rows whose integer column `key` equals `value` (e.g. blade 1), as a table of the same columns.
  ChannelTable where(std::string_view key, double value) const {
    ChannelTable t(name_, columns_, ints_, first_int_);
    t.digits_ = digits_;
    const std::size_t c = column(key);
    for (std::size_t i = 0; i < rows(); ++i)
      if ((*this)(i, c) == value) t.values_.insert(t.values_.end(), row(i).begin(), row(i).end());
    return t;
  }

  /// Append one row of columnCount() values; throws NonFiniteOutput before adding a non-finite one.
  void append(const double* v) {
    const std::size_t n = columns_.size();
    for (std::size_t i = 0; i < n; ++i)
      if (!std::isfinite(v[i]))
        throw NonFiniteOutput("non-finite value in " + name_ + " column " + columns_[i]);
    values_.insert(values_.end(), v, v + n);
  }
  void append(std::initializer_list<double> v) {
    if (v.size() != columns_.size()) throw std::logic_error("row size mismatch in " + name_);
    append(v.begin());
  }
  void clear() { values_.clear(); }
  /// Release the rows held so far (a consumer has taken them, e.g. written them to a file); rowsDropped()
  /// counts them, so row numbers stay global: row i of the table is row rowsDropped() + i of the channel.
  void dropRows() {
    dropped_ += rows();
    values_.clear();
  }
  std::size_t rowsDropped() const { return dropped_; }
  /// Significant digits a writer prints (12 unless a table's values carry fewer, e.g. normalised shapes).
  int digits() const { return digits_; }
  void setDigits(int d) { digits_ = d; }
  const std::vector<double>& data() const { return values_; }

private:
  std::string name_;
  std::vector<std::string> columns_;
  int ints_ = 0, first_int_ = 2, digits_ = 12;
  std::size_t dropped_ = 0;
  std::vector<double> values_;
};

/// A result's tables, in the order they were created; found by name.
class ChannelSet {
public:
  ChannelTable& add(ChannelTable t) {
    tables_.push_back(std::move(t));
    return tables_.back();
  }
  const ChannelTable* find(std::string_view name) const {
    for (const auto& t : tables_)
      if (t.name() == name) return &t;
    return nullptr;
  }
  ChannelTable* find(std::string_view name) {
    for (auto& t : tables_)
      if (t.name() == name) return &t;
    return nullptr;
  }
  /// The table of that name; throws std::out_of_range if the analysis made none.
  const ChannelTable& operator[](std::string_view name) const {
    if (const ChannelTable* t = find(name)) return *t;
    throw std::out_of_range("no channel table " + std::string(name) + " in this result");
  }
  const std::deque<ChannelTable>& tables() const { return tables_; }
  std::deque<ChannelTable>& tables() { return tables_; }
  std::size_t size() const { return tables_.size(); }

private:
  std::deque<ChannelTable> tables_;  // references stay valid as tables are added; few: linear lookup
};

}  // namespace rotorsim
