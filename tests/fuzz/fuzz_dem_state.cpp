// libFuzzer target: see dem_state_entry.hpp for what the bytes mean; tools/fuzz.sh runs it.
#include "dem_state_entry.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  proppant::fuzz::dem_state(data, size);
  return 0;
}
