#pragma once
// The parts of an IC file's /Header that psph uses, and the gas-only check.
#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "psph/io/hdf5_location.hpp"

namespace psph {

struct IcHeader {
  double mass_table0 = 0.0;   // MassTable[0]: the gas particle mass when non-zero
  bool entropy_flag = false;  // Flag_Entropy_ICs (first element): InternalEnergy holds A
  std::optional<std::array<double, 3>> box_size;
  std::optional<double> time;
  std::optional<std::uint64_t> num_gas;      // NumPart_ThisFile[0]
  std::vector<std::uint64_t> count_of_type;  // largest of NumPart_ThisFile, NumPart_Total(+HighWord)
};

// Reads /Header; throws psph::InputError if it is missing, malformed, or NumFilesPerSnapshot > 1.
IcHeader read_ic_header(const h5::Location& root);

// psph is gas-only: throws psph::InputError when the header counts or a PartType<k> group (k >= 1)
// hold particles.
void reject_other_particle_types(const h5::Location& root, const IcHeader& header);

}  // namespace psph
