#pragma once
// The companion file of a snapshot with its power spectra (PowerSpectrumGrid > 0):
// OutputDir/spectra/<SnapshotFileBase>_NNN.hdf5, written by the root rank under a temporary
// name and renamed when complete. Layout (docs/snapshot-format.md, "Power spectra"):
//   attributes Time, BoxSize, GridSize, MeanSmoothingLength, KernelType
//   datasets   k, Modes, VelocityVolumeWeighted, VelocityMassWeighted, Density (one per shell)
#include <filesystem>
#include <string_view>

#include "psph/analysis/power_spectra.hpp"
#include "psph/domain/domain.hpp"

namespace psph {

// The spectra's file name for a snapshot file name (snapshot_003.hdf5 -> spectra/snapshot_003.hdf5).
std::filesystem::path spectra_file_name(const std::filesystem::path& snapshot);

void write_spectra_file(const std::filesystem::path& path, const PowerSpectra& s, double time,
                        std::string_view kernel);

// Spectra of the owned particles on an n^3 grid, written by the root rank. Collective; an error
// on any rank stops every rank (Domain::collectively).
void write_snapshot_spectra(const std::filesystem::path& snapshot, const Particles& p,
                            const Box& box, KernelType kernel, int n, double time,
                            const Domain& domain);

}  // namespace psph
