#include "io/csv_writer.hpp"

#include <iomanip>
#include <limits>
#include <stdexcept>

#include "core/errors.hpp"

namespace trestle {

CsvWriter::CsvWriter(const std::string& path, const std::vector<std::string>& header)
    : file_(path), out_(file_.stream()) {
  out_ << std::setprecision(std::numeric_limits<double>::max_digits10);
  for (const auto& h : header) cell(h);
  end_row();
}

CsvWriter& CsvWriter::cell(const std::string& text) {
  if (row_started_) out_ << ',';
  const bool quote = text.find_first_of(",\"\n") != std::string::npos;
  if (quote) {
    out_ << '"';
    for (char c : text) out_ << (c == '"' ? "\"\"" : std::string(1, c));
    out_ << '"';
  } else {
    out_ << text;
  }
  row_started_ = true;
  return *this;
}

CsvWriter& CsvWriter::cell(double value) {
  if (row_started_) out_ << ',';
  out_ << value;
  row_started_ = true;
  return *this;
}

void CsvWriter::end_row() {
  out_ << '\n';
  row_started_ = false;
  if (!out_) throw OutputError("cannot write '" + path() + "'" + file_.failure());
}

std::string CsvWriter::close() {
  file_.commit();
  return path();
}

}  // namespace trestle
