#include "psph/io/gadget_binary.hpp"

#include <cctype>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "psph/core/error.hpp"
#include "psph/io/byte_order.hpp"
#include "psph/io/fortran_records.hpp"
#include "psph/io/gadget_binary_header.hpp"

namespace psph {

namespace {

using Ids = std::vector<std::uint64_t>;
using Blocks = std::map<std::string, std::vector<char>>;

constexpr std::uint32_t header_marker = gadget_header_bytes;  // format 1 starts with the header
constexpr std::uint32_t label_marker = 8;                     // format 2 starts with a label
const std::set<std::string> used_blocks{"POS", "VEL", "ID", "MASS", "U", "HSML"};

[[noreturn]] void fail(const std::string& file, const std::string& block, const std::string& what) {
  throw InputError(file + ": block " + block + ": " + what);
}

// A file's blocks by name, with the byte order their values are stored in.
struct Source {
  std::string file;
  bool swapped;
  Blocks blocks;
};

// Format 2: the 8-byte label record (4-character name, blank-padded, then a length) before a
// block; returns the name without the padding.
std::string read_label(RecordReader& in, const std::string& after) {
  const std::string where = "label after " + after;
  const std::vector<char> label = in.read(where);
  if (label.size() != label_marker)
    fail(in.file(), where, fmt::format("{} bytes; a format-2 block label has {}", label.size(),
                                       label_marker));
  std::string name(label.data(), 4);
  name.erase(name.find_last_not_of(std::string(" \0", 2)) + 1);
  // Quoted in one-line messages: no control bytes.
  for (char& c : name)
    if (!std::isprint(static_cast<unsigned char>(c))) c = '?';
  return name;
}

Blocks read_format1(RecordReader& in, bool with_mass_block) {
  Blocks blocks;
  for (const char* name : {"POS", "VEL", "ID"}) blocks[name] = in.read(name);
  if (with_mass_block) blocks["MASS"] = in.read("MASS");
  blocks["U"] = in.read("U");
  return blocks;
}

Blocks read_format2(RecordReader& in) {
  Blocks blocks;
  std::string previous = "HEAD";
  while (!in.at_end()) {
    const std::string name = read_label(in, previous);
    if (!used_blocks.contains(name)) {
      in.skip(name);
    } else if (!blocks.emplace(name, in.read(name)).second) {
      fail(in.file(), name, "appears twice");
    }
    previous = name;
  }
  return blocks;
}

const std::vector<char>& block(const Source& s, const std::string& name) {
  const auto it = s.blocks.find(name);
  if (it == s.blocks.end()) fail(s.file, name, "missing block");
  return it->second;
}

// The byte width (4 or 8) of the count values a block holds, judged by its length.
std::size_t value_width(const Source& s, const std::string& name, std::size_t count) {
  const std::size_t bytes = block(s, name).size();
  for (const std::size_t width : {4u, 8u})
    if (bytes == count * width) return width;
  fail(s.file, name, fmt::format("{} bytes; expected {} values of 4 or 8 bytes ({} or {})", bytes,
                                 count, 4 * count, 8 * count));
}

Ids read_ids(const Source& s, std::size_t n) {
  const Ids ids = decode_unsigned(block(s, "ID"), value_width(s, "ID", n), s.swapped);
  Ids sorted = ids;
  std::sort(sorted.begin(), sorted.end());
  const auto dup = std::adjacent_find(sorted.begin(), sorted.end());
  if (dup != sorted.end()) fail(s.file, "ID", fmt::format("duplicate particle ID {}", *dup));
  return ids;
}

// per_particle finite reals per ID (1 or 3), each satisfying ok (else "<problem> <value> ...").
std::vector<double> read_reals(const Source& s, const std::string& name, std::size_t per_particle,
                               const Ids& ids, bool (*ok)(double) = nullptr,
                               const char* problem = "") {
  const std::size_t count = per_particle * ids.size();
  const std::vector<double> v = decode_reals(block(s, name), value_width(s, name, count), s.swapped);
  for (std::size_t k = 0; k < v.size(); ++k) {
    const std::uint64_t id = ids[k / per_particle];
    if (!std::isfinite(v[k]))
      fail(s.file, name, fmt::format("non-finite value {} for particle ID {}", v[k], id));
    if (ok && !ok(v[k])) fail(s.file, name, fmt::format("{} {} for particle ID {}", problem, v[k], id));
  }
  return v;
}

void set_vectors(const std::vector<double>& packed, Vec3Field& out) {
  for (std::size_t i = 0; i < packed.size() / 3; ++i)
    for (int c = 0; c < 3; ++c) out[c][i] = packed[3 * i + c];
}

bool is_positive(double x) { return x > 0.0; }
bool is_non_negative(double x) { return x >= 0.0; }

void read_gas(const Source& s, const GadgetBinaryHeader& h, InitialConditions& ic) {
  Particles& p = ic.particles;
  Ids ids = read_ids(s, static_cast<std::size_t>(h.count[0]));
  p.resize(ids.size());
  p.id = std::move(ids);
  set_vectors(read_reals(s, "POS", 3, p.id), p.pos);
  set_vectors(read_reals(s, "VEL", 3, p.id), p.vel);
  if (h.mass_table[0] > 0.0)
    std::fill(p.mass.begin(), p.mass.end(), h.mass_table[0]);
  else
    p.mass = read_reals(s, "MASS", 1, p.id, is_positive, "non-positive mass");
  ic.thermal = h.entropy_instead_u ? ThermalVariable::entropy : ThermalVariable::energy;
  const bool is_entropy = ic.thermal == ThermalVariable::entropy;
  (is_entropy ? p.entropy : p.internal_energy) =
      read_reals(s, "U", 1, p.id, is_non_negative, is_entropy ? "negative entropy" : "negative u");
  if (s.blocks.contains("HSML")) {
    p.h = read_reals(s, "HSML", 1, p.id, is_non_negative, "negative smoothing length");
    ic.has_smoothing_length = true;
  }
}

}  // namespace

std::optional<GadgetBinaryLayout> detect_gadget_binary(const std::string& file) {
  const auto marker = read_leading_marker(file);
  if (!marker) return std::nullopt;
  for (const bool swapped : {false, true}) {
    const std::uint32_t value = swapped ? marker->swapped : marker->native;
    if (value == header_marker) return GadgetBinaryLayout{GadgetBinaryFormat::format1, swapped};
    if (value == label_marker) return GadgetBinaryLayout{GadgetBinaryFormat::format2, swapped};
  }
  return std::nullopt;
}

InitialConditions read_gadget_binary(const std::string& file, GadgetBinaryLayout layout) {
  RecordReader in(file, layout.swapped);
  const bool format2 = layout.format == GadgetBinaryFormat::format2;
  if (format2) {
    const std::string first = read_label(in, "start of file");
    if (first != "HEAD") fail(file, "HEAD", "a format-2 file must start with HEAD, not '" + first + "'");
  }
  const std::vector<char> head = in.read("HEAD");
  if (head.size() != gadget_header_bytes)
    fail(file, "HEAD", fmt::format("{} bytes; expected {}", head.size(), gadget_header_bytes));
  const GadgetBinaryHeader header = parse_gadget_header(head, layout.swapped);
  check_gadget_header(header, file);
  const Source source{file, layout.swapped,
                      format2 ? read_format2(in) : read_format1(in, header.mass_table[0] == 0.0)};
  InitialConditions ic;
  ic.file = file;
  read_gas(source, header, ic);
  if (header.box_size > 0.0) ic.box_size = std::array{header.box_size, header.box_size, header.box_size};
  ic.time = header.time;
  return ic;
}

}  // namespace psph
