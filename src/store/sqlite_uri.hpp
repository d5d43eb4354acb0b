// store (internal): SQLite URI filenames for opening a store read-only, shared by the report's
// reader and by merge / export. Included only by the store layer's own .cpp files.
#pragma once

#include <cctype>
#include <filesystem>
#include <string>

namespace starling::store_detail {

// "file:<absolute path, percent-encoded>?<query>", e.g. query "mode=ro" or "immutable=1".
inline std::string sqlite_uri(const std::string& path, const char* query) {
  std::string out = "file:";
  for (const unsigned char c : std::filesystem::absolute(path).string()) {
    if (std::isalnum(c) || c == '/' || c == '.' || c == '_' || c == '-' || c == '~') {
      out += static_cast<char>(c);
    } else {
      static const char* hex = "0123456789ABCDEF";
      out += '%';
      out += hex[c >> 4];
      out += hex[c & 15];
    }
  }
  return out + "?" + query;
}

}  // namespace starling::store_detail
