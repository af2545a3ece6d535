#include "experiments/csv.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>

#include "core/types.hpp"

namespace strm::experiments {

namespace fs = std::filesystem;
using core::InputError;

std::string csvNumber(double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  if (std::isnan(v)) return "nan";
  char buf[64];
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, end);
}

std::string csvQuoted(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

// --- rows ---------------------------------------------------------------------------------------

void CsvRow::separate() {
  if (!empty_) text_ += ',';
  empty_ = false;
}

CsvRow& CsvRow::text(const std::string& s) { return cell(csvQuoted(s)); }
CsvRow& CsvRow::number(double v) { return cell(csvNumber(v)); }
CsvRow& CsvRow::integer(long long v) { return cell(std::to_string(v)); }
CsvRow& CsvRow::flag(bool v) { return cell(v ? "1" : "0"); }

CsvRow& CsvRow::cell(std::string_view cell) {
  separate();
  text_ += cell;
  return *this;
}

std::optional<std::vector<std::string>> splitCsv(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  bool quoted = false, was_quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        cell += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        cell += c;
      }
    } else if (c == '"' && cell.empty() && !was_quoted) {
      quoted = was_quoted = true;
    } else if (c == ',') {
      out.push_back(std::move(cell));
      cell.clear();
      was_quoted = false;
    } else {
      cell += c;
    }
  }
  if (quoted) return std::nullopt;
  out.push_back(std::move(cell));
  return out;
}

// --- durable writes -----------------------------------------------------------------------------

std::string sysError(const std::string& path, const std::string& what) {
  return path + ": " + what + " failed (" + std::strerror(errno) + ")";
}

namespace {

void writeAll(int fd, const std::string& text, const std::string& path) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw InputError(sysError(path, "write"));
    done += static_cast<std::size_t>(n);
  }
}

void syncFolder(const std::string& path) {
  const std::string dir = fs::path(path).parent_path().string();
  const int fd = ::open(dir.empty() ? "." : dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) throw InputError(sysError(dir, "opening the folder"));
  const int rc = ::fsync(fd);
  ::close(fd);
  if (rc != 0) throw InputError(sysError(dir, "fsync"));
}

/// SIGINT and SIGTERM held for the lifetime of the object (delivered when it ends).
class SignalHold {
 public:
  SignalHold() {
    sigset_t set;
    sigemptyset(&set);
    sigaddset(&set, SIGINT);
    sigaddset(&set, SIGTERM);
    pthread_sigmask(SIG_BLOCK, &set, &old_);
  }
  ~SignalHold() { pthread_sigmask(SIG_SETMASK, &old_, nullptr); }

 private:
  sigset_t old_;
};

/// A file open for appending, with the length it had when opened.
struct OpenAppend {
  std::string path;
  int fd = -1;
  off_t length = 0;
};

}  // namespace

void writeFileDurably(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw InputError(sysError(tmp, "creating"));
  try {
    writeAll(fd, text, path);
    if (::fsync(fd) != 0) throw InputError(sysError(path, "fsync"));
  } catch (...) {
    ::close(fd);
    ::unlink(tmp.c_str());
    throw;
  }
  if (::close(fd) != 0) {
    const std::string msg = sysError(path, "close");
    ::unlink(tmp.c_str());
    throw InputError(msg);
  }
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string msg = sysError(path, "rename from " + tmp);
    ::unlink(tmp.c_str());
    throw InputError(msg);
  }
  syncFolder(path);
}

void appendDurably(const std::vector<std::pair<std::string, std::string>>& appends) {
  SignalHold hold;
  std::vector<OpenAppend> files;
  const auto closeAll = [&] {
    for (const OpenAppend& f : files) ::close(f.fd);
  };
  for (const auto& [path, text] : appends) {
    const int fd = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
    if (fd < 0) {
      const std::string msg = sysError(path, "opening");
      closeAll();
      throw InputError(msg);
    }
    struct stat st {};
    ::fstat(fd, &st);
    files.push_back({path, fd, st.st_size});
  }
  try {
    // In the order given: a caller that appends a trial's cycles before its row knows the trial
    // is finished exactly when its row is there.
    for (std::size_t i = 0; i < files.size(); ++i) {
      writeAll(files[i].fd, appends[i].second, files[i].path);
      if (::fsync(files[i].fd) != 0) throw InputError(sysError(files[i].path, "fsync"));
    }
  } catch (...) {
    // No partial row stays behind: every file back to where this append began.
    for (const OpenAppend& f : files)
      if (::ftruncate(f.fd, f.length) == 0) ::fsync(f.fd);
    closeAll();
    throw;
  }
  std::string first_error;
  for (const OpenAppend& f : files)
    if (::close(f.fd) != 0 && first_error.empty()) first_error = sysError(f.path, "close");
  if (!first_error.empty()) throw InputError(first_error);
}

CsvFile::CsvFile(std::string path, const std::string& header, bool append)
    : path_(std::move(path)) {
  std::error_code ec;
  if (!append)
    writeFileDurably(path_, header + "\n");
  else if (!fs::exists(path_, ec))
    writeFileDurably(path_, "");
}

void CsvFile::append(const std::string& rows) const { appendDurably({{path_, rows}}); }

}  // namespace strm::experiments
