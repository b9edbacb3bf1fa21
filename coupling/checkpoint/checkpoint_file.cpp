#include "coupling/checkpoint/checkpoint_file.hpp"

#include <array>
#include <cerrno>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fcntl.h>
#include <unistd.h>

namespace proppant::checkpoint {

namespace {

// Layout (little-endian, docs/robustness.md):
//   "PPCKPT\r\n"  u32 format_version  u64 file_size
//   str program_version  str fingerprint  i64 step  f64 time  u32 n_sections
//   n x { str name  u64 size  u32 crc32(data)  data }
//   u32 crc32(everything before)
// str = u32 length + bytes. The "\r\n" in the magic catches a text-mode copy.
constexpr char kMagic[8] = {'P', 'P', 'C', 'K', 'P', 'T', '\r', '\n'};

std::array<std::uint32_t, 256> make_table() {
  std::array<std::uint32_t, 256> t{};
  for (std::uint32_t i = 0; i < 256; ++i) {
    std::uint32_t c = i;
    for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
    t[i] = c;
  }
  return t;
}

template <class T>
void put(std::vector<std::uint8_t>& out, const T& v) {
  const auto* p = reinterpret_cast<const std::uint8_t*>(&v);
  out.insert(out.end(), p, p + sizeof(T));
}
void put_str(std::vector<std::uint8_t>& out, const std::string& s) {
  put(out, std::uint32_t(s.size()));
  out.insert(out.end(), s.begin(), s.end());
}

struct Cursor {
  std::span<const std::uint8_t> b;
  std::size_t pos = 0;
  const std::string& where;
  void need(std::size_t n, const char* what) const {
    if (n > b.size() - pos)
      throw CheckpointError(where + ": truncated or malformed checkpoint (" + what + " runs past the end)");
  }
  template <class T>
  T get(const char* what) {
    need(sizeof(T), what);
    T v;
    std::memcpy(&v, b.data() + pos, sizeof(T));
    pos += sizeof(T);
    return v;
  }
  std::string str(const char* what) {
    const auto n = get<std::uint32_t>(what);
    need(n, what);
    std::string s(reinterpret_cast<const char*>(b.data() + pos), n);
    pos += n;
    return s;
  }
};

std::string sys_error(const std::string& what, const std::string& path) {
  return "cannot " + what + " " + path + ": " + std::strerror(errno);
}

}  // namespace

std::string round_trip_text(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

std::uint32_t crc32(const void* data, std::size_t size, std::uint32_t crc) {
  static const auto table = make_table();
  const auto* p = static_cast<const std::uint8_t*>(data);
  crc = ~crc;
  for (std::size_t i = 0; i < size; ++i) crc = table[(crc ^ p[i]) & 0xFF] ^ (crc >> 8);
  return ~crc;
}

std::uint64_t fnv1a(const void* data, std::size_t size, std::uint64_t h) {
  const auto* p = static_cast<const std::uint8_t*>(data);
  for (std::size_t i = 0; i < size; ++i) h = (h ^ p[i]) * 0x100000001b3ULL;
  return h;
}

void Writer::add(const std::string& name, const void* data, std::size_t bytes) {
  for (const auto& s : sections_)
    if (s.first == name) throw std::logic_error("checkpoint: section '" + name + "' added twice");
  const auto* p = static_cast<const std::uint8_t*>(data);
  sections_.emplace_back(name, std::vector<std::uint8_t>(p, p + bytes));
}

std::vector<std::uint8_t> Writer::serialize(const Header& h) const {
  std::vector<std::uint8_t> out(kMagic, kMagic + 8);
  put(out, h.format_version);
  const std::size_t size_at = out.size();
  put(out, std::uint64_t(0));
  put_str(out, h.program_version);
  put_str(out, h.fingerprint);
  put(out, h.step);
  put(out, h.time);
  put(out, std::uint32_t(sections_.size()));
  for (const auto& [name, data] : sections_) {
    put_str(out, name);
    put(out, std::uint64_t(data.size()));
    put(out, crc32(data.data(), data.size()));
    out.insert(out.end(), data.begin(), data.end());
  }
  const std::uint64_t total = out.size() + sizeof(std::uint32_t);
  std::memcpy(out.data() + size_at, &total, sizeof total);
  put(out, crc32(out.data(), out.size()));
  return out;
}

void Writer::write(const std::string& path, const Header& h) const {
  namespace fs = std::filesystem;
  const std::vector<std::uint8_t> bytes = serialize(h);
  const std::string tmp = path + ".tmp";
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw WriteError(sys_error("create", tmp));
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t w = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) {
      if (w == 0) errno = ENOSPC;
      const std::string msg = sys_error("write", tmp);
      ::close(fd);
      ::unlink(tmp.c_str());
      throw WriteError(msg + " (" + std::to_string(done) + " of " + std::to_string(bytes.size()) +
                            " bytes written; the previous checkpoint " + path + " is untouched)");
    }
    done += std::size_t(w);
  }
  if (::fsync(fd) != 0) {
    const std::string msg = sys_error("fsync", tmp);
    ::close(fd);
    ::unlink(tmp.c_str());
    throw WriteError(msg);
  }
  if (::close(fd) != 0) {
    const std::string msg = sys_error("close", tmp);
    ::unlink(tmp.c_str());
    throw WriteError(msg);
  }
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string msg = sys_error("rename " + tmp + " to", path);
    ::unlink(tmp.c_str());
    throw WriteError(msg);
  }
  // The rename is durable only once the directory entry is on disk.
  const std::string dir = fs::path(path).has_parent_path() ? fs::path(path).parent_path().string() : ".";
  const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd >= 0) {
    ::fsync(dfd);
    ::close(dfd);
  }
}

Reader Reader::parse(std::span<const std::uint8_t> b, const std::string& where) {
  Reader r;
  r.where_ = where;
  constexpr std::size_t kMin = 8 + 4 + 8;
  if (b.size() < kMin || std::memcmp(b.data(), kMagic, 8) != 0)
    throw CheckpointError(where + ": not a proppant checkpoint (no PPCKPT header)");
  Cursor c{b, 8, where};
  r.header_.format_version = c.get<std::uint32_t>("format version");
  if (r.header_.format_version != kFormatVersion)
    throw CheckpointError(where + ": checkpoint format version " + std::to_string(r.header_.format_version) +
                          ", this program reads version " + std::to_string(kFormatVersion));
  const auto total = c.get<std::uint64_t>("file size");
  if (total != b.size())
    throw CheckpointError(where + ": truncated or extended checkpoint: " + std::to_string(b.size()) +
                          " bytes, the header says " + std::to_string(total));
  std::uint32_t stored;
  std::memcpy(&stored, b.data() + b.size() - 4, 4);
  if (crc32(b.data(), b.size() - 4) != stored)
    throw CheckpointError(where + ": corrupted checkpoint: file checksum does not match");
  const std::span<const std::uint8_t> body = b.first(b.size() - 4);
  Cursor d{body, c.pos, where};
  r.header_.program_version = d.str("program version");
  r.header_.fingerprint = d.str("case fingerprint");
  r.header_.step = d.get<std::int64_t>("step");
  r.header_.time = d.get<double>("time");
  const auto n = d.get<std::uint32_t>("section count");
  r.bytes_.assign(body.begin(), body.end());
  for (std::uint32_t i = 0; i < n; ++i) {
    std::string name = d.str("section name");
    const auto size = d.get<std::uint64_t>("section size");
    const auto crc = d.get<std::uint32_t>("section checksum");
    d.need(size, "section data");
    if (crc32(body.data() + d.pos, size) != crc)
      throw CheckpointError(where + ": corrupted checkpoint: checksum of section '" + name + "' does not match");
    if (!r.sections_.emplace(name, std::make_pair(d.pos, std::size_t(size))).second)
      throw CheckpointError(where + ": malformed checkpoint: section '" + name + "' appears twice");
    d.pos += size;
  }
  if (d.pos != body.size())
    throw CheckpointError(where + ": malformed checkpoint: " + std::to_string(body.size() - d.pos) +
                          " bytes after the last section");
  return r;
}

Reader Reader::read(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw CheckpointError(path + ": cannot open the checkpoint (" + std::strerror(errno) + ")");
  std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  if (f.bad()) throw CheckpointError(path + ": read error");
  return parse(bytes, path);
}

std::span<const std::uint8_t> Reader::section(const std::string& name) const {
  auto it = sections_.find(name);
  if (it == sections_.end()) throw CheckpointError(where_ + ": the checkpoint has no section '" + name + "'");
  return {bytes_.data() + it->second.first, it->second.second};
}

namespace {
std::map<std::string, std::string> lines(const std::string& text) {
  std::map<std::string, std::string> m;
  std::istringstream s(text);
  for (std::string l; std::getline(s, l);) {
    const auto eq = l.find(" = ");
    if (eq == std::string::npos) m[l] = "";
    else m[l.substr(0, eq)] = l.substr(eq + 3);
  }
  return m;
}
}  // namespace

void Reader::require_compatible(const Header& expected) const {
  if (header_.program_version != expected.program_version)
    throw CheckpointError(where_ + ": written by proppant " + header_.program_version + ", this is " +
                          expected.program_version + " (restart with the version that wrote it)");
  if (header_.fingerprint == expected.fingerprint) return;
  const auto a = lines(header_.fingerprint), b = lines(expected.fingerprint);
  std::string diff;
  int n = 0;
  for (const auto& [k, v] : b) {
    auto it = a.find(k);
    const std::string was = it == a.end() ? "(absent)" : it->second;
    if (was != v && n++ < 8) diff += "\n  " + k + ": checkpoint " + was + ", case " + v;
  }
  for (const auto& [k, v] : a)
    if (!b.count(k) && n++ < 8) diff += "\n  " + k + ": checkpoint " + v + ", case (absent)";
  throw CheckpointError(where_ + ": the checkpoint is of another case; what differs:" + diff);
}

}  // namespace proppant::checkpoint
