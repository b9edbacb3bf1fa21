// Entry points shared by the libFuzzer targets and the corpus replay test (fuzz_entry.hpp).
#include "fuzz_entry.hpp"

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <span>
#include <string>
#include <unistd.h>
#include <vector>

#include "coupling/app/case_loader.hpp"
#include "coupling/app/errors.hpp"
#include "coupling/checkpoint/checkpoint_file.hpp"
#include "coupling/checkpoint/coupled_state.hpp"
#include "coupling/checkpoint/run_counters.hpp"
#include "coupling/monitors/equilibrium.hpp"
#include "coupling/geometry.hpp"
#include "coupling/vtk_io.hpp"

namespace proppant::fuzz {

namespace fs = std::filesystem;

std::string scratch_dir() {
  static const std::string dir = [] {
    const fs::path base = fs::exists("/dev/shm") ? fs::path("/dev/shm") : fs::temp_directory_path();
    const fs::path d = base / ("proppant_fuzz_" + std::to_string(::getpid()));
    fs::create_directories(d);
    geom::set_voxel_limit(kVoxelLimit);
    // VTK's reader in-process: a crash is a finding, not hidden in a child (coupling/vtk_io.hpp).
    io::set_vti_child_probe(false);
    // A small voxel file next to the fuzzed case, so `geometry.file = "v.raw"` / "v.vti" exercise
    // the voxel-file branch of the loader (inlet 64 on x-, outlet 128 on x+ of a 4 x 3 x 3 block).
    lbm::LabelGrid g({4, 3, 3}, 1e-3);
    for (int k = 0; k < 3; ++k)
      for (int j = 0; j < 3; ++j) {
        g.at(0, j, k) = lbm::inlet_label(0);
        g.at(3, j, k) = lbm::outlet_label(0);
        g.at(1, j, k) = g.at(2, j, k) = lbm::kFluid;
      }
    std::ofstream((d / "v.raw").string(), std::ios::binary).write(reinterpret_cast<const char*>(g.label.data()), std::streamsize(g.size()));
    geom::write_label_vti((d / "v.vti").string(), g);
    return d.string();
  }();
  return dir;
}

void write_bytes(const std::string& path, const std::uint8_t* data, std::size_t size) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) std::abort();
  if (size && std::fwrite(data, 1, size, f) != size) std::abort();
  std::fclose(f);
}

void case_loader(const std::uint8_t* data, std::size_t size) {
  const std::string path = scratch_dir() + "/case.toml";
  write_bytes(path, data, size);
  try {
    (void)app::load_scene(path);
  } catch (const app::InputError&) {
  }
}

void vti(const std::uint8_t* data, std::size_t size) {
  const std::string path = scratch_dir() + "/in.vti";
  write_bytes(path, data, size);
  try {
    (void)geom::read_label_vti(path, "labels");
  } catch (const geom::GeometryError&) {
  }
}

void raw(const std::uint8_t* data, std::size_t size) {
  if (size < 6) return;
  std::array<int, 3> n{};
  for (int a = 0; a < 3; ++a) n[a] = (data[2 * a] | (data[2 * a + 1] << 8)) % 64 + 1;
  const std::string path = scratch_dir() + "/in.raw";
  write_bytes(path, data + 6, size - 6);
  try {
    (void)geom::read_label_raw(path, n, 1e-3, {0, 0, 0});
  } catch (const geom::GeometryError&) {
  }
}

namespace {
// Sections mode of the checkpoint target: the bytes after the mode byte are records (name
// length: 1 byte, name, payload length: 2 bytes little-endian, payload); a truncated record ends
// the list; a repeated name is skipped (the Writer refuses it, as a programming error). The
// Writer serializes them with valid checksums, so that mutations reach the section readers
// behind the CRCs instead of stopping at them.
std::vector<std::uint8_t> checkpoint_from_records(const std::uint8_t* p, std::size_t n) {
  checkpoint::Writer w;
  std::set<std::string> names;
  std::size_t i = 0;
  while (i < n) {
    const std::size_t len = p[i++];
    if (i + len + 2 > n) break;
    const std::string name(reinterpret_cast<const char*>(p + i), len);
    i += len;
    const std::size_t bytes = std::size_t(p[i]) | std::size_t(p[i + 1]) << 8;
    i += 2;
    if (i + bytes > n) break;
    if (names.insert(name).second) w.add(name, p + i, bytes);
    i += bytes;
  }
  checkpoint::Header h;
  h.program_version = "fuzz";
  h.fingerprint = "grid = 4 x 3 x 3\n";
  return w.serialize(h);
}
}  // namespace

void checkpoint(const std::uint8_t* data, std::size_t size) {
  // First byte odd: sections mode (above); otherwise the bytes are a checkpoint file as written
  // (header, section table, CRCs). Then the sections a restart reads, in its order, for the
  // 4 x 3 x 3 grid of the seeds (36 fluid cells): the fluid arrays' sizes, the run counters, the
  // coupled sections and the equilibrium monitors they restore. The DEM state has its own target.
  constexpr std::size_t cells = 36;
  std::vector<std::uint8_t> built;
  std::span<const std::uint8_t> file(data, size);
  if (size && (data[0] & 1)) {
    built = checkpoint_from_records(data + 1, size - 1);
    file = built;
  }
  try {
    auto r = checkpoint::Reader::parse(file, "fuzz.ckpt");
    checkpoint::Header h;
    h.program_version = "fuzz";
    h.fingerprint = "grid = 4 x 3 x 3\n";
    try {
      r.require_compatible(h);
    } catch (const checkpoint::CheckpointError&) {
    }
    for (const char* s : {"lbm.populations", "lbm.warm_start", "lbm.epsilon", "lbm.force"})
      if (r.has(s)) (void)r.vector_any<double>(s);
    if (r.has("lbm.populations")) (void)r.vector<double>("lbm.populations", 19 * cells);
    const auto counters = checkpoint::restore_counters(r);
    (void)counters;
    auto cs = checkpoint::restore_coupled(r, cells);
    for (auto& st : cs.equilibrium) monitors::Equilibrium(0.5, 0.05, 1e-3).restore(std::move(st));
  } catch (const checkpoint::CheckpointError&) {
  }
}

}  // namespace proppant::fuzz
