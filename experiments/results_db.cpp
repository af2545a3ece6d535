#include "experiments/results_db.hpp"

#include <sqlite3.h>
#include <zlib.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <stdexcept>

#include "core/json_io.hpp"
#include "core/types.hpp"
#include "experiments/csv.hpp"
#include "experiments/run_folder.hpp"

namespace strm::experiments {

namespace fs = std::filesystem;
using core::InputError;

namespace {

// --- reading a CSV file, plain or gzipped, line by line -----------------------------------------

/// A text file read line by line; zlib reads a gzipped file and a plain one alike.
class LineReader {
 public:
  explicit LineReader(const std::string& path) : path_(path), file_(gzopen(path.c_str(), "rb")) {
    if (file_ == nullptr) throw InputError(sysError(path, "open"));
  }
  ~LineReader() { gzclose(file_); }
  LineReader(const LineReader&) = delete;
  LineReader& operator=(const LineReader&) = delete;

  /// The next line without its newline; false at the end. `complete` is false for a last line
  /// that has no newline (cut by an interrupted write).
  bool next(std::string& line, bool& complete) {
    line.clear();
    char buf[1 << 16];
    while (gzgets(file_, buf, sizeof buf) != nullptr) {
      line += buf;
      if (!line.empty() && line.back() == '\n') {
        line.pop_back();
        if (!line.empty() && line.back() == '\r') line.pop_back();
        complete = true;
        return true;
      }
    }
    int err = Z_OK;
    const char* msg = gzerror(file_, &err);
    if (err != Z_OK && err != Z_STREAM_END)
      throw InputError(path_ + ": cannot read (" + (msg ? msg : "zlib error") + ")");
    complete = false;
    return !line.empty();
  }

 private:
  std::string path_;
  gzFile file_;
};

/// A cell's value as SQLite stores it.
bool isInteger(const std::string& s, long long& out) {
  if (s.empty() || s.size() > 19) return false;
  std::size_t i = s[0] == '-' ? 1 : 0;
  if (i == s.size()) return false;
  for (std::size_t j = i; j < s.size(); ++j)
    if (s[j] < '0' || s[j] > '9') return false;
  errno = 0;
  char* end = nullptr;
  out = std::strtoll(s.c_str(), &end, 10);
  return errno == 0 && *end == '\0';
}

bool isNumber(const std::string& s, double& out) {
  if (s.empty()) return false;
  char* end = nullptr;
  out = std::strtod(s.c_str(), &end);
  return *end == '\0' && end != s.c_str();
}

bool validColumnName(const std::string& name) {
  if (name.empty() || name == "run_id") return false;
  for (std::size_t i = 0; i < name.size(); ++i) {
    const char c = name[i];
    const bool alpha = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
    if (!(alpha || (i > 0 && c >= '0' && c <= '9'))) return false;
  }
  return true;
}

/// A CSV file's header and, per column, whether every non-empty cell is a number / an integer
/// (a first pass over the file).
struct CsvShape {
  std::vector<std::string> header;
  std::vector<bool> numeric, integral;
  long long rows = 0;
};

CsvShape shapeOf(const std::string& path) {
  LineReader in(path);
  CsvShape shape;
  std::string line;
  bool complete = true;
  if (!in.next(line, complete) || !complete) throw InputError(path + ": no header line");
  const auto header = splitCsv(line);
  if (!header || header->empty()) throw InputError(path + ": line 1: not a CSV header");
  std::set<std::string> seen;
  for (const std::string& name : *header)
    if (!validColumnName(name) || !seen.insert(name).second)
      throw InputError(path + ": line 1: column name '" + name +
                       "' is not a name of letters, digits and _ (or is repeated or run_id)");
  shape.header = *header;
  shape.numeric.assign(header->size(), true);
  shape.integral.assign(header->size(), true);
  long long number = 1;
  while (in.next(line, complete)) {
    ++number;
    if (!complete) break;  // cut by an interrupted write: skipped, as a resumed sweep drops it
    const auto cells = splitCsv(line);
    if (!cells || cells->size() != header->size())
      throw InputError(path + ": line " + std::to_string(number) + ": " +
                       (cells ? std::to_string(cells->size()) : std::string("unparsable")) +
                       " cells, the header has " + std::to_string(header->size()));
    for (std::size_t c = 0; c < cells->size(); ++c) {
      const std::string& v = (*cells)[c];
      if (v.empty() || !shape.numeric[c]) continue;
      long long i = 0;
      double d = 0;
      if (!isInteger(v, i)) shape.integral[c] = false;
      if (!isNumber(v, d)) shape.numeric[c] = false;
    }
    ++shape.rows;
  }
  return shape;
}

// --- SQLite -------------------------------------------------------------------------------------

class Db {
 public:
  explicit Db(const std::string& path) : path_(path) {
    if (sqlite3_open_v2(path.c_str(), &db_, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, nullptr) !=
        SQLITE_OK) {
      const std::string msg = db_ ? sqlite3_errmsg(db_) : "out of memory";
      sqlite3_close(db_);
      throw InputError(path + ": cannot open the database (" + msg + ")");
    }
    sqlite3_busy_timeout(db_, 10000);
  }
  ~Db() { sqlite3_close(db_); }
  Db(const Db&) = delete;
  Db& operator=(const Db&) = delete;

  void exec(const std::string& sql) {
    char* err = nullptr;
    if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &err) != SQLITE_OK) {
      const std::string msg = err ? err : sqlite3_errmsg(db_);
      sqlite3_free(err);
      fail(msg);
    }
  }
  [[noreturn]] void fail(const std::string& msg) const { throw InputError(path_ + ": " + msg); }
  sqlite3* get() const { return db_; }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  sqlite3* db_ = nullptr;
};

class Statement {
 public:
  Statement(Db& db, const std::string& sql) : db_(db) {
    if (sqlite3_prepare_v2(db.get(), sql.c_str(), -1, &st_, nullptr) != SQLITE_OK)
      db.fail(sqlite3_errmsg(db.get()));
  }
  ~Statement() { sqlite3_finalize(st_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  void text(int i, const std::string& s) {
    sqlite3_bind_text(st_, i, s.data(), static_cast<int>(s.size()), SQLITE_TRANSIENT);
  }
  void integer(int i, long long v) { sqlite3_bind_int64(st_, i, v); }
  void real(int i, double v) { sqlite3_bind_double(st_, i, v); }
  void null(int i) { sqlite3_bind_null(st_, i); }
  /// Runs the statement; true while it yields rows.
  bool step() {
    const int rc = sqlite3_step(st_);
    if (rc == SQLITE_ROW) return true;
    if (rc != SQLITE_DONE) db_.fail(sqlite3_errmsg(db_.get()));
    return false;
  }
  void reset() {
    sqlite3_reset(st_);
    sqlite3_clear_bindings(st_);
  }
  long long columnInt(int i) const { return sqlite3_column_int64(st_, i); }
  std::string columnText(int i) const {
    const unsigned char* t = sqlite3_column_text(st_, i);
    return t ? reinterpret_cast<const char*>(t) : "";
  }

 private:
  Db& db_;
  sqlite3_stmt* st_ = nullptr;
};

std::string quoted(const std::string& name) { return "\"" + name + "\""; }

std::set<std::string> tableColumns(Db& db, const std::string& table) {
  Statement st(db, "PRAGMA table_info(" + quoted(table) + ")");
  std::set<std::string> out;
  while (st.step()) out.insert(st.columnText(1));
  return out;
}

/// Creates strm's tables when missing; refuses a database whose runs table is another's.
void prepareSchema(Db& db) {
  // The first statement on a file that is not SQLite fails with "file is not a database".
  db.exec(
      "CREATE TABLE IF NOT EXISTS runs (run_id INTEGER PRIMARY KEY, folder TEXT NOT NULL, "
      "name TEXT, scenario TEXT, shard TEXT, schema_version INTEGER, trials INTEGER, "
      "cycles INTEGER, imported TEXT, fingerprint TEXT NOT NULL, meta_json TEXT NOT NULL, "
      "trials_columns TEXT NOT NULL, cycles_columns TEXT NOT NULL)");
  const std::set<std::string> runs = tableColumns(db, "runs");
  for (const char* c :
       {"run_id", "folder", "fingerprint", "meta_json", "trials_columns", "cycles_columns"})
    if (!runs.count(c))
      db.fail(std::string("its runs table is not strm's (no column ") + c +
              "); use another database file");
  db.exec("CREATE TABLE IF NOT EXISTS trials (run_id INTEGER NOT NULL REFERENCES runs(run_id))");
  db.exec("CREATE TABLE IF NOT EXISTS cycles (run_id INTEGER NOT NULL REFERENCES runs(run_id))");
  db.exec("CREATE INDEX IF NOT EXISTS trials_run ON trials(run_id)");
  db.exec("CREATE INDEX IF NOT EXISTS cycles_run ON cycles(run_id)");
}

/// Adds the columns of `header` that `table` lacks (untyped: the values keep the type bound).
void addColumns(Db& db, const std::string& table, const std::vector<std::string>& header) {
  const std::set<std::string> have = tableColumns(db, table);
  for (const std::string& c : header)
    if (!have.count(c)) db.exec("ALTER TABLE " + quoted(table) + " ADD COLUMN " + quoted(c));
}

/// Inserts the rows of a CSV file (its shape found by shapeOf) into `table`.
long long insertCsv(Db& db, const std::string& table, const std::string& path,
                    const CsvShape& shape, long long run_id) {
  addColumns(db, table, shape.header);
  std::string cols = "run_id", marks = "?";
  for (const std::string& c : shape.header) {
    cols.append(",").append(quoted(c));
    marks.append(",?");
  }
  Statement insert(db, "INSERT INTO " + quoted(table) + " (" + cols + ") VALUES (" + marks + ")");
  LineReader in(path);
  std::string line;
  bool complete = true;
  in.next(line, complete);  // the header
  long long rows = 0;
  while (rows < shape.rows && in.next(line, complete) && complete) {
    const std::vector<std::string> cells = splitCsv(line).value();
    insert.integer(1, run_id);
    for (std::size_t c = 0; c < cells.size(); ++c) {
      const int at = static_cast<int>(c) + 2;
      const std::string& v = cells[c];
      long long i = 0;
      double d = 0;
      if (!shape.numeric[c])
        insert.text(at, v);
      else if (v.empty())
        insert.null(at);
      else if (shape.integral[c] && isInteger(v, i))
        insert.integer(at, i);
      else if (isNumber(v, d) && !std::isnan(d))
        insert.real(at, d);
      else
        insert.null(at);
    }
    insert.step();
    insert.reset();
    ++rows;
  }
  return rows;
}

/// A run folder checked before anything is written.
struct FolderToImport {
  std::string given;   ///< as named on the command line (for messages)
  std::string folder;  ///< absolute
  std::string trials_csv, cycles_csv;
  CsvShape trials, cycles;
  std::string meta_text, fingerprint, name, scenario, shard;
  long long schema_version = 0;
};

FolderToImport readFolder(const std::string& folder) {
  if (!fs::is_directory(folder)) throw InputError(folder + ": not a folder");
  FolderToImport f;
  f.given = folder;
  f.folder = fs::absolute(folder).lexically_normal().string();
  if (!f.folder.empty() && f.folder.back() == '/' && f.folder.size() > 1) f.folder.pop_back();
  const std::string meta_path = folder + "/meta.json";
  if (!fs::is_regular_file(meta_path))
    throw InputError(folder + ": no meta.json (not a run folder)");
  if (const long pid = lockHolder(folder))
    throw InputError(folder + ": still being written (pid " + std::to_string(pid) + ")");
  f.meta_text = core::json_io::readFile(meta_path);
  const core::json_io::Json meta = core::json_io::parse(f.meta_text, meta_path);
  if (!meta.is_object() || !meta.contains("fingerprint"))
    throw InputError(meta_path + ": no fingerprint (not a meta.json strm wrote)");
  f.fingerprint = meta["fingerprint"].dump();
  if (meta.contains("spec") && meta["spec"].is_object()) {
    f.name = meta["spec"].value("name", "");
    f.scenario = meta["spec"].value("scenario", "");
  }
  if (meta.contains("shard") && meta["shard"].is_object())
    f.shard = std::to_string(meta["shard"].value("index", 0)) + "/" +
              std::to_string(meta["shard"].value("count", 1));
  f.schema_version =
      meta["fingerprint"].is_object() ? meta["fingerprint"].value("schema_version", 0LL) : 0LL;
  f.trials_csv = folder + "/trials.csv";
  if (!fs::is_regular_file(f.trials_csv)) throw InputError(f.trials_csv + ": missing");
  f.cycles_csv = folder + "/cycles.csv";
  if (!fs::is_regular_file(f.cycles_csv)) f.cycles_csv += ".gz";
  if (!fs::is_regular_file(f.cycles_csv))
    throw InputError(folder + ": neither cycles.csv nor cycles.csv.gz");
  f.trials = shapeOf(f.trials_csv);
  f.cycles = shapeOf(f.cycles_csv);
  return f;
}

std::string nowUtc() {
  const std::time_t t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

}  // namespace

std::vector<DbImport> importRunFolders(const std::string& db_path,
                                       const std::vector<std::string>& folders) {
  if (folders.empty()) throw InputError("no run folder given");
  if (fs::is_directory(db_path)) throw InputError(db_path + ": a folder, not a database file");
  // Every folder is read and checked before the database is touched.
  std::vector<FolderToImport> parts;
  for (const std::string& f : folders) parts.push_back(readFolder(f));
  const bool existed = fs::exists(db_path);
  std::optional<Db> db;
  try {
    db.emplace(db_path);
    db->exec("BEGIN IMMEDIATE");
    prepareSchema(*db);
  } catch (const InputError&) {
    db.reset();
    if (!existed) fs::remove(db_path);  // a refused new database leaves no file behind
    throw;
  }
  std::vector<DbImport> out;
  try {
    Statement same(*db, "SELECT run_id, folder, imported FROM runs WHERE meta_json = ?");
    Statement add(*db,
                  "INSERT INTO runs (folder, name, scenario, shard, schema_version, trials, "
                  "cycles, imported, fingerprint, meta_json, trials_columns, cycles_columns) "
                  "VALUES (?,?,?,?,?,?,?,?,?,?,?,?)");
    const std::string now = nowUtc();
    for (const FolderToImport& p : parts) {
      same.text(1, p.meta_text);
      if (same.step())
        throw InputError(p.given + ": already in " + db_path + " (run " +
                         std::to_string(same.columnInt(0)) + ", from " + same.columnText(1) +
                         (same.columnText(2).empty() ? "" : ", imported " + same.columnText(2)) +
                         ")");
      same.reset();
      add.text(1, p.folder);
      add.text(2, p.name);
      add.text(3, p.scenario);
      add.text(4, p.shard);
      add.integer(5, p.schema_version);
      add.integer(6, p.trials.rows);
      add.integer(7, p.cycles.rows);
      add.text(8, now);
      add.text(9, p.fingerprint);
      add.text(10, p.meta_text);
      add.text(11, csvHeader(p.trials.header));
      add.text(12, csvHeader(p.cycles.header));
      add.step();
      add.reset();
      DbImport r;
      r.folder = p.folder;
      r.run_id = sqlite3_last_insert_rowid(db->get());
      r.trials = insertCsv(*db, "trials", p.trials_csv, p.trials, r.run_id);
      r.cycles = insertCsv(*db, "cycles", p.cycles_csv, p.cycles, r.run_id);
      out.push_back(r);
    }
    db->exec("COMMIT");
  } catch (...) {
    sqlite3_exec(db->get(), "ROLLBACK", nullptr, nullptr, nullptr);
    db.reset();
    if (!existed) fs::remove(db_path);
    throw;
  }
  return out;
}

}  // namespace strm::experiments
