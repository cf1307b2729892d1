#pragma once
// Fortran unformatted sequential records, the container of GADGET binary files: each record is
// a 4-byte length n, n bytes of payload and the same length again, in the writer's byte order.
#include <cstdint>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

namespace psph {

class RecordReader {
 public:
  // Opens file for reading; swapped: the markers (and payloads) are in the other byte order.
  // Throws psph::InputError("<file>: cannot open") if it cannot be read.
  RecordReader(const std::string& file, bool swapped);

  const std::string& file() const { return file_; }
  bool swapped() const { return swapped_; }
  bool at_end();  // no bytes left after the last complete record

  // The next record's payload. block names the record in error messages: throws
  // psph::InputError("<file>: block <block>: <problem>") when the file ends before or inside
  // the record, or the two length markers differ.
  std::vector<char> read(const std::string& block);
  void skip(const std::string& block);  // the same checks, without keeping the payload

 private:
  std::uint32_t open_record(const std::string& block);  // reads the leading marker
  void close_record(const std::string& block, std::uint32_t length);
  [[noreturn]] void fail(const std::string& block, const std::string& problem) const;

  std::string file_;
  bool swapped_;
  std::ifstream in_;
  std::uint64_t size_ = 0;  // file size in bytes
};

// The first 4 bytes of file as a record length in native and in swapped byte order, or nullopt
// when the file is shorter than 4 bytes or cannot be read.
struct LeadingMarker {
  std::uint32_t native;
  std::uint32_t swapped;
};
std::optional<LeadingMarker> read_leading_marker(const std::string& file);

}  // namespace psph
