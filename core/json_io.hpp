#pragma once
// Small helpers to read JSON into Eigen values with errors that name the field.
#include <nlohmann/json.hpp>
#include <string>

#include "core/types.hpp"

namespace strm::core::json_io {

using Json = nlohmann::json;

/// Parses text; a syntax error, or a key repeated within one object, becomes an InputError
/// naming `where`.
Json parse(const std::string& text, const std::string& where);
/// Reads a whole file; a missing file, a folder or an unreadable file becomes an InputError.
std::string readFile(const std::string& path);
/// Writes text to a file atomically (temp file + rename); throws InputError on failure and then
/// leaves neither the temp file nor a partial `path` behind.
void writeFile(const std::string& path, const std::string& text);

/// The member `key` of object `j`, or an InputError "where: missing field 'key'".
const Json& field(const Json& j, const std::string& key, const std::string& where);
double number(const Json& j, const std::string& where);  ///< finite number
/// An integral number in [lo, hi], checked before any conversion: a value out of range, a
/// non-integer (2.5) or a non-number is an InputError "where: must be an integer in [lo, hi],
/// got <the JSON text>". Floats with an integral value (3.0, 1e3) are accepted.
long long integer(const Json& j, const std::string& where, long long lo, long long hi);
Vec vector(const Json& j, const std::string& where,
           int size);  ///< array of `size` finite numbers (-1: any)
/// Array of `cols` arrays of `rows` finite numbers, as a rows x cols matrix (column per entry).
Mat columns(const Json& j, const std::string& where, int rows, int cols = -1);
/// Symmetric square matrix given as an array of rows.
Mat matrix(const Json& j, const std::string& where, int rows, int cols);
Json toJson(const Vec& v);
Json columnsToJson(const Mat& m);  ///< array of columns
Json rowsToJson(const Mat& m);     ///< array of rows

}  // namespace strm::core::json_io
