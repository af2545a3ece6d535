#include "core/json_io.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace strm::core::json_io {

Json parse(const std::string& text, const std::string& where) {
  try {
    return Json::parse(text);
  } catch (const Json::exception& e) {  // parse_error, or out_of_range for 1e999
    std::string msg = e.what();
    if (auto pos = msg.find("] "); pos != std::string::npos) msg = msg.substr(pos + 2);
    throw InputError(where + ": invalid JSON: " + msg);
  }
}

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open file");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void writeFile(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError(path + ": cannot write file");
    out << text;
    if (!out) throw InputError(path + ": write failed");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0)
    throw InputError(path + ": cannot rename " + tmp);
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

int integer(const Json& j, const std::string& where) {
  if (!j.is_number_integer() && !(j.is_number() && std::floor(j.get<double>()) == j.get<double>()))
    throw InputError(where + ": expected an integer");
  return j.get<int>();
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
