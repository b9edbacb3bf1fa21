#pragma once
// The entry points the fuzz targets attack, shared with the corpus replay test
// (tests/coupling/test_fuzz_corpus.cpp) so both feed the bytes through the same code. Each
// returns normally on success or on a proper InputError / GeometryError / CheckpointError;
// anything else (another exception, a crash, a hang) is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

namespace proppant::fuzz {

// A per-process scratch directory (created on first use) for the files the readers open.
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
