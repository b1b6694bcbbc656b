// The output folder of CASE_FORMAT.md, written from an AnalysisResult and nothing else: one CSV file per
// channel table (TABLE.csv, one header row, %.12g numbers, integer key columns without a fraction, no "-0"),
// modes.csv / fan_plot.csv from the modal records, harmonics.csv, airfoil_used.csv, and run.yaml (status,
// failure, statistics, periodic and trim summaries, conventions, the resolved input in SI).
// OutputFolder streams: sync() appends the rows added since the last call (an observer calls it during a
// march, so a run that dies leaves every completed row on disk), finish() writes the rest and run.yaml.
// Every write is checked: a failed write (a full disk) raises std::runtime_error naming the file.
#pragma once
#include <cstdio>
#include <map>
#include <memory>
#include <ostream>
#include <string>

#include "rotorsim/io/case_spec.hpp"
#include "rotorsim/simulation/analysis_result.hpp"

namespace rotorsim {

/// One channel table as a CSV file, written row by row as the table grows.
class TableFile {
public:
  TableFile(const std::string& path, const ChannelTable& table);
  ~TableFile();
  TableFile(const TableFile&) = delete;
  TableFile& operator=(const TableFile&) = delete;
  /// Append the table's rows not written yet; flush.
  void sync(const ChannelTable& table);
  void close();
  const std::string& path() const { return path_; }

private:
  void check();
  std::FILE* f_ = nullptr;
  std::string path_;
  std::size_t written_ = 0;
};

class OutputFolder {
public:
  /// Creates the folder (and its parents).
  explicit OutputFolder(std::string dir);
  const std::string& dir() const { return dir_; }
  /// Append every table's new rows (creating the files of new tables).
  void sync(const AnalysisResult& result);
  /// The remaining rows, the modal, harmonic and airfoil files, then run.yaml.
  void finish(const CaseSpec& spec, const AnalysisResult& result);

private:
  std::string dir_;
  std::map<std::string, std::unique_ptr<TableFile>> files_;
};

/// run.yaml of a result (CASE_FORMAT.md).
void writeRunYaml(std::ostream& y, const CaseSpec& spec, const AnalysisResult& result);
/// harmonics.csv: quantity, blade, n, cos, sin, amplitude, phase_deg.
void writeHarmonicsCsv(const std::string& path, const AnalysisResult& result);
/// floquet.csv (docs/case-format.md): one row per Floquet mode of the periodic state.
void writeFloquetCsv(const std::string& path, const AnalysisResult& result);
/// modes.csv (nominal spin rate) and fan_plot.csv (each spin rate of the sweep), if there are modes.
void writeModesCsv(const std::string& dir, const AnalysisResult& result, double nominal_omega_rad_s,
                   bool fan_plot);

}  // namespace rotorsim
