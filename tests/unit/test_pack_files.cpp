// SPDX-License-Identifier: MIT
/// @file Pack files: bit-exact round trips through HDF5 and text, atomic writes, and clear errors
/// for truncated, corrupt and inconsistent files.
#include <gtest/gtest.h>

#include <hdf5.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fmt/format.h>

#include <cstring>
#include <filesystem>
#include <fstream>

#include "exporters/atomic_file.hpp"
#include "exporters/pack_file.hpp"
#include "packer/errors.hpp"
#include "packer/random.hpp"

namespace packforge::exporters {
namespace {

namespace fs = std::filesystem;

/// A fresh folder per test case.
fs::path scratch(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("packforge-test-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

/// A pack with awkward numbers (full-precision doubles, two species, every provenance field).
Pack sample_pack(const Domain& domain) {
  Pack pack = make_pack(domain, LengthUnit::um);
  pack.species.push_back({"aluminum 30 um", "Al", *default_material_properties("Al")});
  pack.provenance = {"packforge-ls", 0xdeadbeefcafe1234ULL, {{"algorithm", "T"}, {"initial_temperature", "1e-3"}}};
  Random rng(3);
  const Vec3 lo = domain.lower(), hi = domain.upper();
  for (int i = 0; i < 257; ++i) {
    Vec3 c{rng.uniform(lo.x, hi.x), rng.uniform(lo.y, hi.y), rng.uniform(lo.z, hi.z)};
    if (domain.kind() == DomainKind::cylinder) c.x = c.y = 0.1 * rng.uniform();
    pack.add(c, 0.01 + 0.1 * rng.uniform() / 3, static_cast<std::uint32_t>(i % 2));
  }
  return pack;
}

class PackFileRoundTrip : public ::testing::TestWithParam<std::tuple<int, const char*>> {};

TEST_P(PackFileRoundTrip, IsBitExact) {
  const Domain domains[] = {Domain::periodic_box({1, 2, 3.0000000000000004}), Domain::rigid_box({1, 1, 1}),
                            Domain::cylinder(1.0 / 3.0, 2, CylinderEnds::periodic),
                            Domain::cylinder(0.5, 2, CylinderEnds::rigid)};
  const auto [domain_index, extension] = GetParam();
  const Pack pack = sample_pack(domains[domain_index]);
  const fs::path file = scratch("roundtrip") / (std::string("pack") + extension);
  write_pack(file, pack);
  const Pack back = read_pack(file);
  EXPECT_EQ(back, pack);  // every double compared with ==, bit for bit
  for (const auto& entry : fs::directory_iterator(file.parent_path())) {
    EXPECT_EQ(entry.path().filename(), file.filename()) << "temporary file left behind";
  }
}

INSTANTIATE_TEST_SUITE_P(EachDomainAndFormat, PackFileRoundTrip,
                         ::testing::Combine(::testing::Values(0, 1, 2, 3), ::testing::Values(".h5", ".txt")));

TEST(PackFile, EmptyPackRoundTrips) {
  const Pack pack = make_pack(Domain::periodic_box({1, 1, 1}));
  const fs::path dir = scratch("empty");
  write_pack(dir / "e.h5", pack);
  write_pack(dir / "e.txt", pack);
  EXPECT_EQ(read_pack(dir / "e.h5"), pack);
  EXPECT_EQ(read_pack(dir / "e.txt"), pack);
}

/// Expects read_pack to throw an IoError whose message contains the file name and @p fragment.
void expect_rejected(const fs::path& file, const std::string& fragment) {
  try {
    read_pack(file);
    ADD_FAILURE() << file << " was accepted";
  } catch (const IoError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(file.string()), std::string::npos) << what;
    EXPECT_NE(what.find(fragment), std::string::npos) << what;
  }
}

TEST(PackFile, TruncatedHdf5IsRejected) {
  const fs::path dir = scratch("truncated");
  write_pack(dir / "p.h5", sample_pack(Domain::periodic_box({1, 1, 1})));
  fs::resize_file(dir / "p.h5", fs::file_size(dir / "p.h5") / 2);
  expect_rejected(dir / "p.h5", "");
}

TEST(PackFile, FlippedBitInRadiiIsCaughtByTheChecksum) {
  const fs::path dir = scratch("bitflip");
  const Pack pack = sample_pack(Domain::periodic_box({1, 1, 1}));
  write_pack(dir / "p.h5", pack);
  // Find the raw bytes of radius 100 in the file and flip one mantissa bit.
  std::string bytes;
  {
    std::ifstream in(dir / "p.h5", std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  char needle[sizeof(double)];
  std::memcpy(needle, &pack.radii[100], sizeof(double));
  const auto at = bytes.find(std::string(needle, sizeof(double)));
  ASSERT_NE(at, std::string::npos);
  bytes[at] = static_cast<char>(bytes[at] ^ 0x01);
  std::ofstream(dir / "p.h5", std::ios::binary) << bytes;
  expect_rejected(dir / "p.h5", "corrupt");
}

TEST(PackFile, InconsistentHdf5IsRejected) {
  const fs::path dir = scratch("inconsistent");
  const Pack pack = sample_pack(Domain::periodic_box({1, 1, 1}));
  write_pack(dir / "p.h5", pack);
  // Replace the radii with a shorter dataset, then with a negative radius.
  {
    hid_t f = H5Fopen((dir / "p.h5").c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    H5Ldelete(f, "/particles/radii", H5P_DEFAULT);
    const hsize_t n = 10;
    hid_t space = H5Screate_simple(1, &n, nullptr);
    hid_t set = H5Dcreate2(f, "/particles/radii", H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    std::vector<double> r(10, 0.01);
    H5Dwrite(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, r.data());
    H5Dclose(set);
    H5Sclose(space);
    H5Fclose(f);
  }
  expect_rejected(dir / "p.h5", "inconsistent dataset lengths");

  Pack negative = pack;
  negative.radii[5] = -negative.radii[5];
  EXPECT_THROW(write_pack(dir / "n.h5", negative), GeometryError);  // never written
}

TEST(PackFile, TextErrorsNameTheLine) {
  const fs::path dir = scratch("text");
  const Pack pack = sample_pack(Domain::periodic_box({1, 1, 1}));
  write_pack(dir / "p.txt", pack);
  std::ifstream in(dir / "p.txt");
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  auto write_lines = [&](const fs::path& p, const std::vector<std::string>& ls) {
    std::ofstream out(p);
    for (const auto& l : ls) out << l << "\n";
  };
  // Truncated: the last particles and the end marker lost.
  write_lines(dir / "cut.txt", {lines.begin(), lines.end() - 20});
  expect_rejected(dir / "cut.txt", "truncated");
  // Negative radius on a particle line.
  auto bad = lines;
  const std::size_t first_particle = lines.size() - 1 - pack.size();
  bad[first_particle + 3] = "0.5 0.5 0.5 -0.01 0";
  write_lines(dir / "neg.txt", bad);
  expect_rejected(dir / "neg.txt", "radius");
  // Unknown species index.
  bad = lines;
  bad[first_particle + 4] = "0.5 0.5 0.5 0.01 7";
  write_lines(dir / "species.txt", bad);
  expect_rejected(dir / "species.txt", "species index 7");
  // Garbage number.
  bad = lines;
  bad[first_particle] = "0.5 0.5 zero 0.01 0";
  write_lines(dir / "nan.txt", bad);
  expect_rejected(dir / "nan.txt", "nan.txt:" + std::to_string(first_particle + 1));
}

TEST(PackFile, NotAPackFile) {
  const fs::path dir = scratch("notapack");
  std::ofstream(dir / "x.h5") << "hello";
  expect_rejected(dir / "x.h5", "not an HDF5 file");
  expect_rejected(dir / "missing.h5", "no such file");
}

TEST(AtomicFile, FailedWriteLeavesTheOldFile) {
  const fs::path dir = scratch("atomic");
  write_text_atomically(dir / "a.txt", "old");
  EXPECT_THROW(write_atomically(dir / "a.txt",
                                [](const fs::path& tmp) {
                                  std::ofstream(tmp) << "half of the new";
                                  throw IoError("disk full");
                                }),
               IoError);
  std::ifstream in(dir / "a.txt");
  std::string content((std::istreambuf_iterator<char>(in)), {});
  EXPECT_EQ(content, "old");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator{}), 1);
}

TEST(AtomicFile, TemporaryNamesCarryTheWriterProcess) {
  EXPECT_EQ(partial_file_owner(".pack.h5.partial-4242"), 4242);
  EXPECT_EQ(partial_file_owner(".a.partial-1.partial-77"), 77);
  EXPECT_EQ(partial_file_owner("pack.h5.partial-4242"), 0);  // not hidden: a user's file
  EXPECT_EQ(partial_file_owner(".pack.h5.partial-"), 0);
  EXPECT_EQ(partial_file_owner(".pack.h5.partial-12x"), 0);
  EXPECT_EQ(partial_file_owner(".pack.h5"), 0);
}

/// The id of a process that has exited and been reaped, so that no process has it (until the
/// kernel reuses it, which takes a full turn of the pid space).
long dead_process_id() {
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  int status = 0;
  ::waitpid(child, &status, 0);
  return child;
}

TEST(AtomicFile, AbandonedTemporariesAreRemovedAndLiveOnesKept) {
  const fs::path dir = scratch("abandoned");
  fs::create_directories(dir / "mesh");
  const long dead = dead_process_id();
  const fs::path abandoned_top = dir / fmt::format(".pack.h5.partial-{}", dead);
  const fs::path abandoned_deep = dir / "mesh" / fmt::format(".mesh.msh.partial-{}", dead);
  const fs::path live = dir / fmt::format(".run.json.partial-{}", ::getppid());
  const fs::path own = dir / fmt::format(".report.html.partial-{}", ::getpid());
  const fs::path finished = dir / "pack.h5";
  for (const fs::path& p : {abandoned_top, abandoned_deep, live, own, finished}) std::ofstream(p) << "x";

  const std::vector<fs::path> removed = remove_abandoned_partial_files(dir);
  EXPECT_EQ(removed, (std::vector<fs::path>{abandoned_top, abandoned_deep}));
  EXPECT_FALSE(fs::exists(abandoned_top));
  EXPECT_FALSE(fs::exists(abandoned_deep));
  EXPECT_TRUE(fs::exists(live));
  EXPECT_TRUE(fs::exists(own));
  EXPECT_TRUE(fs::exists(finished));
  EXPECT_TRUE(remove_abandoned_partial_files(dir / "absent").empty());
}

}  // namespace
}  // namespace packforge::exporters
