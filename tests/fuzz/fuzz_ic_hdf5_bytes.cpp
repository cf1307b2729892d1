// libFuzzer target: psph::read_initial_conditions on a file holding the raw fuzz input, seeded
// with small valid IC files (tests/fuzz/corpus/ic_hdf5_bytes/). Mutations corrupt the HDF5
// format itself (superblock, object headers, B-trees, heaps), so this exercises the HDF5
// library's parser behind psph's reader. Properties: tests/fuzz/ic_properties.hpp.
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "ic_properties.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("psph_fuzz_bytes_" + std::to_string(::getpid()) + ".hdf5")).string();
  std::ofstream(path, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  psph::fuzz::read_and_check(path);
  std::filesystem::remove(path);
  return 0;
}
