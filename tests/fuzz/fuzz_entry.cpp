// Entry points shared by the libFuzzer targets and the corpus replay test (fuzz_entry.hpp).
#include "fuzz_entry.hpp"

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "coupling/app/case_loader.hpp"
#include "coupling/app/errors.hpp"
#include "coupling/checkpoint/checkpoint_file.hpp"
#include "coupling/geometry.hpp"
#include "coupling/vtk_io.hpp"

namespace proppant::fuzz {

namespace fs = std::filesystem;

std::string scratch_dir() {
  static const std::string dir = [] {
    const fs::path base = fs::exists("/dev/shm") ? fs::path("/dev/shm") : fs::temp_directory_path();
    const fs::path d = base / ("proppant_fuzz_" + std::to_string(::getpid()));
    fs::create_directories(d);
    // Bound each input's grid so one execution stays fast and within libFuzzer's memory limit;
    // larger grids take the same code paths.
    geom::set_voxel_limit(std::size_t(1) << 12);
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

void checkpoint(const std::uint8_t* data, std::size_t size) {
  try {
    auto r = checkpoint::Reader::parse({data, size}, "fuzz.ckpt");
    checkpoint::Header h;
    h.program_version = "fuzz";
    h.fingerprint = "grid = 4 x 3 x 3\n";
    try {
      r.require_compatible(h);
    } catch (const checkpoint::CheckpointError&) {
    }
    for (const char* s : {"populations", "step", "time"})
      if (r.has(s)) (void)r.vector_any<double>(s);
  } catch (const checkpoint::CheckpointError&) {
  }
}

}  // namespace proppant::fuzz
