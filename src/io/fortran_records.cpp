#include "psph/io/fortran_records.hpp"

#include <fmt/format.h>

#include <array>
#include <filesystem>
#include <span>

#include "psph/core/error.hpp"
#include "psph/io/byte_order.hpp"

namespace psph {

namespace {
constexpr std::uint64_t marker_bytes = 4;
}  // namespace

RecordReader::RecordReader(const std::string& file, bool swapped)
    : file_(file), swapped_(swapped), in_(file, std::ios::binary) {
  std::error_code ec;
  size_ = std::filesystem::file_size(file, ec);
  if (!in_ || ec) throw InputError(file + ": cannot open");
}

bool RecordReader::at_end() {
  return static_cast<std::uint64_t>(in_.tellg()) >= size_;
}

void RecordReader::fail(const std::string& block, const std::string& problem) const {
  throw InputError(file_ + ": block " + block + ": " + problem);
}

std::uint32_t RecordReader::open_record(const std::string& block) {
  const std::uint64_t start = static_cast<std::uint64_t>(in_.tellg());
  if (start + marker_bytes > size_) fail(block, "missing: the file ends before this block");
  std::array<char, marker_bytes> raw{};
  in_.read(raw.data(), marker_bytes);
  const auto length = load_value<std::uint32_t>(std::span<const char>(raw), 0, swapped_);
  const std::uint64_t left = size_ - start - marker_bytes;
  if (length + marker_bytes > left)
    fail(block, fmt::format("truncated: a record of {} bytes at byte {}, but only {} bytes follow",
                            length, start, left));
  return length;
}

void RecordReader::close_record(const std::string& block, std::uint32_t length) {
  std::array<char, marker_bytes> raw{};
  in_.read(raw.data(), marker_bytes);
  const auto trailing = load_value<std::uint32_t>(std::span<const char>(raw), 0, swapped_);
  if (!in_) fail(block, "read error");
  if (trailing != length)
    fail(block, fmt::format("record length markers differ ({} before, {} after): corrupt file",
                            length, trailing));
}

std::vector<char> RecordReader::read(const std::string& block) {
  const std::uint32_t length = open_record(block);
  std::vector<char> payload(length);
  in_.read(payload.data(), length);
  close_record(block, length);
  return payload;
}

void RecordReader::skip(const std::string& block) {
  const std::uint32_t length = open_record(block);
  in_.seekg(length, std::ios::cur);
  close_record(block, length);
}

std::optional<LeadingMarker> read_leading_marker(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  std::array<char, marker_bytes> raw{};
  if (!in.read(raw.data(), marker_bytes)) return std::nullopt;
  const std::span<const char> bytes(raw);
  return LeadingMarker{load_value<std::uint32_t>(bytes, 0, false),
                       load_value<std::uint32_t>(bytes, 0, true)};
}

}  // namespace psph
