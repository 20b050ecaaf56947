// CSV diagnostics table; see csv_log.hpp.
#include "sphase/io/csv_log.hpp"

#include <charconv>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string_view>
#include <system_error>
#include <utility>

#include "sphase/core/error.hpp"
#include "sphase/core/text.hpp"
#include "sphase/io/atomic_file.hpp"

namespace sphase::io {

namespace {

std::vector<std::string_view> split_commas(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    fields.push_back(line.substr(start, comma == std::string_view::npos ? std::string_view::npos
                                                                        : comma - start));
    if (comma == std::string_view::npos) return fields;
    start = comma + 1;
  }
}

std::string_view trim(std::string_view text) {
  const auto is_space = [](char c) { return c == ' ' || c == '\t' || c == '\r'; };
  while (!text.empty() && is_space(text.front())) text.remove_prefix(1);
  while (!text.empty() && is_space(text.back())) text.remove_suffix(1);
  return text;
}

/// Locale-independent parse of one field, accepting what %.10g prints (including nan/inf).
double parse_field(std::string_view field, const std::filesystem::path& file, std::size_t line_number) {
  field = trim(field);
  if (!field.empty() && field.front() == '+') field.remove_prefix(1);
  double value = 0.0;
  const auto [ptr, ec] = std::from_chars(field.data(), field.data() + field.size(), value);
  SPHASE_REQUIRE(ec == std::errc() && ptr == field.data() + field.size() && !field.empty(),
                 "'" << file.string() << "' line " << line_number << ": cannot parse number '"
                     << excerpt(field, 40) << "' (damaged file?)");
  return value;
}

}  // namespace

CsvLog::CsvLog(std::filesystem::path file, std::vector<std::string> columns)
    : file_(std::move(file)), columns_(std::move(columns)) {
  SPHASE_REQUIRE(!file_.empty(), "CsvLog: empty file name");
  SPHASE_REQUIRE(!columns_.empty(), "CsvLog '" << file_.string() << "': needs at least one column");
  for (const std::string& name : columns_) {
    SPHASE_REQUIRE(!name.empty() && name.find_first_of(",\"\n\r") == std::string::npos,
                   "'" << file_.string() << "': invalid column name '" << excerpt(name, 40)
                              << "' (damaged file? column names must be non-empty, without commas, quotes or newlines)");
  }
}

void CsvLog::row(const std::vector<double>& values) {
  SPHASE_REQUIRE(values.size() == columns_.size(),
                 "CsvLog '" << file_.string() << "': row has " << values.size() << " values but the table has "
                            << columns_.size() << " columns");
  rows_.push_back(values);
}

void CsvLog::flush() {
  write_file_atomic(file_, [this](std::ostream& out) {
    for (std::size_t c = 0; c < columns_.size(); ++c) out << (c ? "," : "") << columns_[c];
    out << '\n';
    char buffer[40];
    for (const std::vector<double>& values : rows_) {
      for (std::size_t c = 0; c < values.size(); ++c) {
        std::snprintf(buffer, sizeof buffer, "%.10g", values[c]);
        if (c) out << ',';
        out << buffer;
      }
      out << '\n';
    }
  });
}

void CsvLog::truncate_after(double first_column_value) {
  std::erase_if(rows_, [first_column_value](const std::vector<double>& values) {
    return values.front() > first_column_value;
  });
}

CsvLog CsvLog::load(std::filesystem::path file) {
  std::ifstream in(file, std::ios::binary);
  SPHASE_REQUIRE(in.is_open(), "cannot open CSV file '" << file.string() << "'");

  std::string line;
  SPHASE_REQUIRE(static_cast<bool>(std::getline(in, line)), "'" << file.string() << "' is empty (no header line)");
  std::vector<std::string> columns;
  for (std::string_view name : split_commas(line)) columns.emplace_back(trim(name));
  CsvLog log(std::move(file), std::move(columns));

  std::size_t line_number = 1;
  while (std::getline(in, line)) {
    ++line_number;
    if (trim(line).empty()) continue;
    const std::vector<std::string_view> fields = split_commas(line);
    SPHASE_REQUIRE(fields.size() == log.columns_.size(),
                   "'" << log.file_.string() << "' line " << line_number << ": " << fields.size()
                       << " fields but the header has " << log.columns_.size() << " columns");
    std::vector<double> values;
    values.reserve(fields.size());
    for (std::string_view field : fields) values.push_back(parse_field(field, log.file_, line_number));
    log.rows_.push_back(std::move(values));
  }
  return log;
}

}  // namespace sphase::io
