#pragma once
// Results CSV files (results/README.md): one way to build a row, one way to write a file and one
// way to read a row back. Every results file — trials.csv, cycles.csv, the baseline's CSV, a
// trial's trace — is written durably: a whole file through a temporary that is fsynced and
// renamed, rows appended with fsync and cut back on failure, so an interruption or a full disk
// never leaves a partial row.
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace strm::experiments {

/// A number formatted for CSV: shortest round-trip form, "inf" for infinity.
std::string csvNumber(double v);

/// A text field for CSV: as is, or quoted (RFC 4180, quotes doubled) when it holds a comma, a
/// quote or a line break (variant names; the sweep refuses names with a line break).
std::string csvQuoted(const std::string& s);

/// One CSV row, built field by field in the schema's forms; str() is the row without its newline.
class CsvRow {
 public:
  CsvRow& text(const std::string& s);   ///< csvQuoted
  CsvRow& number(double v);             ///< csvNumber
  CsvRow& integer(long long v);         ///< decimal digits
  CsvRow& flag(bool v);                 ///< "1" or "0"
  CsvRow& cell(std::string_view cell);  ///< already a CSV cell (no comma, quote or line break)
  const std::string& str() const { return text_; }
  std::string line() const { return text_ + "\n"; }  ///< the row with its newline

 private:
  void separate();
  std::string text_;
  bool empty_ = true;
};

/// The header row of a CSV file (no newline): the column names in order.
template <class Columns>
std::string csvHeader(const Columns& columns) {
  CsvRow row;
  for (const auto& name : columns) row.cell(name);
  return row.str();
}

/// Splits one CSV line (RFC 4180 quoting: a field with a comma or quote is quoted, a quote inside
/// doubled); nullopt when a quote is left open.
std::optional<std::vector<std::string>> splitCsv(const std::string& line);

/// "PATH: WHAT failed (the errno's message)": the one wording of a failed system call on a file.
std::string sysError(const std::string& path, const std::string& what);

/// Writes a file whole and durably: DIR/name.tmp, fsync, rename, fsync of the folder. Every
/// call is checked; on failure the temporary is removed and an InputError names the file.
void writeFileDurably(const std::string& path, const std::string& text);

/// Appends each text to its file (path, text), in order, each fsynced. On any failure every file
/// is cut back to its previous length (no partial row is left) and an InputError names the file
/// and the system's reason. SIGINT/SIGTERM are held meanwhile. The files must exist.
void appendDurably(const std::vector<std::pair<std::string, std::string>>& appends);

/// A results CSV being written row by row: created with its header line, or, with `append`,
/// continued as it is (created empty when missing); every append() is durable.
class CsvFile {
 public:
  CsvFile(std::string path, const std::string& header, bool append);
  /// Appends rows (each ending in a newline).
  void append(const std::string& rows) const;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

}  // namespace strm::experiments
