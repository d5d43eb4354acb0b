// learn: checkpoint integrity (see checkpoint_file.hpp): the trailer and a zip reader that walks
// the central directory and recomputes every record's CRC-32 (inflating deflated records).
#include "learn/checkpoint_file.hpp"

#include "core/errors.hpp"

#include <zlib.h>

#include <cstdio>
#include <fstream>
#include <iterator>
#include <sstream>
#include <vector>

namespace starling::learn {

namespace {

std::uint64_t le(std::string_view b, std::size_t at, int n) {
  std::uint64_t v = 0;
  for (int k = n - 1; k >= 0; --k) v = (v << 8) | static_cast<unsigned char>(b[at + static_cast<std::size_t>(k)]);
  return v;
}

void put_le64(std::string& out, std::uint64_t v) {
  for (int k = 0; k < 8; ++k) out.push_back(static_cast<char>((v >> (8 * k)) & 0xff));
}

std::string hex(std::uint64_t v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "0x%08llx", static_cast<unsigned long long>(v));
  return buf;
}

std::uint32_t crc32_of(const unsigned char* data, std::size_t n) {
  uLong crc = ::crc32(0L, Z_NULL, 0);
  while (n > 0) {
    const uInt chunk = n > (1u << 30) ? (1u << 30) : static_cast<uInt>(n);
    crc = ::crc32(crc, data, chunk);
    data += chunk;
    n -= chunk;
  }
  return static_cast<std::uint32_t>(crc);
}

// Inflates a raw deflate stream of exactly `expected` output bytes; false when it is not one.
bool inflate_raw(std::string_view in, std::size_t expected, std::vector<unsigned char>& out) {
  out.assign(expected, 0);
  z_stream zs{};
  if (inflateInit2(&zs, -MAX_WBITS) != Z_OK) return false;
  zs.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(in.data()));
  zs.avail_in = static_cast<uInt>(in.size());
  unsigned char spare = 0;
  zs.next_out = expected ? out.data() : &spare;
  zs.avail_out = expected ? static_cast<uInt>(expected) : 1;
  const int rc = inflate(&zs, Z_FINISH);
  const bool ok = rc == Z_STREAM_END && zs.total_out == expected;
  inflateEnd(&zs);
  return ok;
}

}  // namespace

std::string seal_checkpoint(std::string archive) {
  const std::uint64_t size = archive.size(), sum = fnv1a64(archive);
  archive.append(kCheckpointTrailerMagic);
  put_le64(archive, size);
  put_le64(archive, sum);
  return archive;
}

std::string zip_archive_problem(std::string_view z) {
  const std::size_t n = z.size();
  if (n < 22) return "too short to be a torch archive (" + std::to_string(n) + " bytes)";
  // End of central directory: the last signature whose comment runs exactly to the end.
  std::size_t eocd = std::string_view::npos;
  const std::size_t lowest = n - 22 > 65535 ? n - 22 - 65535 : 0;
  for (std::size_t p = n - 22 + 1; p-- > lowest;) {
    if (le(z, p, 4) == 0x06054b50 && p + 22 + le(z, p + 20, 2) == n) {
      eocd = p;
      break;
    }
  }
  if (eocd == std::string_view::npos) return "no zip end-of-central-directory record (not a whole torch archive)";
  std::uint64_t entries = le(z, eocd + 10, 2), cd_size = le(z, eocd + 12, 4), cd_off = le(z, eocd + 16, 4);
  if (le(z, eocd + 4, 2) != 0 || le(z, eocd + 6, 2) != 0 || le(z, eocd + 8, 2) != entries) {
    return "its zip end-of-central-directory record is damaged (multi-disk fields or entry counts disagree)";
  }
  if (entries == 0xffff || cd_size == 0xffffffff || cd_off == 0xffffffff) {
    if (eocd < 20 || le(z, eocd - 20, 4) != 0x07064b50) return "its zip64 end-of-central-directory locator is missing";
    const std::uint64_t z64 = le(z, eocd - 20 + 8, 8);
    if (z64 + 56 > eocd - 20 || le(z, z64, 4) != 0x06064b50) return "its zip64 end-of-central-directory record is damaged";
    entries = le(z, z64 + 32, 8);
    cd_size = le(z, z64 + 40, 8);
    cd_off = le(z, z64 + 48, 8);
  }
  if (cd_off > n || cd_size > n - cd_off) return "its zip central directory lies outside the file";
  if (entries == 0) return "the torch archive holds no records";
  std::size_t p = cd_off;
  const std::size_t cd_end = cd_off + cd_size;
  std::vector<unsigned char> inflated;
  for (std::uint64_t e = 0; e < entries; ++e) {
    if (p + 46 > cd_end || le(z, p, 4) != 0x02014b50) {
      return "its zip central directory is damaged at entry " + std::to_string(e) + " of " + std::to_string(entries);
    }
    const std::uint64_t method = le(z, p + 10, 2), crc = le(z, p + 16, 4);
    std::uint64_t csize = le(z, p + 20, 4), usize = le(z, p + 24, 4), lho = le(z, p + 42, 4);
    const std::size_t nlen = le(z, p + 28, 2), xlen = le(z, p + 30, 2), clen = le(z, p + 32, 2);
    if (p + 46 + nlen + xlen + clen > cd_end) return "its zip central directory is damaged at entry " + std::to_string(e);
    const std::string_view name = z.substr(p + 46, nlen);
    if (usize == 0xffffffff || csize == 0xffffffff || lho == 0xffffffff) {  // zip64 extra field
      bool found = false;
      for (std::size_t x = p + 46 + nlen; x + 4 <= p + 46 + nlen + xlen;) {
        const std::uint64_t id = le(z, x, 2), len = le(z, x + 2, 2);
        if (x + 4 + len > p + 46 + nlen + xlen) break;
        if (id == 1) {
          std::size_t q = x + 4;
          const auto take = [&](std::uint64_t& v) {
            if (v == 0xffffffff && q + 8 <= x + 4 + len) {
              v = le(z, q, 8);
              q += 8;
            }
          };
          take(usize);
          take(csize);
          take(lho);
          found = true;
          break;
        }
        x += 4 + len;
      }
      if (!found) return "record '" + std::string(name) + "' lacks its zip64 sizes";
    }
    if (lho + 30 > cd_off || le(z, lho, 4) != 0x04034b50) return "record '" + std::string(name) + "' has a damaged local header";
    const std::size_t lnlen = le(z, lho + 26, 2), lxlen = le(z, lho + 28, 2);
    const std::uint64_t data = lho + 30 + lnlen + lxlen;
    if (data > cd_off || csize > cd_off - data) return "record '" + std::string(name) + "' runs past the records";
    if (z.substr(lho + 30, lnlen) != name) {
      return "record '" + std::string(name) + "' has another name in its local header ('" +
             std::string(z.substr(lho + 30, lnlen)) + "')";
    }
    const std::string_view body = z.substr(data, csize);
    std::uint32_t computed = 0;
    if (method == 0) {
      if (csize != usize) return "record '" + std::string(name) + "' is stored with two different sizes";
      computed = crc32_of(reinterpret_cast<const unsigned char*>(body.data()), body.size());
    } else if (method == 8) {
      if (!inflate_raw(body, usize, inflated)) return "record '" + std::string(name) + "' does not inflate to its stored size";
      computed = crc32_of(inflated.data(), inflated.size());
    } else {
      return "record '" + std::string(name) + "' uses zip method " + std::to_string(method) + " (only stored and deflated are written)";
    }
    if (computed != crc) {
      return "record '" + std::string(name) + "' fails its CRC-32 (stored " + hex(crc) + ", computed " + hex(computed) + ")";
    }
    p += 46 + nlen + xlen + clen;
  }
  if (p != cd_end) return "its zip central directory holds more than its entry count says";
  return "";
}

std::string read_verified_checkpoint(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("checkpoint " + path + " cannot be read");
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw InputError("checkpoint " + path + " cannot be read");
  const auto corrupt = [&](const std::string& what) {
    throw InputError("checkpoint " + path + " is corrupt: " + what + "; it cannot be used (train again, or resume from an intact copy)");
  };
  const std::size_t t = kCheckpointTrailerSize;
  if (bytes.size() >= t && std::string_view(bytes).substr(bytes.size() - t, kCheckpointTrailerMagic.size()) == kCheckpointTrailerMagic) {
    const std::uint64_t size = le(bytes, bytes.size() - 16, 8), stored = le(bytes, bytes.size() - 8, 8);
    if (size != bytes.size() - t) {
      corrupt("its trailer records " + std::to_string(size) + " archive bytes but the file holds " +
              std::to_string(bytes.size() - t) + " (truncated or extended)");
    }
    bytes.resize(bytes.size() - t);
    const std::uint64_t computed = fnv1a64(bytes);
    if (computed != stored) {
      char buf[96];
      std::snprintf(buf, sizeof buf, "stored 0x%016llx, computed 0x%016llx", static_cast<unsigned long long>(stored),
                    static_cast<unsigned long long>(computed));
      corrupt(std::string("its FNV-1a checksum does not match its contents (") + buf + ")");
    }
  } else if (bytes.size() < 4 || bytes.compare(0, 4, "PK\x03\x04") != 0) {
    throw InputError("checkpoint " + path + " is not a Starling checkpoint (no integrity trailer and no torch archive); "
                     "pass a file written by `starling train`");
  }
  // A trailer-less file is an older checkpoint: the zip's own CRCs are all it has.
  const std::string problem = zip_archive_problem(bytes);
  if (!problem.empty()) corrupt(problem);
  return bytes;
}

}  // namespace starling::learn
