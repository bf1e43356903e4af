#pragma once
// Numeric CSV tables and the `trajectory.csv` format (DESIGN.md, "CSV files"): readers match columns by
// name, not position; numbers are written in the shortest form that reads back to the same double.
//
// Accepted input: a header line of unique column names, then one line per row of numeric cells separated
// by commas. Spaces, tabs and carriage returns around names and cells are ignored (CRLF line ends, and stray
// CRs before them, are tolerated), blank lines at the end are ignored. Cells are parsed with std::strtod in the "C" locale's syntax: "nan", "inf" and
// "-inf" read as the IEEE values (so that the checker can flag them); anything after the number, an empty
// cell, a quote, or a finite number beyond the range of double is an error. No quoting, no comments.
// Every error is one line "FILE:ROW:COLUMN: message", ROW the 1-based line number in the file.
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "huygens/model/deadline.hpp"
#include "huygens/model/status.hpp"
#include "huygens/model/trajectory.hpp"

namespace huygens {

struct CsvTable {
  std::vector<std::string> columns;       ///< header names, unique
  std::vector<std::vector<double>> data;  ///< column-major: data[column][row]; every column has rows() values

  /// Index of the column called `name`, or -1 when there is none.
  int column_index(std::string_view name) const;
  /// The values of column `name`, or nullptr when there is none.
  const std::vector<double>* column(std::string_view name) const;
  /// Number of data rows (0 for a table without columns).
  std::size_t rows() const { return data.empty() ? 0 : data.front().size(); }
  /// Appends a column; `values` must have rows() values unless the table is still empty.
  void add_column(std::string name, std::vector<double> values);
};

/// Reads and parses the file at `path` (see parse_csv). kBadInput when it cannot be opened or parsed.
Status read_csv(const std::string& path, CsvTable* out, const Deadline& deadline = Deadline());

/// Parses CSV text; `source_name` stands for the file name in messages. On error *out is left unspecified.
/// `deadline` is polled every kCsvRowsPerDeadlineCheck rows: kNotConverged, naming the rows parsed, once it expired.
Status parse_csv(const std::string& text, const std::string& source_name, CsvTable* out,
                 const Deadline& deadline = Deadline());
inline constexpr std::size_t kCsvRowsPerDeadlineCheck = 4096;

/// Shortest decimal form of `value` that std::strtod reads back bit for bit (std::to_chars);
/// "nan", "inf", "-inf" for the non-finite values.
std::string format_csv_number(double value);

/// The table as CSV text: header line, then one line per row, '\n' line ends, format_csv_number cells.
std::string write_csv_string(const CsvTable& table);

/// Which optional columns trajectory_from_csv found.
struct TrajectoryCsvColumns {
  bool has_s = false;       ///< `s` present (otherwise every s_m is 0: do not check arc length)
  bool has_kappa = false;   ///< `kappa` present (otherwise every kappa_per_m is 0: do not check curvature)
  bool has_wheels = false;  ///< `phi_left` and `phi_right` present
};

/// Fills *out from a table whose columns are matched by name: required t,x,y,theta,v,omega,a,alpha;
/// optional s, kappa and the pair phi_left, phi_right. Other columns are ignored. kBadInput, naming
/// `source` and the column, when a required column is missing, only one wheel column is given, or the
/// table has no rows. Values are copied as they are (NaN included): judging them is the checker's job.
Status trajectory_from_csv(const CsvTable& table, Trajectory* out, std::string source,
                           TrajectoryCsvColumns* present = nullptr);

/// The `trajectory.csv` table: t,s,x,y,theta,kappa,v,a,omega,alpha, then phi_left,phi_right when the
/// trajectory has wheel angles.
CsvTable trajectory_to_csv(const Trajectory& trajectory);

}  // namespace huygens
