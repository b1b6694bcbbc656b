// CsvTable: numeric CSV tables with the file positions of every cell, for messages (io; used by the case
// reader's table files and by the airfoil polars, io/airfoil_files.hpp).
#pragma once
#include <cstddef>
#include <string>
#include <vector>

namespace rotorsim {

// Limits of a table file (docs/case-format.md "Input limits"): far beyond a real airfoil or airload table.
inline constexpr std::size_t kMaxTableBytes = 64u << 20;
inline constexpr std::size_t kMaxTableRows = 1000000;
inline constexpr std::size_t kMaxTableColumns = 64;

/// A numeric CSV table: '#' starts a comment (to the end of the line), blank lines are skipped, the first
/// other line is the header (column names, optionally in double quotes), every later line is a row of numbers
/// with exactly one cell per column.
struct CsvTable {
  std::string file;                         // the path it was read from
  int header_line = 0;                      // 1-based line of the header
  std::vector<std::string> columns;         // column names, in file order
  std::vector<int> column_cols;             // 1-based character column of each header cell
  std::vector<std::vector<double>> rows;    // rows[i][j]: row i, column j
  std::vector<int> row_lines;               // 1-based line of each row
  std::vector<std::vector<int>> cell_cols;  // 1-based character column of each cell

  /// Index of the column named `name`, or -1.
  int column(const std::string& name) const;
};

/// Reads a CSV table. Throws InputError naming the file, the line, the character column and the table column
/// (as the key) for: a file that cannot be opened, one over kMaxTableBytes, binary content, a missing header,
/// an empty or duplicate column name, a row with the wrong number of cells, a cell that is not a finite
/// number. More than kMaxTableColumns columns or kMaxTableRows rows is an error too. Text is normalised first
/// (BOM, CR and CRLF line ends).
CsvTable readCsvTable(const std::string& path);

/// The text of a table file (`what` names it in messages: "table file", "C81 file"), read with the limits
/// above: at most kMaxTableBytes, normalised (normaliseText), without binary bytes (findBinaryByte). Throws
/// InputError with the line and column of a binary byte.
std::string readTableText(const std::string& path, const std::string& what);

}  // namespace rotorsim
