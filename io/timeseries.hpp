#pragma once
// A CSV time series (one header line, one row per output time) that survives restarts: rows
// written after the checkpoint being resumed from are dropped, earlier ones kept byte for byte.
#include <optional>
#include <string>
#include <vector>

#include "io/file_write.hpp"

namespace fluidize {

class TimeseriesWriter {
 public:
  // Starts a new file (truncating an old one) and writes the header. Column names must be
  // non-empty and free of commas, quotes and line breaks (std::invalid_argument otherwise).
  TimeseriesWriter(std::string path, std::vector<std::string> columns);

  // Reopens after a restart from a checkpoint at `time`: keeps the header and the complete rows
  // whose first column (time) is <= `time`, drops the others (they will be written again) and
  // an unfinished last line, then appends. A missing or empty file is started anew. Throws
  // std::runtime_error if the header differs from `columns` or a complete row has no valid time.
  static TimeseriesWriter resume(std::string path, std::vector<std::string> columns, double time);

  // One row, each value with 17 significant digits (exact round trip), written out at once so a
  // crash loses no finished row; a failed write throws std::runtime_error with the reason.
  // Throws std::invalid_argument if the count differs from the columns.
  void write_row(const std::vector<double>& values);

  const std::string& path() const { return path_; }
  const std::vector<std::string>& columns() const { return columns_; }

 private:
  TimeseriesWriter(std::string path, std::vector<std::string> columns, AppendFile::Mode mode);

  std::string path_;
  std::vector<std::string> columns_;
  std::optional<AppendFile> out_;
};

}  // namespace fluidize
