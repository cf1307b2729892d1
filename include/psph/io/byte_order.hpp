#pragma once
// Numbers stored in a file in either byte order: load one value at a byte offset, or decode a
// packed array, reversing the bytes of each value when the file's order is not the machine's.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>
#include <vector>

namespace psph {

// The value of type T stored at bytes[offset], byte-swapped when swapped is true.
// The caller guarantees offset + sizeof(T) <= bytes.size().
template <class T>
T load_value(std::span<const char> bytes, std::size_t offset, bool swapped) {
  char raw[sizeof(T)];
  std::memcpy(raw, bytes.data() + offset, sizeof(T));
  if (swapped) std::reverse(raw, raw + sizeof(T));
  T value;
  std::memcpy(&value, raw, sizeof(T));
  return value;
}

// bytes.size() / sizeof(Stored) packed values, each converted to Out.
template <class Stored, class Out>
std::vector<Out> decode_array(std::span<const char> bytes, bool swapped) {
  std::vector<Out> values(bytes.size() / sizeof(Stored));
  for (std::size_t k = 0; k < values.size(); ++k)
    values[k] = static_cast<Out>(load_value<Stored>(bytes, k * sizeof(Stored), swapped));
  return values;
}

// Packed IEEE reals of width 4 (float) or 8 (double) bytes, as doubles.
inline std::vector<double> decode_reals(std::span<const char> bytes, std::size_t width, bool swapped) {
  return width == 4 ? decode_array<float, double>(bytes, swapped)
                    : decode_array<double, double>(bytes, swapped);
}

// Packed unsigned integers of width 4 or 8 bytes, as 64-bit values.
inline std::vector<std::uint64_t> decode_unsigned(std::span<const char> bytes, std::size_t width,
                                                  bool swapped) {
  return width == 4 ? decode_array<std::uint32_t, std::uint64_t>(bytes, swapped)
                    : decode_array<std::uint64_t, std::uint64_t>(bytes, swapped);
}

}  // namespace psph
