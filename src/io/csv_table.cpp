#include "rotorsim/io/csv_table.hpp"

#include <fstream>
#include <string_view>

#include "rotorsim/core/errors.hpp"
#include "rotorsim/core/text.hpp"

namespace rotorsim {

int CsvTable::column(const std::string& name) const {
  for (std::size_t j = 0; j < columns.size(); ++j)
    if (columns[j] == name) return static_cast<int>(j);
  return -1;
}

std::string readTableText(const std::string& path, const std::string& what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, 0, "", "cannot open the " + what, "an existing, readable text file");
  // At most one chunk past the limit is read: a huge file is refused, never loaded.
  std::string text;
  readAtMost(in, text, kMaxTableBytes);
  if (text.size() > kMaxTableBytes)
    throw InputError(
        path, 1, 1, "",
        "the " + what + " is larger than the limit of " + std::to_string(kMaxTableBytes) + " bytes",
        "a table file of at most 64 MiB");
  text = normaliseText(text);
  if (const auto b = findBinaryByte(text))
    throw InputError(path, b->line, b->column, "", binaryByteMessage(*b) + " (is it the right file?)",
                     "a plain-text " + what);
  return text;
}

CsvTable readCsvTable(const std::string& path) {
  const std::string text = readTableText(path, "table file");
  CsvTable tab;
  tab.file = path;
  int lineno = 0;
  std::size_t pos = 0;
  while (pos < text.size()) {
    const std::size_t nl = text.find('\n', pos);
    const std::string raw = text.substr(pos, nl == std::string::npos ? std::string::npos : nl - pos);
    pos = nl == std::string::npos ? text.size() : nl + 1;
    ++lineno;
    const std::size_t hash = raw.find('#');
    const std::string line = hash == std::string::npos ? raw : raw.substr(0, hash);
    if (trim(line).empty()) continue;
    // Split on commas, remembering where each cell starts (1-based, after leading blanks).
    std::vector<std::string> cells;
    std::vector<int> cols;
    std::size_t start = 0;
    while (true) {
      const std::size_t comma = line.find(',', start);
      const std::string piece =
          line.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
      std::size_t lead = 0;
      while (lead < piece.size() && (piece[lead] == ' ' || piece[lead] == '\t')) ++lead;
      cells.push_back(trim(piece));
      cols.push_back(static_cast<int>(start + lead) + 1);
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
    if (tab.columns.empty()) {
      tab.header_line = lineno;
      if (cells.size() > kMaxTableColumns)
        throw InputError(path, lineno, 1, "",
                         "the header has " + std::to_string(cells.size()) + " columns, over the limit of " +
                             std::to_string(kMaxTableColumns),
                         "at most " + std::to_string(kMaxTableColumns) + " columns");
      for (std::size_t j = 0; j < cells.size(); ++j) {
        std::string name = cells[j];
        if (name.size() >= 2 && name.front() == '"' && name.back() == '"')
          name = trim(name.substr(1, name.size() - 2));
        if (name.empty())
          throw InputError(path, lineno, cols[j], "",
                           "empty column name in the header (column " + std::to_string(j + 1) + ")",
                           "a header row of column names, e.g. r_m, fz_N_m");
        if (tab.column(name) >= 0)
          throw InputError(path, lineno, cols[j], name, "duplicate column " + quoteText(name),
                           "each column once");
        tab.columns.push_back(name);
        tab.column_cols.push_back(cols[j]);
      }
      continue;
    }
    if (cells.size() != tab.columns.size())
      throw InputError(path, lineno, 1, "",
                       "row has " + std::to_string(cells.size()) + " cells but the header (line " +
                           std::to_string(tab.header_line) + ") has " + std::to_string(tab.columns.size()) +
                           " columns",
                       std::to_string(tab.columns.size()) + " comma-separated numbers per row");
    if (tab.rows.size() == kMaxTableRows)
      throw InputError(path, lineno, 1, "",
                       "more than " + std::to_string(kMaxTableRows) + " rows, the limit of a table file",
                       "at most " + std::to_string(kMaxTableRows) + " rows");
    std::vector<double> row(cells.size());
    for (std::size_t j = 0; j < cells.size(); ++j) {
      const auto v = parseDouble(cells[j]);
      if (!v)
        throw InputError(path, lineno, cols[j], tab.columns[j],
                         cells[j].empty() ? "empty cell" : "not a number: " + quoteText(cells[j]),
                         "a finite number");
      row[j] = *v;
    }
    tab.rows.push_back(std::move(row));
    tab.row_lines.push_back(lineno);
    tab.cell_cols.push_back(std::move(cols));
  }
  if (tab.columns.empty())
    throw InputError(path, 1, 1, "",
                     text.empty() ? "the table file is empty"
                                  : "the table file has no header row (only blank or comment lines)",
                     "a header row of column names");
  return tab;
}

}  // namespace rotorsim
