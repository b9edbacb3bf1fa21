#pragma once
// The entry points the fuzz targets attack, shared with the corpus replay test
// (tests/coupling/test_fuzz_corpus.cpp) so both feed the bytes through the same code. Each
// returns normally on success or on a proper InputError / GeometryError / CheckpointError;
// anything else (another exception, a crash, a hang) is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

namespace proppant::fuzz {

// Largest grid an input may build: one execution stays fast and within libFuzzer's memory limit,
// and larger grids take the same code paths.
inline constexpr std::size_t kVoxelLimit = std::size_t(1) << 12;

// A per-process scratch directory (created on first use) for the files the readers open. Its
// first call also sets the process-wide bounds the targets run under: geom::set_voxel_limit(
// kVoxelLimit) and io::set_vti_child_probe(false). A test that replays inputs in a process that
// runs other tests restores both afterwards (tests/coupling/test_fuzz_corpus.cpp).
std::string scratch_dir();
void write_bytes(const std::string& path, const std::uint8_t* data, std::size_t size);

// Case file text -> load_scene. Voxel files the case may name resolve against the scratch dir.
void case_loader(const std::uint8_t* data, std::size_t size);
// .vti bytes -> geom::read_label_vti.
void vti(const std::uint8_t* data, std::size_t size);
// First 6 bytes: three little-endian 16-bit dimensions (each taken modulo 64, plus 1); the rest
// is the raw voxel body -> geom::read_label_raw.
void raw(const std::uint8_t* data, std::size_t size);
// Checkpoint file bytes -> checkpoint::Reader (header, section table, checksums), then the
// sections a coupled restart reads (run counters, coupled sections, equilibrium monitors).
void checkpoint(const std::uint8_t* data, std::size_t size);

}  // namespace proppant::fuzz
