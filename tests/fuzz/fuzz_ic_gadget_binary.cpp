// libFuzzer target: psph::read_initial_conditions on a file holding the raw fuzz input, seeded
// with small GADGET binary IC files (tests/fuzz/corpus/ic_gadget_binary/: formats 1 and 2, both
// byte orders, float and double reals, 4- and 8-byte IDs, with and without a MASS block).
// Mutations corrupt record markers, block labels, lengths, header counts and values, which the
// GADGET binary reader must turn into one-line InputErrors. Properties: ic_properties.hpp.
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "ic_properties.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("psph_fuzz_gadget_" + std::to_string(::getpid()) + ".dat")).string();
  std::ofstream(path, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  psph::fuzz::read_and_check(path);
  std::filesystem::remove(path);
  return 0;
}
