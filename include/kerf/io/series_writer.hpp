#pragma once
// The time series OUT/series.csv: one row per output interval, columns documented in
// doc/output.md. Only rank 0 touches the file. On restart the rows after the checkpoint
// step are dropped, so nothing is lost or written twice.
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace kerf {

class SeriesWriter {
 public:
  SeriesWriter() = default;
  /// `columns[0]` must be "step". If `resume_after_step` >= 0 and the file exists, rows
  /// with step > resume_after_step are dropped and writing continues after the rest
  /// (the header must match; otherwise the old file is kept as series.csv.old and a
  /// new one begins). Otherwise the file is created anew. `active` false: no-op writer.
  SeriesWriter(const std::filesystem::path& file, std::vector<std::string> columns,
               std::int64_t resume_after_step, bool active);
  /// values.size() == columns.size(); values[0] is the step (written as an integer).
  void write_row(const std::vector<double>& values);
  void flush();
  const std::vector<std::string>& columns() const { return columns_; }

 private:
  std::vector<std::string> columns_;
  std::ofstream out_;
  bool active_ = false;
};

}  // namespace kerf
