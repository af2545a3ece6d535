#pragma once
// A small, strict command-line parser: every flag is declared with a help line; an unknown flag,
// a missing value or a malformed number is an InputError naming the flag. Messages carry no
// "strm COMMAND:" prefix; cli::run() adds it once.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/types.hpp"

namespace strm::cli {

class Args {
 public:
  /// `usage` is the synopsis line, `about` one paragraph printed by --help.
  Args(std::string command, std::string usage, std::string about);

  /// Declares `--name VALUE` (with a default shown in --help, or required when `required`).
  Args& option(const std::string& name, const std::string& meta, const std::string& help,
               std::optional<std::string> default_value = std::nullopt, bool required = false);
  /// Declares a boolean `--name`.
  Args& flag(const std::string& name, const std::string& help);
  /// Declares positional arguments (name shown in --help); `max` = -1 for any number.
  Args& positional(const std::string& meta, const std::string& help, int min = 0, int max = 1);

  /// Parses argv (argv[0] is the subcommand). Returns false when --help was printed.
  bool parse(int argc, char** argv);

  bool has(const std::string& name) const;    ///< given explicitly, or has a default
  bool given(const std::string& name) const;  ///< given explicitly
  std::string str(const std::string& name) const;
  double number(const std::string& name) const;  ///< finite number, else InputError
  /// An integer in [lo, hi], range-checked before conversion (json_io::integer's rules): text
  /// that is not an integer, or out of range, is an InputError naming the flag and the range.
  long long integer(const std::string& name, long long lo, long long hi) const;
  bool isSet(const std::string& name) const;  ///< boolean flag
  const std::vector<std::string>& positionals() const { return positional_values_; }

  std::string help() const;

 private:
  struct Spec {
    std::string meta, help;
    std::optional<std::string> default_value;
    bool required = false, is_flag = false;
  };
  std::string command_, usage_, about_;
  std::vector<std::string> order_;
  std::map<std::string, Spec> specs_;
  std::map<std::string, std::string> values_;
  std::string positional_meta_, positional_help_;
  int positional_min_ = 0, positional_max_ = 0;
  std::vector<std::string> positional_values_;
};

/// Splits a command-line list "a,b,c" at every comma: the one list splitter of the command line.
/// The empty text is the empty list; items are as written, so "a,,b" and "a," hold an empty item
/// for the caller to refuse or skip.
std::vector<std::string> splitList(const std::string& text);
/// Parses "a,b,c" into numbers (an empty item is not a number); an InputError names `what` if any
/// entry is not a finite number.
std::vector<double> parseNumberList(const std::string& text, const std::string& what);
/// Refuses, before any work, an output file that cannot be written: a folder, a missing or
/// unwritable parent folder, an existing read-only file. InputError names the path.
void checkWritable(const std::string& path);

/// Refuses, before any work, an output folder that cannot be made: an existing file of that name,
/// a parent that is not a folder or not writable.
void checkFolder(const std::string& path);

/// Text read as one integer in [lo, hi]; an InputError names `what` and the range otherwise.
long long parseInteger(const std::string& text, const std::string& what, long long lo,
                       long long hi);

}  // namespace strm::cli
