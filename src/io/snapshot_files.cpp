#include "psph/io/snapshot_files.hpp"

#include <algorithm>
#include <cctype>
#include <string>
#include <system_error>

namespace psph {

std::filesystem::path snapshot_file_name(const std::filesystem::path& path, int index,
                                         int num_files) {
  if (num_files == 1) return path;
  std::string leaf = path.stem().string();
  leaf += '.';
  leaf += std::to_string(index);
  leaf += path.extension().string();
  return path.parent_path() / leaf;
}

std::filesystem::path temporary_file_name(const std::filesystem::path& final_name,
                                          std::uint64_t root_pid) {
  std::filesystem::path name = final_name;
  name += '.' + std::to_string(root_pid) + ".tmp";
  return name;
}

void remove_leftover_temporaries(const std::filesystem::path& final_name) {
  namespace fs = std::filesystem;
  const std::string prefix = final_name.filename().string() + '.', suffix = ".tmp";
  const fs::path dir = final_name.has_parent_path() ? final_name.parent_path() : fs::path(".");
  std::error_code ec;
  for (const fs::directory_entry& entry : fs::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.size() <= prefix.size() + suffix.size() || !name.starts_with(prefix) ||
        !name.ends_with(suffix))
      continue;
    const std::string pid = name.substr(prefix.size(), name.size() - prefix.size() - suffix.size());
    if (std::all_of(pid.begin(), pid.end(), [](unsigned char c) { return std::isdigit(c); }))
      fs::remove(entry.path(), ec);
  }
}

}  // namespace psph
