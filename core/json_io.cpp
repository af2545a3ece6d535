#include "core/json_io.hpp"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <vector>

namespace strm::core::json_io {

Json parse(const std::string& text, const std::string& where) {
  // Every object being read keeps the keys seen so far; a repeat is refused (nlohmann's parser
  // would keep the last one silently).
  std::vector<std::set<std::string>> open_objects;
  const Json::parser_callback_t refuse_duplicates = [&](int, Json::parse_event_t event,
                                                        Json& parsed) {
    if (event == Json::parse_event_t::object_start) {
      open_objects.emplace_back();
    } else if (event == Json::parse_event_t::object_end) {
      if (!open_objects.empty()) open_objects.pop_back();
    } else if (event == Json::parse_event_t::key && !open_objects.empty()) {
      const std::string& key = parsed.get_ref<const std::string&>();
      if (!open_objects.back().insert(key).second)
        throw InputError(where + ": duplicate key '" + key + "' in a JSON object");
    }
    return true;
  };
  try {
    return Json::parse(text, refuse_duplicates);
  } catch (const Json::exception& e) {  // parse_error, or out_of_range for 1e999
    std::string msg = e.what();
    if (auto pos = msg.find("] "); pos != std::string::npos) msg = msg.substr(pos + 2);
    throw InputError(where + ": invalid JSON: " + msg);
  }
}

std::string readFile(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw InputError(path + ": is a folder, expected a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open file");
  std::ostringstream s;
  s << in.rdbuf();
  if (in.bad()) throw InputError(path + ": cannot read file");
  return s.str();
}

void writeFile(const std::string& path, const std::string& text) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw InputError(path + ": is a folder, expected a file");
  const std::string tmp = path + ".tmp";
  const auto fail = [&](const std::string& what) {
    std::remove(tmp.c_str());
    throw InputError(path + ": " + what);
  };
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError(path + ": cannot write file");
    out << text;
    out.close();
    if (!out) fail("write failed");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) fail("cannot rename " + tmp + " onto it");
}

const Json& field(const Json& j, const std::string& key, const std::string& where) {
  if (!j.is_object()) throw InputError(where + ": expected an object");
  auto it = j.find(key);
  if (it == j.end()) throw InputError(where + ": missing field '" + key + "'");
  return *it;
}

double number(const Json& j, const std::string& where) {
  if (!j.is_number()) throw InputError(where + ": expected a number");
  const double v = j.get<double>();
  if (!std::isfinite(v)) throw InputError(where + ": not a finite number");
  return v;
}

long long integer(const Json& j, const std::string& where, long long lo, long long hi) {
  const auto refuse = [&]() -> long long {
    throw InputError(where + ": must be an integer in [" + std::to_string(lo) + ", " +
                     std::to_string(hi) + "], got " +
                     j.dump(-1, ' ', false, Json::error_handler_t::replace));
  };
  // Each representation is compared with the bounds in its own type before it is converted.
  if (j.is_number_unsigned()) {
    const auto v = j.get<std::uint64_t>();
    if (hi < 0 || v > static_cast<std::uint64_t>(hi) ||
        (lo > 0 && v < static_cast<std::uint64_t>(lo)))
      return refuse();
    return static_cast<long long>(v);
  }
  if (j.is_number_integer()) {
    const auto v = j.get<std::int64_t>();
    if (v < lo || v > hi) return refuse();
    return static_cast<long long>(v);
  }
  if (j.is_number_float()) {
    const double v = j.get<double>();
    // [lo, hi] as doubles: the bounds used here are far below 2^53, so they are exact.
    if (!std::isfinite(v) || v != std::floor(v) || v < static_cast<double>(lo) ||
        v > static_cast<double>(hi))
      return refuse();
    return static_cast<long long>(v);
  }
  return refuse();
}

Vec vector(const Json& j, const std::string& where, int size) {
  if (!j.is_array()) throw InputError(where + ": expected an array of numbers");
  if (size >= 0 && static_cast<int>(j.size()) != size)
    throw InputError(where + ": expected " + std::to_string(size) + " numbers, got " +
                     std::to_string(j.size()));
  Vec v(j.size());
  for (std::size_t i = 0; i < j.size(); ++i) {
    const Json& e = j[i];
    if (!e.is_number()) throw InputError(where + "[" + std::to_string(i) + "]: expected a number");
    v[static_cast<Eigen::Index>(i)] = e.get<double>();
    if (!std::isfinite(v[static_cast<Eigen::Index>(i)]))
      throw InputError(where + "[" + std::to_string(i) + "]: not a finite number");
  }
  return v;
}

Mat columns(const Json& j, const std::string& where, int rows, int cols) {
  if (!j.is_array()) throw InputError(where + ": expected an array");
  if (cols >= 0 && static_cast<int>(j.size()) != cols)
    throw InputError(where + ": expected " + std::to_string(cols) + " entries, got " +
                     std::to_string(j.size()));
  Mat m(rows, static_cast<Eigen::Index>(j.size()));
  for (std::size_t c = 0; c < j.size(); ++c)
    m.col(static_cast<Eigen::Index>(c)) = vector(j[c], where + "[" + std::to_string(c) + "]", rows);
  return m;
}

Mat matrix(const Json& j, const std::string& where, int rows, int cols) {
  Mat t = columns(j, where, cols, rows);  // each entry is a row
  return t.transpose();
}

Json toJson(const Vec& v) {
  Json a = Json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(v[i]);
  return a;
}

Json columnsToJson(const Mat& m) {
  Json a = Json::array();
  for (Eigen::Index c = 0; c < m.cols(); ++c) a.push_back(toJson(m.col(c)));
  return a;
}

Json rowsToJson(const Mat& m) {
  Json a = Json::array();
  for (Eigen::Index r = 0; r < m.rows(); ++r) a.push_back(toJson(m.row(r).transpose()));
  return a;
}

}  // namespace strm::core::json_io
