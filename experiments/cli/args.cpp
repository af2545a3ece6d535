#include "experiments/cli/args.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "core/json_io.hpp"

namespace strm::cli {

using core::InputError;

Args::Args(std::string command, std::string usage, std::string about)
    : command_(std::move(command)), usage_(std::move(usage)), about_(std::move(about)) {}

Args& Args::option(const std::string& name, const std::string& meta, const std::string& help,
                   std::optional<std::string> default_value, bool required) {
  order_.push_back(name);
  specs_[name] = Spec{meta, help, std::move(default_value), required, false};
  return *this;
}

Args& Args::flag(const std::string& name, const std::string& help) {
  order_.push_back(name);
  specs_[name] = Spec{"", help, std::nullopt, false, true};
  return *this;
}

Args& Args::positional(const std::string& meta, const std::string& help, int min, int max) {
  positional_meta_ = meta;
  positional_help_ = help;
  positional_min_ = min;
  positional_max_ = max;
  return *this;
}

bool Args::parse(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      std::fputs(help().c_str(), stdout);
      return false;
    }
    if (a.rfind("--", 0) == 0) {
      std::string name = a.substr(2), value;
      bool inline_value = false;
      if (auto eq = name.find('='); eq != std::string::npos) {
        value = name.substr(eq + 1);
        name = name.substr(0, eq);
        inline_value = true;
      }
      auto it = specs_.find(name);
      if (it == specs_.end()) throw InputError("unknown option '--" + name + "' (see --help)");
      if (it->second.is_flag) {
        if (inline_value) throw InputError("--" + name + " takes no value");
        if (!values_.emplace(name, "1").second) throw InputError("--" + name + " is given twice");
        continue;
      }
      if (!inline_value) {
        if (i + 1 >= argc) throw InputError("--" + name + " needs a value");
        value = argv[++i];
      }
      if (!values_.emplace(name, value).second) throw InputError("--" + name + " is given twice");
    } else {
      positional_values_.push_back(a);
    }
  }
  const int np = static_cast<int>(positional_values_.size());
  if (np < positional_min_) throw InputError("missing " + positional_meta_ + " (see --help)");
  if (positional_max_ >= 0 && np > positional_max_)
    throw InputError("unexpected argument '" + positional_values_[positional_max_] +
                     "' (see --help)");
  for (const auto& [name, spec] : specs_)
    if (spec.required && !values_.count(name))
      throw InputError("missing required option --" + name);
  return true;
}

bool Args::given(const std::string& name) const { return values_.count(name) > 0; }

bool Args::has(const std::string& name) const {
  if (given(name)) return true;
  auto it = specs_.find(name);
  return it != specs_.end() && it->second.default_value.has_value();
}

std::string Args::str(const std::string& name) const {
  if (auto it = values_.find(name); it != values_.end()) return it->second;
  auto it = specs_.find(name);
  if (it != specs_.end() && it->second.default_value) return *it->second.default_value;
  throw InputError("missing option --" + name);
}

double Args::number(const std::string& name) const {
  const std::string s = str(name);
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(s, &used);
  } catch (...) {
    used = 0;
  }
  if (used != s.size() || s.empty() || !std::isfinite(v))
    throw InputError("--" + name + " expects a number, got '" + s + "'");
  return v;
}

long long Args::integer(const std::string& name, long long lo, long long hi) const {
  return parseInteger(str(name), "--" + name, lo, hi);
}

long long parseInteger(const std::string& text, const std::string& what, long long lo,
                       long long hi) {
  // Read as a JSON number so that flags and files share one range check (json_io::integer).
  core::json_io::Json value;
  try {
    value = core::json_io::Json::parse(text);
  } catch (const core::json_io::Json::exception&) {
    value = core::json_io::Json(text);
  }
  if (!value.is_number())
    throw InputError(what + ": must be an integer in [" + std::to_string(lo) + ", " +
                     std::to_string(hi) + "], got '" + text + "'");
  return core::json_io::integer(value, what, lo, hi);
}

bool Args::isSet(const std::string& name) const { return given(name); }

std::string Args::help() const {
  std::ostringstream o;
  o << "usage: strm " << command_ << " " << usage_ << "\n\n" << about_ << "\n";
  if (!positional_meta_.empty())
    o << "\narguments:\n  " << positional_meta_ << "\n      " << positional_help_ << "\n";
  o << "\noptions:\n";
  for (const std::string& name : order_) {
    const Spec& s = specs_.at(name);
    o << "  --" << name << (s.meta.empty() ? "" : " " + s.meta) << "\n      " << s.help;
    if (s.default_value) o << " (default: " << *s.default_value << ")";
    if (s.required) o << " (required)";
    o << "\n";
  }
  o << "  --help\n      print this help and exit\n";
  return o.str();
}

void checkWritable(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (path.empty()) throw InputError("an output file name is empty");
  if (fs::is_directory(path, ec)) throw InputError(path + ": is a folder, expected a file");
  const fs::path parent =
      fs::path(path).parent_path().empty() ? fs::path(".") : fs::path(path).parent_path();
  if (!fs::is_directory(parent, ec))
    throw InputError(path + ": folder '" + parent.string() + "' does not exist");
  if (fs::exists(path, ec) ? ::access(path.c_str(), W_OK) != 0
                           : ::access(parent.c_str(), W_OK) != 0)
    throw InputError(path + ": not writable");
}

void checkFolder(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (path.empty()) throw InputError("an output folder name is empty");
  if (fs::is_directory(path, ec)) {
    if (::access(path.c_str(), W_OK) != 0) throw InputError(path + ": folder is not writable");
    return;
  }
  if (fs::exists(path, ec)) throw InputError(path + ": is a file, expected a folder");
  // The nearest existing ancestor must be a writable folder.
  fs::path up = fs::path(path).parent_path();
  while (!up.empty() && !fs::exists(up, ec)) up = up.parent_path();
  if (up.empty()) up = ".";
  if (!fs::is_directory(up, ec)) throw InputError(path + ": '" + up.string() + "' is not a folder");
  if (::access(up.c_str(), W_OK) != 0)
    throw InputError(path + ": '" + up.string() + "' is not writable");
}

std::vector<std::string> splitList(const std::string& text) {
  std::vector<std::string> out;
  if (text.empty()) return out;
  std::size_t start = 0;
  for (std::size_t comma; (comma = text.find(',', start)) != std::string::npos; start = comma + 1)
    out.push_back(text.substr(start, comma - start));
  out.push_back(text.substr(start));
  return out;
}

std::vector<double> parseNumberList(const std::string& text, const std::string& what) {
  std::vector<double> out;
  for (const std::string& item : splitList(text)) {
    std::size_t used = 0;
    double v = 0.0;
    try {
      v = std::stod(item, &used);
    } catch (...) {
      used = 0;
    }
    if (used == 0 || used != item.size() || !std::isfinite(v))
      throw InputError(what + ": '" + item + "' is not a finite number");
    out.push_back(v);
  }
  return out;
}

}  // namespace strm::cli
