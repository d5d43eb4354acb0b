// learn: the integrity envelope of a checkpoint file. A checkpoint is the torch archive (a zip) the
// learner serialises, followed by a 32-byte trailer:
//   bytes 0..15  "STARLING-CKPT-1\n"
//   bytes 16..23 the archive's size in bytes, little-endian uint64
//   bytes 24..31 FNV-1a 64 of the archive's bytes, little-endian uint64
// Before anything is loaded, the trailer's size and checksum are checked against the archive, and
// every record of the archive is checked against the CRC-32 its zip central directory stores
// (torch itself does not check them). A file without the trailer (written before it existed) is
// accepted when it is a whole zip whose every record passes its CRC. Any mismatch is an
// InputError naming the file and what is wrong.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "core/hash.hpp"

namespace starling::learn {

inline constexpr std::string_view kCheckpointTrailerMagic = "STARLING-CKPT-1\n";
inline constexpr std::size_t kCheckpointTrailerSize = 32;

using starling::fnv1a64;  // core/hash.hpp

// The archive bytes followed by their trailer.
std::string seal_checkpoint(std::string archive);

// Empty when every record of the zip archive matches its stored CRC-32 (stored or deflated
// records), else what is wrong ("record 'x/data/3' fails its CRC-32: stored 0x..., computed 0x...").
std::string zip_archive_problem(std::string_view zip);

// Reads `path`, checks the trailer (when present) and every zip record's CRC-32, and returns the
// archive bytes. Throws InputError("checkpoint <path> is corrupt: ...") on any mismatch.
std::string read_verified_checkpoint(const std::string& path);

}  // namespace starling::learn
