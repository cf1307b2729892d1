#include "psph/analysis/spectra_output.hpp"

#include <string>

#include "psph/analysis/grid_deposition.hpp"
#include "psph/core/error.hpp"
#include "psph/io/hdf5_write.hpp"

namespace psph {

namespace fs = std::filesystem;

fs::path spectra_file_name(const fs::path& snapshot) {
  return snapshot.parent_path() / "spectra" / snapshot.filename();
}

void write_spectra_file(const fs::path& path, const PowerSpectra& s, double time,
                        std::string_view kernel) {
  std::error_code ec;
  fs::create_directories(path.parent_path(), ec);
  if (ec) throw RunError(path.parent_path().string() + ": cannot create directory: " + ec.message());
  const fs::path temporary = path.string() + ".tmp";
  h5::File file(H5Fcreate(temporary.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT));
  if (!file.valid()) throw RunError(temporary.string() + ": cannot create file" + h5::error_detail());
  const h5::Location root{file.get(), temporary.string(), "/"};
  h5::write_attribute(root, "Time", time);
  h5::write_attribute(root, "BoxSize", s.box_size);
  h5::write_attribute(root, "GridSize", std::int32_t{s.grid});
  h5::write_attribute(root, "MeanSmoothingLength", s.mean_h);
  h5::write_string_attribute(root, "KernelType", kernel);
  h5::write_dataset(root, "k", s.k, 1);
  h5::write_dataset(root, "Modes", s.modes, 1);
  h5::write_dataset(root, "VelocityVolumeWeighted", s.velocity_volume, 1);
  h5::write_dataset(root, "VelocityMassWeighted", s.velocity_mass, 1);
  h5::write_dataset(root, "Density", s.density, 1);
  if (!file.close()) throw RunError(temporary.string() + ": closing failed" + h5::error_detail());
  fs::rename(temporary, path, ec);
  if (ec) throw RunError(path.string() + ": cannot rename " + temporary.string() + " to it: " +
                         ec.message());
}

void write_snapshot_spectra(const fs::path& snapshot, const Particles& p, const Box& box,
                            KernelType kernel, int n, double time, const Domain& domain) {
  domain.collectively([&] { check_deposition(p, domain.owned(), box); });
  domain.collectively([&] {
    const PowerSpectra s =
        power_spectra(p, domain.owned(), box, kernel, n, domain.ranks().communicator(), domain);
    if (domain.is_root())
      write_spectra_file(spectra_file_name(snapshot), s, time, kernel_name(kernel));
  });
}

}  // namespace psph
