// The libFuzzer entry point of the scenario fuzzer (scripts/fuzz.sh, docs/fuzzing.md).
#include <cstddef>
#include <cstdint>

#include "scenario_fuzzer.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return fuzz_one(data, size);
}
