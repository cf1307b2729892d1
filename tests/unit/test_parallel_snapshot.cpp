// Parallel snapshot output and IC input, run by ctest under mpirun on 1, 2, 3 and 4 ranks. The
// references do not depend on the rank count: the serial, MPI-free writer and reader, and brute
// force (std::sort of all IDs, lookups by ID). So every rank count is checked against the same
// bytes, and the messages of failures against the serial ones.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <mpi.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <map>
#include <numeric>
#include <random>
#include <string>
#include <vector>

#include "psph/core/error.hpp"
#include "psph/io/initial_conditions.hpp"
#include "psph/ranks/ranks.hpp"
#include "psph/io/parallel_order.hpp"
#include "psph/io/snapshot_files.hpp"
#include "psph/io/snapshot_writer.hpp"
#include "test_snapshot_fixtures.hpp"
#include "test_world_ranks.hpp"

namespace fs = std::filesystem;
using namespace psph;
using namespace psph::test;

namespace {

// Collective: rank 0's process ID, which names a write's temporary files (snapshot_files.hpp).
std::uint64_t root_pid() {
  auto pid = static_cast<std::uint64_t>(getpid());
  MPI_Bcast(&pid, 1, MPI_UINT64_T, 0, MPI_COMM_WORLD);
  return pid;
}

// A fresh directory that every rank sees (named by rank 0).
class ParallelIo : public ::testing::Test {
 protected:
  void SetUp() override {
    long pid = ::getpid();
    MPI_Bcast(&pid, 1, MPI_LONG, 0, MPI_COMM_WORLD);
    dir_ = fs::temp_directory_path() /
           ("psph_parallel_" + std::to_string(pid) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    if (world_rank() == 0) {
      fs::remove_all(dir_);
      fs::create_directories(dir_);
    }
    MPI_Barrier(MPI_COMM_WORLD);
  }
  void TearDown() override {
    MPI_Barrier(MPI_COMM_WORLD);
    if (world_rank() == 0) fs::remove_all(dir_);
  }
  fs::path dir_;
};

// The particles of all[rows[k]], k = 0, 1, ...
Particles select(const Particles& all, const std::vector<std::uint32_t>& rows) {
  Particles out = all;
  out.resize(std::max(all.size(), rows.size()));
  out.permute(rows);  // entries [0, rows.size()) now hold the chosen particles
  out.resize(rows.size());
  return out;
}

// Every field random; IDs unique, spread over the whole 64-bit range and in no order (i K + c is
// a bijection of the integers mod 2^64 for odd K).
Particles global_particles(std::size_t n, std::uint64_t seed) {
  Particles p = random_particles(n, seed);
  for (std::size_t i = 0; i < n; ++i) p.id[i] = i * 0x9E3779B97F4A7C15ull + seed;
  return p;
}

// This rank's owned particles of all, in reverse order, unevenly spread (rank 1 holds none when
// there are more than 2 ranks), followed by `extra` halo copies with poisoned values and
// duplicate IDs, which the writer must ignore. n_owned receives the owned count.
Particles owned_part(const Particles& all, std::size_t extra, std::size_t& n_owned) {
  const int size = world_size(), rank = world_rank();
  std::vector<std::uint32_t> rows;
  for (std::uint32_t i = static_cast<std::uint32_t>(all.size()); i-- > 0;) {
    int owner = static_cast<int>((i * 7919u + i / 3) % static_cast<unsigned>(size));
    if (size > 2 && owner == 1) owner = 2;
    if (owner == rank) rows.push_back(i);
  }
  n_owned = rows.size();
  for (std::size_t k = 0; k < extra; ++k) rows.push_back(static_cast<std::uint32_t>(k));
  Particles p = select(all, rows);
  for (std::size_t k = n_owned; k < p.size(); ++k) p.mass[k] = p.pos[0][k] = std::nan("");
  return p;
}

// --- raw HDF5 reading, independent of the code under test ---

std::vector<char> raw_dataset(hid_t file, const std::string& path) {
  const hid_t d = H5Dopen2(file, path.c_str(), H5P_DEFAULT);
  const hid_t t = H5Dget_type(d), s = H5Dget_space(d);
  std::vector<char> bytes(static_cast<std::size_t>(H5Sget_simple_extent_npoints(s)) * H5Tget_size(t));
  if (!bytes.empty()) H5Dread(d, t, H5S_ALL, H5S_ALL, H5P_DEFAULT, bytes.data());
  H5Sclose(s);
  H5Tclose(t);
  H5Dclose(d);
  return bytes;
}

std::vector<char> raw_attribute(hid_t file, const std::string& object, const std::string& name) {
  const hid_t a = H5Aopen_by_name(file, object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT);
  const hid_t t = H5Aget_type(a), s = H5Aget_space(a);
  std::vector<char> bytes(static_cast<std::size_t>(H5Sget_simple_extent_npoints(s)) * H5Tget_size(t));
  H5Aread(a, t, bytes.data());
  H5Sclose(s);
  H5Tclose(t);
  H5Aclose(a);
  return bytes;
}

std::vector<std::uint64_t> dataset_ids(hid_t file) {
  const std::vector<char> raw = raw_dataset(file, "/PartType0/ParticleIDs");
  std::vector<std::uint64_t> ids(raw.size() / 8);
  if (!raw.empty())  // memcpy from an empty vector's null data() is undefined
    std::memcpy(ids.data(), raw.data(), raw.size());  // u8 little-endian, as on this machine
  return ids;
}

// Every group, attribute and dataset of a and b, compared by name and bytes.
void expect_same_content(const fs::path& a, const fs::path& b) {
  const Opened fa(a), fb(b);
  const std::vector<std::string> groups = member_names(fa.file, "/");
  ASSERT_EQ(groups, member_names(fb.file, "/"));
  for (const std::string& g : groups) {
    const std::string group = "/" + g;
    ASSERT_EQ(attr_names(fa.file, group.c_str()), attr_names(fb.file, group.c_str())) << group;
    for (const std::string& name : attr_names(fa.file, group.c_str()))
      EXPECT_EQ(raw_attribute(fa.file, group, name), raw_attribute(fb.file, group, name))
          << group << " " << name;
  }
  const std::vector<std::string> sets = member_names(fa.file, "/PartType0");
  ASSERT_EQ(sets, member_names(fb.file, "/PartType0"));
  for (const std::string& d : sets) {
    const std::string path = "/PartType0/" + d;
    EXPECT_EQ(raw_dataset(fa.file, path), raw_dataset(fb.file, path)) << path;
    for (const std::string& name : attr_names(fa.file, path.c_str()))
      EXPECT_EQ(raw_attribute(fa.file, path, name), raw_attribute(fb.file, path, name))
          << path << " " << name;
  }
}

std::vector<char> file_bytes(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::vector<std::uint64_t> sorted_ids(const Particles& all) {
  std::vector<std::uint64_t> ids = all.id;
  std::sort(ids.begin(), ids.end());
  return ids;
}

// The IDs held on all ranks, gathered in rank order on every rank.
std::vector<std::uint64_t> gather_all(const std::vector<std::uint64_t>& mine) {
  const int size = world_size();
  int n = static_cast<int>(mine.size());
  std::vector<int> counts(size), displs(size, 0);
  MPI_Allgather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, MPI_COMM_WORLD);
  std::partial_sum(counts.begin(), counts.end() - 1, displs.begin() + 1);
  std::vector<std::uint64_t> all(static_cast<std::size_t>(displs.back() + counts.back()));
  MPI_Allgatherv(mine.data(), n, MPI_UINT64_T, all.data(), counts.data(), displs.data(),
                 MPI_UINT64_T, MPI_COMM_WORLD);
  return all;
}

// What a write throws on this rank ("" if nothing); the same on every rank is the requirement.
template <class F>
std::string failure_of(F&& write) {
  try {
    write();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

std::string rank0_string(std::string s) {
  int n = static_cast<int>(s.size());
  MPI_Bcast(&n, 1, MPI_INT, 0, MPI_COMM_WORLD);
  s.resize(static_cast<std::size_t>(n));
  MPI_Bcast(s.data(), n, MPI_CHAR, 0, MPI_COMM_WORLD);
  return s;
}

}  // namespace

// --- the sample sort ---

TEST_F(ParallelIo, IdOrderGivesEachRankAContiguousRunOfTheSortedIds) {
  const Particles all = global_particles(5000, 1);
  std::size_t n = 0;
  const Particles mine = owned_part(all, 0, n);
  const Ranks ranks(MPI_COMM_WORLD);
  const IdOrder order(mine.id, ranks);
  EXPECT_TRUE(std::is_sorted(order.ids().begin(), order.ids().end()));
  EXPECT_EQ(order.total(), all.size());
  EXPECT_EQ(gather_all(order.ids()), sorted_ids(all));  // brute force: the global order
  std::uint64_t first = 0, held = order.size();
  MPI_Exscan(&held, &first, 1, MPI_UINT64_T, MPI_SUM, MPI_COMM_WORLD);
  EXPECT_EQ(order.first(), world_rank() == 0 ? 0 : first);
  // Balance: splitters are every (M / size)-th of M = 32 size^2 regular samples, one per stride
  // s = N / M of each rank's sorted IDs, so a rank's share of an interval is off by less than
  // one stride per rank and sample: at most N / size + (size + 1) (s + 1) particles.
  const std::uint64_t p = world_size(), stride = 5000 / (32 * p * p);
  EXPECT_LE(order.size(), 5000 / p + (p + 1) * (stride + 1));
  // Values follow their particles: the mass of each held particle is that of its ID in `all`.
  std::map<std::uint64_t, double> mass_of;
  for (std::size_t i = 0; i < all.size(); ++i) mass_of[all.id[i]] = all.mass[i];
  const std::vector<double> masses = order.apply(std::span(mine.mass));
  for (std::size_t k = 0; k < order.size(); ++k) EXPECT_EQ(masses[k], mass_of[order.ids()[k]]);
  EXPECT_FALSE(order.smallest_duplicate());
}

TEST_F(ParallelIo, IdOrderFindsTheSmallestDuplicateAcrossRanks) {
  // Every rank holds IDs 10 r + {0, 1, 2}, plus 10 (held by rank 1 too when it exists) and 7.
  const int r = world_rank();
  std::vector<std::uint64_t> ids{10u * r + 2, 10u * r, 10u * r + 1};
  if (r == world_size() - 1) ids.insert(ids.end(), {10, 7, 7});
  const IdOrder order(ids, Ranks(MPI_COMM_WORLD));
  ASSERT_TRUE(order.smallest_duplicate());
  EXPECT_EQ(*order.smallest_duplicate(), 7u);  // 7 twice on the last rank; 10 twice if size > 1
}

// --- snapshots ---

TEST_F(ParallelIo, DatasetsAndAttributesAreTheBytesOfTheSerialWriter) {
  const Particles all = global_particles(1001, 2);
  std::size_t n = 0;
  const Particles mine = owned_part(all, 5, n);
  for (const SnapshotFormat format : {SnapshotFormat::gadget, SnapshotFormat::swift}) {
    SnapshotInfo info = test_info();
    info.format = format;
    info.write_acceleration = info.write_thermal_rate = true;
    const fs::path serial = dir_ / "serial.hdf5", parallel = dir_ / "parallel.hdf5";
    const fs::path one_rank = dir_ / "one_rank.hdf5";
    if (world_rank() == 0) {
      write_snapshot(serial, all, info);  // no MPI call: HDF5's POSIX driver
      write_snapshot(one_rank, all, all.size(), info, MPI_COMM_SELF);  // MPI-IO on one rank
    }
    write_snapshot(parallel, mine, n, info, MPI_COMM_WORLD);
    if (world_rank() == 0) {
      expect_same_content(serial, parallel);
      const Opened f(parallel);
      EXPECT_EQ(dataset_ids(f.file), sorted_ids(all));  // brute force, not the code's sort
      // Through MPI-IO the whole file is the same bytes on any rank count (no creation times).
      EXPECT_EQ(file_bytes(parallel), file_bytes(one_rank));
    }
    MPI_Barrier(MPI_COMM_WORLD);
  }
  EXPECT_FALSE(fs::exists(temporary_file_name(dir_ / "parallel.hdf5", root_pid())));
}

TEST_F(ParallelIo, RowsFollowTheirIds) {
  const Particles all = global_particles(300, 3);
  std::size_t n = 0;
  const Particles mine = owned_part(all, 2, n);
  write_snapshot(dir_ / "snap.hdf5", mine, n, test_info(), MPI_COMM_WORLD);
  if (world_rank() != 0) return;
  std::map<std::uint64_t, std::size_t> row_of;
  for (std::size_t i = 0; i < all.size(); ++i) row_of[all.id[i]] = i;
  const Opened f(dir_ / "snap.hdf5");
  const std::vector<std::uint64_t> ids = dataset_ids(f.file);
  const std::vector<double> pos = dataset_doubles(f.file, "/PartType0/Coordinates");
  const std::vector<double> h = dataset_doubles(f.file, "/PartType0/SmoothingLength");
  ASSERT_EQ(ids.size(), all.size());
  for (std::size_t k = 0; k < ids.size(); ++k) {
    const std::size_t i = row_of.at(ids[k]);
    for (int c = 0; c < 3; ++c) EXPECT_EQ(pos[3 * k + c], all.pos[c][i]);  // copied, exact
    EXPECT_EQ(h[k], all.h[i]);
  }
}

TEST_F(ParallelIo, MultiFileSnapshotSplitsTheIdOrderEvenly) {
  const Particles all = global_particles(101, 4);
  std::size_t n = 0;
  const Particles mine = owned_part(all, 3, n);
  const fs::path path = dir_ / "snapshot_007.hdf5";
  write_snapshot(dir_ / "single.hdf5", mine, n, test_info(), MPI_COMM_WORLD);
  write_snapshot(path, mine, n, test_info(), MPI_COMM_WORLD, 3);
  if (world_rank() != 0) return;
  const Opened single(dir_ / "single.hdf5");
  const std::vector<char> pos_all = raw_dataset(single.file, "/PartType0/Coordinates");
  std::vector<std::uint64_t> ids;
  std::vector<char> pos;
  for (int k = 0; k < 3; ++k) {
    const fs::path file = dir_ / ("snapshot_007." + std::to_string(k) + ".hdf5");
    ASSERT_EQ(snapshot_file_name(path, k, 3), file);
    const Opened f(file);
    const std::uint64_t expected = (101 * (k + 1)) / 3 - (101 * k) / 3;  // 33, 34, 34
    EXPECT_EQ(attr_doubles(f.file, "/Header", "NumPart_ThisFile")[0], double(expected));
    EXPECT_EQ(attr_doubles(f.file, "/Header", "NumPart_Total")[0], 101.0);
    EXPECT_EQ(attr_doubles(f.file, "/Header", "NumFilesPerSnapshot")[0], 3.0);
    const std::vector<std::uint64_t> part = dataset_ids(f.file);
    EXPECT_EQ(part.size(), expected);
    ids.insert(ids.end(), part.begin(), part.end());
    const std::vector<char> rows = raw_dataset(f.file, "/PartType0/Coordinates");
    pos.insert(pos.end(), rows.begin(), rows.end());
  }
  EXPECT_EQ(ids, sorted_ids(all));  // the files in order are the ID order
  EXPECT_EQ(pos, pos_all);          // and their rows the single file's bytes
  EXPECT_FALSE(fs::exists(path));
  for (const auto& entry : fs::directory_iterator(dir_))
    EXPECT_NE(entry.path().extension(), ".tmp") << entry.path();
}

TEST_F(ParallelIo, FilesWithoutParticlesAreWrittenToo) {
  const Particles all = global_particles(2, 5);  // 2 particles in 5 files: 3 files hold none
  std::size_t n = 0;
  const Particles mine = owned_part(all, 0, n);
  write_snapshot(dir_ / "snap.hdf5", mine, n, test_info(), MPI_COMM_WORLD, 5);
  if (world_rank() != 0) return;
  std::vector<std::uint64_t> ids;
  for (int k = 0; k < 5; ++k) {
    const Opened f(snapshot_file_name(dir_ / "snap.hdf5", k, 5));
    const std::vector<std::uint64_t> part = dataset_ids(f.file);
    EXPECT_EQ(attr_doubles(f.file, "/Header", "NumPart_ThisFile")[0], double(part.size()));
    ids.insert(ids.end(), part.begin(), part.end());
  }
  EXPECT_EQ(ids, sorted_ids(all));
}

TEST_F(ParallelIo, FaultOnOneRankStopsEveryRankAndLeavesNoFile) {
  const Particles all = global_particles(40, 6);
  std::size_t n = 0;
  const Particles mine = owned_part(all, 0, n);
  std::vector<std::string> objects;
  write_snapshot(dir_ / "probe.hdf5", mine, n, test_info(), MPI_COMM_WORLD, 1,
                 [&](const std::string& o) { objects.push_back(o); });
  ASSERT_GE(objects.size(), 16u);  // 4 groups + 11 datasets + PartType0
  if (world_rank() == 0) fs::remove(dir_ / "probe.hdf5");
  const int victim_rank = world_size() - 1;
  for (const int num_files : {1, 2}) {
    for (const std::string& victim : objects) {
      const auto fault = [&](const std::string& o) {
        if (o == victim && world_rank() == victim_rank)
          throw std::runtime_error("injected fault at " + o);
      };
      const std::string what = failure_of([&] {
        write_snapshot(dir_ / "snap.hdf5", mine, n, test_info(), MPI_COMM_WORLD, num_files, fault);
      });
      EXPECT_EQ(what, "injected fault at " + victim);  // on every rank
      MPI_Barrier(MPI_COMM_WORLD);
      EXPECT_TRUE(fs::is_empty(dir_)) << victim << " " << num_files;
    }
  }
}

TEST_F(ParallelIo, ShortFieldOnOneRankIsRefusedOnEveryRank) {
  const Particles all = global_particles(30, 7);
  std::size_t n = 0;
  Particles mine = owned_part(all, 0, n);
  if (world_rank() == world_size() - 1) {
    mine.h.resize(n - 1);
  }
  const std::string what = failure_of(
      [&] { write_snapshot(dir_ / "snap.hdf5", mine, n, test_info(), MPI_COMM_WORLD); });
  EXPECT_EQ(what, rank0_string(what));
  EXPECT_NE(what.find("/PartType0/SmoothingLength: particle field has"), std::string::npos) << what;
  MPI_Barrier(MPI_COMM_WORLD);
  EXPECT_TRUE(fs::is_empty(dir_));
}

TEST_F(ParallelIo, UnwritableDirectoryFailsOnEveryRankWithOneLine) {
  const Particles all = global_particles(30, 8);
  std::size_t n = 0;
  const Particles mine = owned_part(all, 0, n);
  const fs::path target = dir_ / "missing" / "snap.hdf5";
  std::string what;
  try {
    write_snapshot(target, mine, n, test_info(), MPI_COMM_WORLD);
  } catch (const RunError& e) {
    what = e.what();
  }
  EXPECT_EQ(what, rank0_string(what));
  EXPECT_EQ(what.rfind(temporary_file_name(target, root_pid()).string() + ": cannot create file", 0), 0u)
      << what;
  EXPECT_EQ(what.find('\n'), std::string::npos) << what;
}

// --- initial conditions ---

namespace {

// An IC file of `all` in file order (rank 0 writes it; every rank returns its name). The serial
// writer sorts by ID; patch() then rewrites datasets in place to make the order or values bad.
fs::path write_ic(const fs::path& dir, const Particles& all) {
  const fs::path path = dir / "ic.hdf5";
  if (world_rank() == 0) write_snapshot(path, all, test_info());
  MPI_Barrier(MPI_COMM_WORLD);
  return path;
}

template <class T>
void patch(const fs::path& file, const char* dataset, const std::vector<T>& values) {
  MPI_Barrier(MPI_COMM_WORLD);  // nobody reads the file while it changes
  if (world_rank() == 0) {
    const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    const hid_t d = H5Dopen2(f, dataset, H5P_DEFAULT);
    H5Dwrite(d, std::is_same_v<T, double> ? H5T_NATIVE_DOUBLE : H5T_NATIVE_UINT64, H5S_ALL,
             H5S_ALL, H5P_DEFAULT, values.data());
    H5Dclose(d);
    H5Fclose(f);
  }
  MPI_Barrier(MPI_COMM_WORLD);
}

std::string serial_error(const fs::path& file) {
  try {
    read_initial_conditions(file.string());
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::string parallel_error(const fs::path& file) {
  try {
    read_initial_conditions(file.string(), MPI_COMM_WORLD);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// A GADGET format-1 binary IC (native byte order, float64, 8-byte IDs) of p in its order.
void write_gadget_binary(const fs::path& file, const Particles& p) {
  std::ofstream out(file, std::ios::binary);
  const auto record = [&](const std::vector<char>& payload) {
    const auto length = static_cast<std::uint32_t>(payload.size());
    out.write(reinterpret_cast<const char*>(&length), 4);
    out.write(payload.data(), static_cast<std::streamsize>(payload.size()));
    out.write(reinterpret_cast<const char*>(&length), 4);
  };
  const auto bytes = [](const auto& values) {
    std::vector<char> b(values.size() * sizeof(values[0]));
    std::memcpy(b.data(), values.data(), b.size());
    return b;
  };
  std::vector<char> header(256, 0);
  const auto n = static_cast<std::int32_t>(p.size());
  const std::int32_t one = 1;
  std::memcpy(header.data(), &n, 4);        // npart[0]
  std::memcpy(header.data() + 96, &n, 4);   // npartTotal[0]
  std::memcpy(header.data() + 124, &one, 4);  // NumFiles
  record(header);
  for (const Vec3Field* v : {&p.pos, &p.vel}) {
    std::vector<double> rows;
    for (std::size_t i = 0; i < p.size(); ++i)
      for (int c = 0; c < 3; ++c) rows.push_back((*v)[c][i]);
    record(bytes(rows));
  }
  for (const std::vector<char>& block : {bytes(p.id), bytes(p.mass), bytes(p.internal_energy)})
    record(block);
}

}  // namespace

TEST_F(ParallelIo, IcSlicesCoverTheFileInOrder) {
  const Particles all = global_particles(203, 9);
  const fs::path file = write_ic(dir_, all);
  const InitialConditions whole = read_initial_conditions(file.string());  // serial reference
  const InitialConditions mine = read_initial_conditions(file.string(), MPI_COMM_WORLD);
  const std::uint64_t r = world_rank(), p = world_size();
  EXPECT_EQ(mine.total_count, 203u);
  EXPECT_EQ(mine.first_row, 203 * r / p);
  ASSERT_EQ(mine.particles.size(), 203 * (r + 1) / p - 203 * r / p);
  for (std::size_t k = 0; k < mine.particles.size(); ++k) {
    const std::size_t row = mine.first_row + k;
    EXPECT_EQ(mine.particles.id[k], whole.particles.id[row]);
    for (int c = 0; c < 3; ++c) {
      EXPECT_EQ(mine.particles.pos[c][k], whole.particles.pos[c][row]);
      EXPECT_EQ(mine.particles.vel[c][k], whole.particles.vel[c][row]);
    }
    EXPECT_EQ(mine.particles.mass[k], whole.particles.mass[row]);
    EXPECT_EQ(mine.particles.internal_energy[k], whole.particles.internal_energy[row]);
    EXPECT_EQ(mine.particles.h[k], whole.particles.h[row]);
  }
  EXPECT_EQ(gather_all(mine.particles.id), whole.particles.id);
  EXPECT_EQ(mine.has_smoothing_length, whole.has_smoothing_length);
  EXPECT_EQ(mine.box_size, whole.box_size);
  EXPECT_EQ(mine.time, whole.time);
}

// Halo (type 1) and star (type 4) particles beside the gas, IDs above the gas's: each rank reads
// its share of each type's group, the shares in rank order are the group's rows.
TEST_F(ParallelIo, CollisionlessIcSlicesCoverEachTypeInOrder) {
  const Particles all = global_particles(40, 13);
  Collisionless c;
  c.resize(101);
  for (std::size_t i = 0; i < c.size(); ++i) {
    c.id[i] = 1000 + 3 * i;  // none of the gas's: 13, then i 0x9E3779B97F4A7C15 + 13 mod 2^64
    c.type[i] = i % 4 == 0 ? 4 : 1;
    for (int a = 0; a < 3; ++a) c.pos[a][i] = 0.01 * static_cast<double>(i) + a;
    c.mass[i] = 1.0 + 1e-3 * static_cast<double>(i);
  }
  const fs::path file = dir_ / "mixed.hdf5";
  if (world_rank() == 0) write_snapshot(file, all, c, test_info());
  MPI_Barrier(MPI_COMM_WORLD);
  const InitialConditions whole = read_initial_conditions(file.string());
  const InitialConditions mine = read_initial_conditions(file.string(), MPI_COMM_WORLD);
  for (const int type : {1, 4}) {
    const Collisionless want = whole.collisionless.of_type(type);
    const Collisionless got = mine.collisionless.of_type(type);
    const std::uint64_t n = want.size(), r = world_rank(), p = world_size();
    ASSERT_EQ(got.size(), n * (r + 1) / p - n * r / p) << type;
    for (std::size_t k = 0; k < got.size(); ++k) {
      EXPECT_EQ(got.id[k], want.id[n * r / p + k]);
      EXPECT_EQ(got.pos[2][k], want.pos[2][n * r / p + k]);
      EXPECT_EQ(got.mass[k], want.mass[n * r / p + k]);
    }
    EXPECT_EQ(gather_all(got.id), want.id) << type;
  }
  EXPECT_EQ(gather_all(mine.particles.id), whole.particles.id);
}

TEST_F(ParallelIo, GadgetBinaryIcIsSlicedLikeHdf5) {
  const Particles all = global_particles(50, 10);
  const fs::path file = dir_ / "ic.gadget";
  if (world_rank() == 0) write_gadget_binary(file, all);
  MPI_Barrier(MPI_COMM_WORLD);
  const InitialConditions mine = read_initial_conditions(file.string(), MPI_COMM_WORLD);
  EXPECT_EQ(mine.total_count, 50u);
  EXPECT_EQ(gather_all(mine.particles.id), all.id);  // file order, split in rank order
  for (std::size_t k = 0; k < mine.particles.size(); ++k)
    EXPECT_EQ(mine.particles.pos[1][k], all.pos[1][mine.first_row + k]);
}

TEST_F(ParallelIo, DuplicateIdsInDifferentSlicesStopEveryRank) {
  Particles all = global_particles(64, 11);
  const fs::path file = write_ic(dir_, all);
  std::vector<std::uint64_t> ids = sorted_ids(all);
  ids.back() = ids.front();  // first and last row: different slices on 2 or more ranks
  patch(file, "/PartType0/ParticleIDs", ids);
  const std::string serial = serial_error(file);
  EXPECT_NE(serial.find("/PartType0/ParticleIDs: duplicate particle ID " + std::to_string(ids[0])),
            std::string::npos)
      << serial;
  EXPECT_EQ(parallel_error(file), serial);  // on every rank
}

TEST_F(ParallelIo, FirstBadDatasetIsReportedOnEveryRankAsInASerialRead) {
  const Particles all = global_particles(64, 12);
  const fs::path file = write_ic(dir_, all);
  // A NaN coordinate in the last row (the last rank's slice) and a NaN velocity in the first
  // (rank 0's): the serial reader stops at Coordinates, and so must every rank.
  std::vector<double> pos(3 * 64), vel(3 * 64);
  {
    const InitialConditions ic = read_initial_conditions(file.string());
    for (std::size_t i = 0; i < 64; ++i)
      for (int c = 0; c < 3; ++c) {
        pos[3 * i + c] = ic.particles.pos[c][i];
        vel[3 * i + c] = ic.particles.vel[c][i];
      }
  }
  pos[3 * 63 + 2] = std::numeric_limits<double>::quiet_NaN();
  vel[0] = std::numeric_limits<double>::infinity();
  patch(file, "/PartType0/Coordinates", pos);
  patch(file, "/PartType0/Velocities", vel);
  const std::string serial = serial_error(file);
  EXPECT_NE(serial.find("/PartType0/Coordinates: non-finite value"), std::string::npos) << serial;
  EXPECT_NE(serial.find("particle ID " + std::to_string(sorted_ids(all).back())), std::string::npos)
      << serial;
  EXPECT_EQ(parallel_error(file), serial);
}

TEST_F(ParallelIo, MissingIcFileFailsOnEveryRank) {
  const fs::path file = dir_ / "none.hdf5";
  const std::string what = parallel_error(file);
  EXPECT_EQ(what, serial_error(file));
  EXPECT_EQ(what.rfind(file.string() + ": no such file", 0), 0u) << what;
}
