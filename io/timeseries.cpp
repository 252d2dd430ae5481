#include "io/timeseries.hpp"

#include "io/file_write.hpp"

#include <cerrno>
#include <filesystem>
#include <fstream>
#include <locale>
#include <sstream>
#include <stdexcept>

namespace fluidize {
namespace {

std::string header_line(const std::vector<std::string>& columns) {
  std::string line;
  for (std::size_t k = 0; k < columns.size(); ++k) line += (k == 0 ? "" : ",") + columns[k];
  return line;
}

void validate_columns(const std::string& path, const std::vector<std::string>& columns) {
  if (columns.empty()) throw std::invalid_argument("timeseries '" + path + "': no columns");
  for (const std::string& name : columns) {
    if (name.empty() || name.find_first_of(",\"\r\n") != std::string::npos) {
      throw std::invalid_argument("timeseries '" + path + "': invalid column name '" + name + "'");
    }
  }
}

// The leading time of a row; false if it does not start with a number.
bool parse_time(const std::string& row, double& time) {
  std::istringstream in(row.substr(0, row.find(',')));
  in.imbue(std::locale::classic());
  in >> time;
  return !in.fail() && in.peek() == std::char_traits<char>::eof();
}

std::string read_whole_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("timeseries '" + path + "': cannot open for reading: " + system_reason(errno));
  std::ostringstream contents;
  contents << in.rdbuf();
  return contents.str();
}

}  // namespace

TimeseriesWriter::TimeseriesWriter(std::string path, std::vector<std::string> columns)
    : TimeseriesWriter(std::move(path), std::move(columns), AppendFile::Mode::truncate) {}

TimeseriesWriter::TimeseriesWriter(std::string path, std::vector<std::string> columns, AppendFile::Mode mode)
    : path_(std::move(path)), columns_(std::move(columns)) {
  validate_columns(path_, columns_);
  out_.emplace(path_, mode);
  if (mode == AppendFile::Mode::truncate) out_->append(header_line(columns_) + '\n');
}

TimeseriesWriter TimeseriesWriter::resume(std::string path, std::vector<std::string> columns, double time) {
  validate_columns(path, columns);
  std::error_code ignored;
  if (!std::filesystem::exists(path, ignored)) return TimeseriesWriter(std::move(path), std::move(columns));
  const std::string contents = read_whole_file(path);
  const std::size_t header_end = contents.find('\n');
  if (header_end == std::string::npos) return TimeseriesWriter(std::move(path), std::move(columns));

  const std::string header = contents.substr(0, header_end);
  if (header != header_line(columns)) {
    throw std::runtime_error("timeseries '" + path + "': header '" + header + "' differs from the columns '" +
                             header_line(columns) + "' of this run");
  }
  std::string kept = contents.substr(0, header_end + 1);
  std::size_t line_number = 1;
  for (std::size_t begin = header_end + 1; begin < contents.size();) {
    const std::size_t end = contents.find('\n', begin);
    if (end == std::string::npos) break;  // cut off by a crash mid-write
    ++line_number;
    const std::string row = contents.substr(begin, end - begin);
    double row_time = 0;
    if (!parse_time(row, row_time)) {
      throw std::runtime_error("timeseries '" + path + "': line " + std::to_string(line_number) +
                               " does not start with a time: '" + row + "'");
    }
    if (row_time <= time) kept.append(contents, begin, end + 1 - begin);
    begin = end + 1;
  }

  // Replace the file whole so that a crash during the resume itself loses nothing.
  write_file_atomically(path, kept);
  return TimeseriesWriter(std::move(path), std::move(columns), AppendFile::Mode::append);
}

void TimeseriesWriter::write_row(const std::vector<double>& values) {
  if (values.size() != columns_.size()) {
    throw std::invalid_argument("timeseries '" + path_ + "': row of " + std::to_string(values.size()) +
                                " values for " + std::to_string(columns_.size()) + " columns");
  }
  std::ostringstream row;
  row.imbue(std::locale::classic());
  row.precision(17);
  for (std::size_t k = 0; k < values.size(); ++k) row << (k == 0 ? "" : ",") << values[k];
  row << '\n';
  out_->append(row.str());
}

}  // namespace fluidize
