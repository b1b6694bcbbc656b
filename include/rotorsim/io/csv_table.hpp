// CsvTable: numeric CSV tables with the file positions of every cell, for messages (io; used by the case
// reader's table files and by the airfoil polars, io/airfoil_files.hpp).
#pragma once
#include <string>
#include <vector>

namespace rotorsim {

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
/// (as the key) for: a file that cannot be opened, a missing header, an empty or duplicate column name, a row
/// with the wrong number of cells, a cell that is not a finite number.
CsvTable readCsvTable(const std::string& path);

}  // namespace rotorsim
