#include "kerf/io/series_writer.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <system_error>

#include "kerf/core/error.hpp"
#include "kerf/core/log.hpp"

namespace kerf {
namespace {

namespace fs = std::filesystem;

std::string header_line(const std::vector<std::string>& columns) {
  std::string line;
  for (const auto& c : columns) {
    if (!line.empty()) line += ',';
    line += c;
  }
  return line;
}

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  // A file that does not end in a newline was cut mid-row (the run died between buffer
  // flushes): that last row is incomplete.
  if (!text.empty() && text.back() != '\n') lines.pop_back();
  return lines;
}

/// Keep a row if it is whole and its step is at most `last_step`.
bool keep_row(const std::string& row, std::size_t n_columns, std::int64_t last_step) {
  if (static_cast<std::size_t>(std::count(row.begin(), row.end(), ',')) + 1 != n_columns) return false;
  std::int64_t step = 0;
  const auto [end, ec] = std::from_chars(row.data(), row.data() + row.size(), step);
  const bool whole_step = end == row.data() + row.size() || *end == ',';
  return ec == std::errc{} && whole_step && step <= last_step;
}

std::string read_file(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error("cannot read " + file.string());
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// The rows of an existing series to carry over on restart, or nothing if its columns
/// differ (then it is moved aside to <file>.old so no data is lost).
std::vector<std::string> rows_to_keep(const fs::path& file, const std::string& header, std::size_t n_columns,
                                      std::int64_t last_step) {
  std::vector<std::string> lines = split_lines(read_file(file));
  if (lines.empty() || lines.front() != header) {
    fs::path old = file;
    old += ".old";
    fs::rename(file, old);
    log::warn("columns of " + file.string() + " differ from this run; kept it as " + old.string() +
              " and started a new series");
    return {};
  }
  std::vector<std::string> rows;
  for (std::size_t k = 1; k < lines.size(); ++k)
    if (keep_row(lines[k], n_columns, last_step)) rows.push_back(std::move(lines[k]));
  return rows;
}

}  // namespace

SeriesWriter::SeriesWriter(const fs::path& file, std::vector<std::string> columns,
                           std::int64_t resume_after_step, bool active)
    : columns_(std::move(columns)), active_(active) {
  if (!active_) return;
  if (columns_.empty() || columns_.front() != "step")
    throw Error("series " + file.string() + ": the first column must be \"step\"");
  const std::string header = header_line(columns_);
  std::vector<std::string> rows;
  if (resume_after_step >= 0 && fs::exists(file))
    rows = rows_to_keep(file, header, columns_.size(), resume_after_step);
  if (file.has_parent_path()) fs::create_directories(file.parent_path());
  // The kept part goes to a new file that replaces the old one in a single rename, so a
  // run killed right here still leaves the old series intact.
  fs::path tmp = file;
  tmp += ".tmp";
  {
    std::ofstream start(tmp, std::ios::out | std::ios::trunc);
    start << header << '\n';
    for (const auto& row : rows) start << row << '\n';
    if (!start.flush()) throw Error("cannot write series " + tmp.string());
  }
  fs::rename(tmp, file);
  out_.open(file, std::ios::out | std::ios::app);
  if (!out_) throw Error("cannot append to series " + file.string());
}

void SeriesWriter::write_row(const std::vector<double>& values) {
  if (!active_) return;
  if (values.size() != columns_.size())
    throw Error("series row has " + std::to_string(values.size()) + " values for " +
                std::to_string(columns_.size()) + " columns");
  char field[32];
  std::snprintf(field, sizeof field, "%lld", static_cast<long long>(std::llround(values[0])));
  std::string line = field;
  for (std::size_t k = 1; k < values.size(); ++k) {
    std::snprintf(field, sizeof field, ",%.10g", values[k]);
    line += field;
  }
  // No flush here: a row per output interval would otherwise cost a system call each.
  out_ << line << '\n';
}

void SeriesWriter::flush() {
  if (active_) out_.flush();
}

}  // namespace kerf
