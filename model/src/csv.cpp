#include "huygens/model/csv.hpp"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <unordered_set>
#include <utility>

#include "huygens/model/input_text.hpp"

namespace huygens {
namespace {

std::string_view trim(std::string_view s) {
  const auto is_space = [](char c) { return c == ' ' || c == '\t' || c == '\r'; };  // '\r': stray CRs of CRCRLF ends
  while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_space(s.back())) s.remove_suffix(1);
  return s;
}

/// Splits on ',' and trims every cell.
std::vector<std::string_view> split_cells(std::string_view line) {
  std::vector<std::string_view> cells;
  for (std::size_t start = 0;;) {
    const std::size_t comma = line.find(',', start);
    cells.push_back(trim(line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start)));
    if (comma == std::string_view::npos) return cells;
    start = comma + 1;
  }
}

/// std::strtod on the whole cell; false with the reason in *why when it is not exactly one number.
bool parse_number(std::string_view cell, double* value, std::string* why) {
  if (cell.empty()) {
    *why = "empty cell, expected a number";
    return false;
  }
  const std::string text(cell);  // strtod needs a terminated string
  char* end = nullptr;
  errno = 0;
  *value = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size()) {
    *why = "cannot read '" + excerpt(text) + "' as a number";
    return false;
  }
  if (errno == ERANGE && std::isinf(*value)) {  // underflow to a subnormal or zero is fine
    *why = "'" + excerpt(text) + "' is beyond the range of double";
    return false;
  }
  return true;
}

std::string where(const std::string& source, std::size_t line, std::string_view column) {
  std::string s = source + ":" + std::to_string(line) + ":";
  if (!column.empty()) s.append(excerpt(column)).append(":");  // a header's name as an excerpt: it is input
  return s;
}

/// Columns of trajectory.csv, in the order they are written (DESIGN.md).
struct TrajectoryField {
  const char* name;
  double TrajectorySample::*member;
  bool required;
};
constexpr TrajectoryField kTrajectoryFields[] = {
    {"t", &TrajectorySample::t_s, true},
    {"s", &TrajectorySample::s_m, false},
    {"x", &TrajectorySample::x_m, true},
    {"y", &TrajectorySample::y_m, true},
    {"theta", &TrajectorySample::theta_rad, true},
    {"kappa", &TrajectorySample::kappa_per_m, false},
    {"v", &TrajectorySample::v_mps, true},
    {"a", &TrajectorySample::a_mps2, true},
    {"omega", &TrajectorySample::omega_radps, true},
    {"alpha", &TrajectorySample::alpha_radps2, true},
};

}  // namespace

int CsvTable::column_index(std::string_view name) const {
  for (std::size_t i = 0; i < columns.size(); ++i)
    if (columns[i] == name) return static_cast<int>(i);
  return -1;
}

const std::vector<double>* CsvTable::column(std::string_view name) const {
  const int i = column_index(name);
  return i < 0 ? nullptr : &data[static_cast<std::size_t>(i)];
}

void CsvTable::add_column(std::string name, std::vector<double> values) {
  columns.push_back(std::move(name));
  data.push_back(std::move(values));
}

Status read_csv(const std::string& path, CsvTable* out, const Deadline& deadline) {
  std::string text;
  if (Status s = read_input_file(path, &text); !s.ok()) return s;
  return parse_csv(text, path, out, deadline);
}

Status parse_csv(const std::string& text, const std::string& source_name, CsvTable* out, const Deadline& deadline) {
  std::vector<std::string_view> lines;
  for (std::size_t start = 0; start <= text.size();) {
    std::size_t nl = text.find('\n', start);
    if (nl == std::string::npos) nl = text.size();
    std::string_view line(text.data() + start, nl - start);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    lines.push_back(line);
    start = nl + 1;
  }
  while (!lines.empty() && trim(lines.back()).empty()) lines.pop_back();  // blank trailing lines
  if (lines.empty()) return Status::BadInput(where(source_name, 1, "") + " empty file, expected a header line");

  *out = CsvTable{};
  std::unordered_set<std::string_view> names;  // a wide header is checked in linear time, not quadratic
  for (std::string_view name : split_cells(lines[0])) {
    const std::size_t index = out->columns.size() + 1;
    if (name.empty())
      return Status::BadInput(where(source_name, 1, "") + " column " + std::to_string(index) + " has no name");
    if (!names.insert(name).second) return Status::BadInput(where(source_name, 1, name) + " column name appears twice");
    out->add_column(std::string(name), {});
  }
  const std::size_t n_columns = out->columns.size();
  // A row of n cells takes at least 2 n - 1 bytes: reserve no more rows than the text can hold, not columns x lines
  // (a 2 MB file of a 2000-column header and a million short lines reserved 16 GB).
  const std::size_t max_rows = std::min(lines.size() - 1, text.size() / (2 * n_columns - 1) + 1);
  for (auto& column : out->data) column.reserve(max_rows);

  std::string why;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    if (i % kCsvRowsPerDeadlineCheck == 0 && deadline.expired())
      return Status::NotConverged(source_name + ": the deadline expired after reading " + std::to_string(i - 1) +
                                  " of " + std::to_string(lines.size() - 1) + " rows");
    const std::size_t line_number = i + 1;
    if (trim(lines[i]).empty())
      return Status::BadInput(where(source_name, line_number, "") + " blank line before the end of the data");
    const std::vector<std::string_view> cells = split_cells(lines[i]);
    if (cells.size() < n_columns)
      return Status::BadInput(where(source_name, line_number, out->columns[cells.size()]) +
                              " missing cell: the row has " + std::to_string(cells.size()) + " cells, the header " +
                              std::to_string(n_columns));
    if (cells.size() > n_columns)
      return Status::BadInput(where(source_name, line_number, "") + " the row has " + std::to_string(cells.size()) +
                              " cells, the header only " + std::to_string(n_columns));
    for (std::size_t c = 0; c < n_columns; ++c) {
      double value = 0.0;
      if (!parse_number(cells[c], &value, &why))
        return Status::BadInput(where(source_name, line_number, out->columns[c]) + " " + why);
      out->data[c].push_back(value);
    }
  }
  return Status::Ok();
}

std::string format_csv_number(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buffer[64];
  const std::to_chars_result r = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, r.ptr);
}

std::string write_csv_string(const CsvTable& table) {
  std::string text;
  for (std::size_t c = 0; c < table.columns.size(); ++c) text.append(c ? "," : "").append(table.columns[c]);
  text.push_back('\n');
  for (std::size_t r = 0; r < table.rows(); ++r) {
    for (std::size_t c = 0; c < table.data.size(); ++c)
      text.append(c ? "," : "").append(format_csv_number(table.data[c][r]));
    text.push_back('\n');
  }
  return text;
}

Status trajectory_from_csv(const CsvTable& table, Trajectory* out, std::string source, TrajectoryCsvColumns* present) {
  TrajectoryCsvColumns found;
  const std::size_t n = table.rows();
  *out = Trajectory{};
  out->samples.resize(n);
  for (const TrajectoryField& field : kTrajectoryFields) {
    const std::vector<double>* values = table.column(field.name);
    if (values == nullptr) {
      if (!field.required) continue;
      return Status::BadInput(source + ": missing required column '" + field.name +
                              "' (required: t,x,y,theta,v,omega,a,alpha; matched by name)");
    }
    for (std::size_t r = 0; r < n; ++r) out->samples[r].*field.member = (*values)[r];
  }
  found.has_s = table.column("s") != nullptr;
  found.has_kappa = table.column("kappa") != nullptr;
  const std::vector<double>* left = table.column("phi_left");
  const std::vector<double>* right = table.column("phi_right");
  if ((left == nullptr) != (right == nullptr))
    return Status::BadInput(source + ": column '" + (left ? "phi_left" : "phi_right") + "' is given without '" +
                            (left ? "phi_right" : "phi_left") + "'");
  if (left != nullptr) {
    out->phi_left_rad = *left;
    out->phi_right_rad = *right;
    found.has_wheels = true;
  }
  if (n == 0) return Status::BadInput(source + ": no data rows");
  if (present != nullptr) *present = found;
  return Status::Ok();
}

CsvTable trajectory_to_csv(const Trajectory& trajectory) {
  CsvTable table;
  for (const TrajectoryField& field : kTrajectoryFields) {
    std::vector<double> values;
    values.reserve(trajectory.samples.size());
    for (const TrajectorySample& sample : trajectory.samples) values.push_back(sample.*field.member);
    table.add_column(field.name, std::move(values));
  }
  if (!trajectory.phi_left_rad.empty() || !trajectory.phi_right_rad.empty()) {
    table.add_column("phi_left", trajectory.phi_left_rad);
    table.add_column("phi_right", trajectory.phi_right_rad);
  }
  return table;
}

}  // namespace huygens
