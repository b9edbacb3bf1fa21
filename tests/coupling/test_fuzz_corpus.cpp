// Replays the fuzz corpus (tests/data/fuzz/<target>/, minimized by tools/fuzz.sh) through the
// same entry points as the libFuzzer targets: every input must end in success or a proper input
// error (the entry points swallow InputError, GeometryError and CheckpointError only), never in
// a crash, a hang or another exception. The suite's AddressSanitizer tree replays it too.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

#include "../fuzz/fuzz_entry.cpp"  // the entry points, compiled into this test as into the targets

namespace {

// The targets' process-wide bounds (fuzz_entry.hpp) for one replay, and the values found before
// it put back on every way out (a failed REQUIRE throws): the geometry and VTK tests that run
// after it in the same process (`test_coupling` as one run, or a -sf= selection) must see the
// real voxel limit and the child probe, not the fuzz bounds.
class FuzzBounds {
 public:
  FuzzBounds() : voxel_limit_(proppant::geom::voxel_limit()), child_probe_(proppant::io::vti_child_probe()) {
    (void)proppant::fuzz::scratch_dir();  // its first call sets the bounds too
    proppant::geom::set_voxel_limit(proppant::fuzz::kVoxelLimit);
    proppant::io::set_vti_child_probe(false);
  }
  ~FuzzBounds() {
    proppant::geom::set_voxel_limit(voxel_limit_);
    proppant::io::set_vti_child_probe(child_probe_);
  }
  FuzzBounds(const FuzzBounds&) = delete;
  FuzzBounds& operator=(const FuzzBounds&) = delete;

 private:
  std::size_t voxel_limit_;
  bool child_probe_;
};

int replay(const std::string& target, void (*entry)(const std::uint8_t*, std::size_t)) {
  const FuzzBounds bounds;
  const std::filesystem::path dir = std::filesystem::path(PROPPANT_TEST_DATA) / "fuzz" / target;
  REQUIRE(std::filesystem::is_directory(dir));
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    std::ifstream f(e.path(), std::ios::binary);
    const std::vector<char> b((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
    INFO(e.path().string());
    CHECK_NOTHROW(entry(reinterpret_cast<const std::uint8_t*>(b.data()), b.size()));
    ++n;
  }
  return n;
}

}  // namespace

TEST_CASE("the case-loader fuzz corpus loads or is refused with an input error") {
  CHECK(replay("case_loader", proppant::fuzz::case_loader) > 10);
}
TEST_CASE("the .vti fuzz corpus reads or is refused with a geometry error") {
  CHECK(replay("vti", proppant::fuzz::vti) > 0);
}
TEST_CASE("the raw-voxel fuzz corpus reads or is refused with a geometry error") {
  CHECK(replay("raw", proppant::fuzz::raw) > 0);
}
TEST_CASE("the checkpoint fuzz corpus reads or is refused with a checkpoint error") {
  CHECK(replay("checkpoint", proppant::fuzz::checkpoint) > 0);
}
TEST_CASE("a corpus replay leaves the voxel limit and the VTK child probe as it found them") {
  const std::size_t limit = proppant::geom::voxel_limit();
  const bool probe = proppant::io::vti_child_probe();
  (void)replay("raw", proppant::fuzz::raw);
  CHECK(proppant::geom::voxel_limit() == limit);
  CHECK(proppant::io::vti_child_probe() == probe);
  CHECK(limit > proppant::fuzz::kVoxelLimit);
}
