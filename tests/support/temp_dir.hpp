// tests/support: the one temporary-directory helper of the tests. A fresh directory under the
// system temp dir (mkdtemp, so parallel test processes never share one), removed with everything
// in it when the helper goes out of scope.
#pragma once

#include <stdlib.h>

#include <filesystem>
#include <stdexcept>
#include <string>
#include <system_error>

namespace starling::testing {

class TempDir {
 public:
  // prefix names the directory, e.g. "starling_cli" -> /tmp/starling_cli_Ab12Cd.
  explicit TempDir(const std::string& prefix = "starling_test") {
    std::string tmpl = (std::filesystem::temp_directory_path() / (prefix + "_XXXXXX")).string();
    if (::mkdtemp(tmpl.data()) == nullptr) throw std::runtime_error("mkdtemp failed for " + tmpl);
    path_ = tmpl;
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  // The path of `name` inside it (nothing is created).
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  std::string operator/(const std::string& name) const { return file(name); }

 private:
  std::filesystem::path path_;
};

}  // namespace starling::testing
