#pragma once
// The checkpoint container (docs/robustness.md): a header (magic, format version, program
// version, case fingerprint, step and time) followed by named binary sections, each with its own
// CRC-32, and a CRC-32 over the whole file. The solvers' state is written by the units that own
// it (fluid_state.hpp, dem/checkpoint.hpp) as sections; this file only knows bytes.
//
// Written atomically: DIR/name.tmp, fsync, rename over DIR/name, fsync of DIR, so the previous
// checkpoint stays complete until the new one is. Read back only after every checksum matches
// and the header agrees with the case being run; otherwise CheckpointError says what differs.
#include <cstdint>
#include <cstring>
#include <map>
#include <span>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace proppant::checkpoint {

struct CheckpointError : std::runtime_error {
  using std::runtime_error::runtime_error;
};
// Writing failed (disk full, unwritable directory); the previous checkpoint is intact.
struct WriteError : CheckpointError {
  using CheckpointError::CheckpointError;
};

inline constexpr std::uint32_t kFormatVersion = 1;

// CRC-32 (IEEE 802.3, reflected, as zlib's crc32), continued from `crc`.
std::uint32_t crc32(const void* data, std::size_t size, std::uint32_t crc = 0);

// What a checkpoint must agree with to be restarted from. `fingerprint` is "key = value" lines
// describing the physics of the case (grid, patches, fluid, lattice, particles); a mismatch is
// reported key by key.
struct Header {
  std::uint32_t format_version = kFormatVersion;
  std::string program_version;
  std::string fingerprint;
  std::int64_t step = 0;
  double time = 0;
};

// A double as text that reads back to the same value (%.17g), for fingerprints and .pvd times.
std::string round_trip_text(double v);

// 64-bit FNV-1a, for the fingerprint's summary of large arrays (the label grid).
std::uint64_t fnv1a(const void* data, std::size_t size, std::uint64_t h = 0xcbf29ce484222325ULL);

class Writer {
 public:
  void add(const std::string& name, const void* data, std::size_t bytes);
  template <class T>
  void add_vector(const std::string& name, const std::vector<T>& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    add(name, v.data(), v.size() * sizeof(T));
  }
  template <class T>
  void add_value(const std::string& name, const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    add(name, &v, sizeof(T));
  }
  void add_string(const std::string& name, const std::string& s) { add(name, s.data(), s.size()); }

  std::vector<std::uint8_t> serialize(const Header& h) const;
  // Atomic write (temporary file, fsync, rename, directory fsync). Throws CheckpointError naming
  // the file and the system's reason (e.g. "No space left on device"); on failure the file at
  // `path` is whatever it was before.
  void write(const std::string& path, const Header& h) const;

 private:
  std::vector<std::pair<std::string, std::vector<std::uint8_t>>> sections_;
};

class Reader {
 public:
  // Parses and verifies (magic, version, lengths, every CRC); `where` names the source in errors.
  static Reader parse(std::span<const std::uint8_t> bytes, const std::string& where);
  static Reader read(const std::string& path);

  const Header& header() const { return header_; }
  // Throws CheckpointError unless version, program version and fingerprint match `expected`,
  // listing each differing fingerprint key with both values.
  void require_compatible(const Header& expected) const;

  bool has(const std::string& name) const { return sections_.count(name) != 0; }
  std::span<const std::uint8_t> section(const std::string& name) const;
  template <class T>
  std::vector<T> vector(const std::string& name, std::size_t expected_count) const {
    static_assert(std::is_trivially_copyable_v<T>);
    auto s = section(name);
    if (s.size() != expected_count * sizeof(T))
      throw CheckpointError(where_ + ": section '" + name + "' has " + std::to_string(s.size()) + " bytes, expected " +
                            std::to_string(expected_count * sizeof(T)));
    std::vector<T> v(expected_count);
    if (!s.empty()) std::memcpy(v.data(), s.data(), s.size());
    return v;
  }
  template <class T>
  std::vector<T> vector_any(const std::string& name) const {
    static_assert(std::is_trivially_copyable_v<T>);
    auto s = section(name);
    if (s.size() % sizeof(T))
      throw CheckpointError(where_ + ": section '" + name + "' size " + std::to_string(s.size()) +
                            " is not a multiple of " + std::to_string(sizeof(T)));
    return vector<T>(name, s.size() / sizeof(T));
  }
  template <class T>
  T value(const std::string& name) const {
    return vector<T>(name, 1)[0];
  }
  std::string string(const std::string& name) const {
    auto s = section(name);
    return std::string(s.begin(), s.end());
  }
  const std::string& where() const { return where_; }

 private:
  std::string where_;
  Header header_;
  std::vector<std::uint8_t> bytes_;
  std::map<std::string, std::pair<std::size_t, std::size_t>> sections_;  // offset, size in bytes_
};

}  // namespace proppant::checkpoint
