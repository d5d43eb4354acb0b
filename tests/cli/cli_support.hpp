// tests/cli: running the real `starling` binary in a fresh temporary directory and reading back
// what it wrote (exit status, stdout, stderr, the results database).
#pragma once

#include "support/temp_dir.hpp"

#include <gtest/gtest.h>
#include <sqlite3.h>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace starling::cli_test {

namespace fs = std::filesystem;

inline fs::path source_dir() { return fs::path(STARLING_SOURCE_DIR); }
inline std::string scenario(const std::string& name) { return (source_dir() / "sumo_scenarios" / name).string(); }

// A fresh directory under the system temp dir, removed with everything in it at scope exit.
using TempDir = testing::TempDir;

inline std::string read_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

inline void write_text(const fs::path& file, const std::string& text) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + file.string());
}

// Every entry under dir (relative paths), to see that a failed command left nothing behind.
inline std::set<std::string> listing(const fs::path& dir) {
  std::set<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) out.insert(fs::relative(e.path(), dir).string());
  return out;
}

struct Result {
  int exit_code = -1;  // -1 when killed by a signal
  std::string out, err;
};

inline std::ostream& operator<<(std::ostream& os, const Result& r) {
  return os << "exit " << r.exit_code << "\n--- stdout ---\n" << r.out << "--- stderr ---\n" << r.err;
}

// A `starling` process started in the background, its stdout and stderr going to files.
struct Child {
  pid_t pid = -1;
  std::string out_file, err_file;
};

// Starts `starling args...` with cwd as working directory and stdin /dev/null; stdout and stderr
// go to out_file and err_file.
inline Child start_starling(const std::vector<std::string>& args, const fs::path& cwd, const std::string& out_file,
                            const std::string& err_file) {
  std::vector<std::string> argv_s{STARLING_BINARY};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    if (::chdir(cwd.c_str()) != 0) ::_exit(126);
    const int in = ::open("/dev/null", O_RDONLY);
    const int o = ::open(out_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int e = ::open(err_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (in < 0 || o < 0 || e < 0) ::_exit(126);
    ::dup2(in, 0);
    ::dup2(o, 1);
    ::dup2(e, 2);
    if (!std::getenv("SUMO_HOME")) ::setenv("SUMO_HOME", "/usr/share/sumo", 1);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  return Child{pid, out_file, err_file};
}

// Waits for a started process; exit_code is -1 when a signal ended it.
inline Result wait_starling(const Child& c) {
  int status = 0;
  while (::waitpid(c.pid, &status, 0) < 0) {
    if (errno != EINTR) throw std::runtime_error("waitpid failed");
  }
  Result r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = read_text(c.out_file);
  r.err = read_text(c.err_file);
  return r;
}

// Runs `starling args...` with cwd as working directory; stdin is /dev/null, stdout and stderr are
// captured through files in a separate temp dir.
inline Result run_starling(const std::vector<std::string>& args, const fs::path& cwd) {
  TempDir io;
  return wait_starling(start_starling(args, cwd, io / "stdout", io / "stderr"));
}

inline std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

inline std::size_t count_of(const std::string& hay, const std::string& needle) {
  std::size_t n = 0;
  for (auto p = hay.find(needle); p != std::string::npos; p = hay.find(needle, p + needle.size())) ++n;
  return n;
}

// Checks that stderr holds exactly one Starling error message: one line of the form
// "starling[ <command>]: error: ...", optionally followed by indented continuation lines
// ("  - problem"). With allow_foreign_prefix, lines before it (SUMO's own diagnostics) are allowed.
inline ::testing::AssertionResult single_error_message(const std::string& err, bool allow_foreign_prefix = false) {
  const auto lines = lines_of(err);
  std::size_t ours = 0, first = lines.size();
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string& l = lines[i];
    if (l.rfind("starling", 0) == 0) {
      ++ours;
      if (first == lines.size()) first = i;
    }
  }
  if (ours != 1) return ::testing::AssertionFailure() << ours << " lines start with 'starling' in stderr:\n" << err;
  const std::string& msg = lines[first];
  const auto colon = msg.find(": error: ");
  if (colon == std::string::npos) return ::testing::AssertionFailure() << "not an error message: " << msg;
  const std::string head = msg.substr(0, colon);  // "starling" or "starling <command>"
  if (head != "starling" && (head.rfind("starling ", 0) != 0 || head.find(' ', 9) != std::string::npos)) {
    return ::testing::AssertionFailure() << "unexpected message head '" << head << "' in: " << msg;
  }
  if (count_of(err, ": error: ") != 1) return ::testing::AssertionFailure() << "': error: ' appears more than once:\n" << err;
  if (!allow_foreign_prefix && first != 0) return ::testing::AssertionFailure() << "lines before our message:\n" << err;
  for (std::size_t i = first + 1; i < lines.size(); ++i) {
    if (lines[i].rfind("  ", 0) != 0) return ::testing::AssertionFailure() << "unexpected line after our message: '" << lines[i] << "'\n" << err;
  }
  return ::testing::AssertionSuccess();
}

// ---- SQLite --------------------------------------------------------------------------------

class Db {
 public:
  explicit Db(const std::string& path) {
    if (sqlite3_open_v2(path.c_str(), &db_, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) {
      throw std::runtime_error("cannot open " + path);
    }
  }
  ~Db() { sqlite3_close(db_); }
  Db(const Db&) = delete;
  Db& operator=(const Db&) = delete;

  // Every row as text cells (NULL -> "NULL"; REAL -> its exact bits in %a form).
  std::vector<std::vector<std::string>> rows(const std::string& sql) const {
    sqlite3_stmt* st = nullptr;
    if (sqlite3_prepare_v2(db_, sql.c_str(), -1, &st, nullptr) != SQLITE_OK) {
      throw std::runtime_error("bad SQL: " + sql + ": " + sqlite3_errmsg(db_));
    }
    std::vector<std::vector<std::string>> out;
    int rc;
    while ((rc = sqlite3_step(st)) == SQLITE_ROW) {
      std::vector<std::string> row;
      for (int c = 0; c < sqlite3_column_count(st); ++c) {
        switch (sqlite3_column_type(st, c)) {
          case SQLITE_NULL: row.emplace_back("NULL"); break;
          case SQLITE_FLOAT: {
            char buf[64];
            std::snprintf(buf, sizeof buf, "%a", sqlite3_column_double(st, c));
            row.emplace_back(buf);
            break;
          }
          default: row.emplace_back(reinterpret_cast<const char*>(sqlite3_column_text(st, c)));
        }
      }
      out.push_back(std::move(row));
    }
    sqlite3_finalize(st);
    if (rc != SQLITE_DONE) throw std::runtime_error("SQL failed: " + sql);
    return out;
  }
  std::string one(const std::string& sql) const {
    const auto r = rows(sql);
    if (r.size() != 1 || r[0].size() != 1) throw std::runtime_error("expected one value from: " + sql);
    return r[0][0];
  }
  double number(const std::string& sql) const {
    sqlite3_stmt* st = nullptr;
    if (sqlite3_prepare_v2(db_, sql.c_str(), -1, &st, nullptr) != SQLITE_OK) throw std::runtime_error("bad SQL: " + sql);
    if (sqlite3_step(st) != SQLITE_ROW) {
      sqlite3_finalize(st);
      throw std::runtime_error("no row: " + sql);
    }
    const double v = sqlite3_column_double(st, 0);
    sqlite3_finalize(st);
    return v;
  }

 private:
  sqlite3* db_ = nullptr;
};

// FNV-1a 64 over the rows, cells separated by 0x1f and rows by 0x1e.
inline std::uint64_t fnv1a(const std::vector<std::vector<std::string>>& rows) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  const auto feed = [&](unsigned char c) {
    h ^= c;
    h *= 0x100000001b3ULL;
  };
  for (const auto& row : rows) {
    for (const auto& cell : row) {
      for (unsigned char c : cell) feed(c);
      feed(0x1f);
    }
    feed(0x1e);
  }
  return h;
}

// ---- fixture -------------------------------------------------------------------------------

// A copy of a committed scenario in a temp dir, to break on purpose. The folder keeps the
// scenario's name (the manifest's `name` must equal it).
inline fs::path copy_scenario(const TempDir& tmp, const std::string& name) {
  const fs::path dst = tmp.path() / name;
  fs::copy(scenario(name), dst, fs::copy_options::recursive);
  return dst;
}

// Replaces the first occurrence of from (which must exist) in file.
inline void replace_in(const fs::path& file, const std::string& from, const std::string& to) {
  std::string text = read_text(file);
  const auto p = text.find(from);
  ASSERT_NE(p, std::string::npos) << from << " not in " << file;
  text.replace(p, from.size(), to);
  write_text(file, text);
}

// The fixture of every CLI test: a fresh working directory for the command, a separate one for
// inputs (broken scenarios, configs), and a database path inside the working directory.
class Cli : public ::testing::Test {
 public:
  TempDir work;  // the command's working directory
  TempDir data;  // broken scenarios and configs live here, outside the working directory
  std::string db = work / "r.sqlite";

  // Runs `starling args...` and checks the one-message, exit-2, no-result contract.
  Result expect_error(std::vector<std::string> args, const std::vector<std::string>& phrases,
                      bool allow_foreign_prefix = false) {
    const auto before = listing(work.path());
    Result r = run_starling(args, work.path());
    EXPECT_EQ(r.exit_code, 2) << r;
    for (const auto& p : phrases) EXPECT_NE(r.err.find(p), std::string::npos) << "stderr lacks '" << p << "'\n" << r;
    EXPECT_TRUE(single_error_message(r.err, allow_foreign_prefix)) << r;
    EXPECT_EQ(r.out, "") << r;
    EXPECT_FALSE(fs::exists(db)) << "a failed command created " << db;
    EXPECT_EQ(listing(work.path()), before) << "a failed command left files in its working directory";
    return r;
  }
  // `starling simulate --scenario S --db DB --horizon 100 extra...`
  std::vector<std::string> simulate(const std::string& scn, std::vector<std::string> extra = {}) {
    std::vector<std::string> a{"simulate", "--scenario", scn, "--db", db, "--horizon", "100", "--quiet"};
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
  }
};

}  // namespace starling::cli_test
