// SPDX-License-Identifier: MIT
// The collective checkpoint on 1, 2 and 4 ranks: every rank writes its own slab into one file and
// reads its own back bit for bit; read as another rank count, the shares hold every particle once
// with its contacts, and as a run's initial state an equal block; damage in one block is refused
// on every rank with the same line; and no rank holds more of a checkpoint than its own particles
// plus a few values per rank.
#include <gtest/gtest.h>
#include <mpi.h>

#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>

#include "../../src/app/start_state.hpp"
#include "../../src/app/state_checkpoint.hpp"
#include "bagnold/config/load.hpp"
#include "bagnold/diagnostics/bin_sums.hpp"
#include "bagnold/diagnostics/bins.hpp"
#include "bagnold/diagnostics/chute_statistics.hpp"
#include "lattice_chute.hpp"

namespace bagnold {
namespace {

namespace fs = std::filesystem;

int rank_of_world() {
  int r = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &r);
  return r;
}

// One folder for all ranks of this run, named by rank 0's pid so that runs on 1, 2 and 4 ranks
// side by side do not share files; removed when the tests end.
const std::string& shared_dir() {
  static const std::string dir = [] {
    long pid = rank_of_world() == 0 ? static_cast<long>(getpid()) : 0;
    MPI_Bcast(&pid, 1, MPI_LONG, 0, MPI_COMM_WORLD);
    std::string d = (fs::temp_directory_path() / ("bagnold_mpi_checkpoint_" + std::to_string(pid))).string();
    if (rank_of_world() == 0) fs::create_directories(d);
    MPI_Barrier(MPI_COMM_WORLD);
    return d;
  }();
  return dir;
}

std::string shared_path(const std::string& name) { return shared_dir() + "/" + name; }

class RemoveSharedDir : public ::testing::Environment {
  void TearDown() override {
    const std::string& dir = shared_dir();
    MPI_Barrier(MPI_COMM_WORLD);
    if (rank_of_world() == 0) fs::remove_all(dir);
  }
};
[[maybe_unused]] ::testing::Environment* const kRemoveSharedDir =
    ::testing::AddGlobalTestEnvironment(new RemoveSharedDir);

TEST(CollectiveCheckpoint, EachRankWritesItsSlabAndRankZeroTheRest) {
  const auto comm = parallel::Communicator::world();
  const std::string path = shared_path("slabs.h5");
  io::CheckpointData d;
  const std::uint64_t r = static_cast<std::uint64_t>(comm.rank());
  d.integers["id"].assign(r + 1, r);  // rank r gives r + 1 values, each r
  d.reals["v"] = std::vector<double>(3 * (r + 1), 0.5 + static_cast<double>(r));
  d.columns["v"] = 3;
  d.distributed = {"id", "v"};
  d.reals["time"] = {static_cast<double>(r)};  // only rank 0's is written
  d.attributes["who"] = "rank " + std::to_string(r);
  io::write_checkpoint(path, d, MPI_COMM_WORLD);
  const io::CheckpointReader file(path, MPI_COMM_WORLD);
  EXPECT_EQ(file.format(), 4);
  EXPECT_EQ(file.attributes().at("who"), "rank 0");
  EXPECT_EQ(file.reals("time"), std::vector<double>{0.0});
  const std::uint64_t before = r * (r + 1) / 2;
  EXPECT_EQ(file.integers("id", before, r + 1), d.integers["id"]);
  EXPECT_EQ(file.reals("v", 3 * before, 3 * (r + 1)), d.reals["v"]);
  const auto p = static_cast<std::uint64_t>(comm.size());
  EXPECT_EQ(file.integer_count("id"), p * (p + 1) / 2);
}

TEST(CollectiveCheckpoint, ADamagedBlockIsRefusedOnEveryRankBeforeHdf5Opens) {
  const auto comm = parallel::Communicator::world();
  const std::string path = shared_path("damaged.h5");
  io::CheckpointData d;
  d.reals["big"] = std::vector<double>(200000, 1.0 + comm.rank());  // 1.6 MB a rank: several blocks
  d.distributed = {"big"};
  io::write_checkpoint(path, d, MPI_COMM_WORLD);
  if (comm.rank() == 0) {  // one byte in the last block, which the last rank verifies
    std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
    std::string header(512, '\0');
    f.read(header.data(), 512);
    const std::streamoff at = std::stoll(header.substr(header.find("hdf5_end ") + 9)) - 100;
    f.seekg(at);
    char c = 0;
    f.read(&c, 1);
    c = static_cast<char>(c ^ 0x40);
    f.seekp(at);
    f.write(&c, 1);
  }
  MPI_Barrier(MPI_COMM_WORLD);
  std::string message;
  try {
    io::CheckpointReader file(path, MPI_COMM_WORLD);
  } catch (const io::BadCheckpoint& e) {
    message = e.what();
  }
  EXPECT_TRUE(message.starts_with(path + ": checksum mismatch in block ")) << message;
  EXPECT_EQ(comm.first_message(message), message);  // the same line on every rank
}

// A flowing lattice chute, stepped until it has contacts, on however many ranks the test has.
struct Chute {
  config::Scene scene;
  dem::State state;
  std::vector<double> statistics;
  std::size_t block = 0;
  parallel::OwnershipMap map;
};

Chute stepped_chute(const parallel::Communicator& comm) {
  Chute c;
  c.scene = bench::lattice_scene(3000);
  c.state = bench::lattice_chute(c.scene, 3000);
  bench::keep_block(c.state, comm.rank(), comm.size());
  dem::Engine engine(c.scene, c.state, comm);
  for (int n = 0; n < 60; ++n) engine.step();
  engine.store();
  const double base_top = comm.max(diagnostics::base_top(c.state.particles));
  diagnostics::ChuteStatistics stats(c.scene, diagnostics::chute_bins(c.scene, base_top));
  c.statistics = stats.pack();
  c.block = diagnostics::BinSums(stats.bins().count).values().size();
  c.map = engine.ownership();
  return c;
}

// A rank's own share of a checkpoint: 21 values per particle (id, frozen, contact offset, six
// vectors), 4 per contact (partner, spring), its statistics twice (its own and the sums over
// ranks), the ownership map, the attribute text; 4 KiB for names and scalars.
std::uint64_t own_share_bytes(const Chute& c, const io::CheckpointData& d) {
  std::uint64_t text = 0;
  for (const auto& [k, v] : d.attributes) text += k.size() + v.size();
  return 8 * (21 * c.state.particles.n_owned + 4 * c.state.contacts.size() + 2 * c.statistics.size() +
              c.map.owner.size() + c.map.y_edges.size()) +
         text + 4096;
}

TEST(CollectiveCheckpoint, TheChuteContinuesBitForBitOnAsManyRanksAndNoRankHoldsMoreThanItsShare) {
  const auto comm = parallel::Communicator::world();
  const Chute c = stepped_chute(comm);
  const std::string path = shared_path("chute.h5");
  const io::CheckpointData mine = app::rank_checkpoint(c.scene, c.state, c.statistics, c.block, &c.map, comm);
  EXPECT_LE(io::payload_bytes(mine), own_share_bytes(c, mine)) << "rank " << comm.rank() << " holds more than its own";
  io::write_checkpoint(path, mine, MPI_COMM_WORLD);

  const io::CheckpointReader file(path, MPI_COMM_WORLD);
  const app::RankShare share = app::read_rank_share(file, comm.rank(), comm.size());
  EXPECT_TRUE(share.own);
  EXPECT_LE(io::payload_bytes(share.data), own_share_bytes(c, share.data));
  const dem::State back = app::state_from_checkpoint(share.data, path);
  const Particles &a = c.state.particles, &b = back.particles;
  ASSERT_EQ(a.n_owned, b.n_owned);
  for (std::size_t i = 0; i < a.n_owned; ++i) {
    ASSERT_EQ(a.id[i], b.id[i]);
    ASSERT_EQ(std::memcmp(&a.position[i], &b.position[i], sizeof(Vec3)), 0) << i;
    ASSERT_EQ(std::memcmp(&a.velocity[i], &b.velocity[i], sizeof(Vec3)), 0) << i;
    ASSERT_EQ(std::memcmp(&a.force[i], &b.force[i], sizeof(Vec3)), 0) << i;
  }
  EXPECT_EQ(std::vector<std::uint32_t>(back.contacts.offset), c.state.contacts.offset);
  EXPECT_EQ(back.contacts.partner_id, c.state.contacts.partner_id);
  ASSERT_EQ(back.contacts.u_t.size(), c.state.contacts.u_t.size());
  EXPECT_EQ(std::memcmp(back.contacts.u_t.data(), c.state.contacts.u_t.data(), back.contacts.u_t.size() * sizeof(Vec3)), 0);
  // Each rank its own statistics back, not the sums over ranks (a restart on as many ranks).
  EXPECT_EQ(app::restored_statistics(share.data, c.block, comm.rank(), comm.size()), c.statistics);
}

TEST(CollectiveCheckpoint, ReadOnAnotherRankCountTheSharesHoldEveryParticleOnceWithItsContacts) {
  const auto comm = parallel::Communicator::world();
  const Chute c = stepped_chute(comm);
  const std::string path = shared_path("chute_other.h5");
  io::write_checkpoint(path, app::rank_checkpoint(c.scene, c.state, c.statistics, c.block, &c.map, comm), MPI_COMM_WORLD);
  const io::CheckpointReader file(path, MPI_COMM_WORLD);
  const std::uint64_t particles = comm.sum(static_cast<std::uint64_t>(c.state.particles.n_owned));
  const std::uint64_t contacts = comm.sum(static_cast<std::uint64_t>(c.state.contacts.size()));
  for (const int ranks : {1, 3, 5}) {
    if (ranks == comm.size()) continue;
    std::set<std::uint64_t> ids;
    std::uint64_t seen = 0, springs = 0;
    for (int r = 0; r < ranks; ++r) {  // every share on every rank: the file is small
      const app::RankShare share = app::read_rank_share(file, r, ranks);
      EXPECT_FALSE(share.own);
      const dem::State s = app::state_from_checkpoint(share.data, path);
      EXPECT_LE(s.particles.n_owned, particles / ranks + 1);
      EXPECT_TRUE(s.position_at_build.empty());  // lists are rebuilt: not bit for bit
      ids.insert(s.particles.id.begin(), s.particles.id.begin() + static_cast<std::ptrdiff_t>(s.particles.n_owned));
      seen += s.particles.n_owned;
      springs += s.contacts.size();
    }
    EXPECT_EQ(seen, particles) << ranks << " ranks";
    EXPECT_EQ(ids.size(), particles) << ranks << " ranks";
    EXPECT_EQ(springs, contacts) << ranks << " ranks";
  }
}

// run.initial (a new run from a saved state): each rank holds an equal block of the particles,
// never the whole state, whatever rank count wrote the file.
TEST(CollectiveCheckpoint, AsARunsInitialStateEachRankReadsAnEqualBlock) {
  const auto comm = parallel::Communicator::world();
  const Chute c = stepped_chute(comm);
  const std::string path = shared_path("initial.h5");
  io::write_checkpoint(path, app::rank_checkpoint(c.scene, c.state, c.statistics, c.block, &c.map, comm), MPI_COMM_WORLD);
  const std::uint64_t particles = comm.sum(static_cast<std::uint64_t>(c.state.particles.n_owned));
  config::Scene scene = c.scene;
  scene.run.initial = path;
  std::uint64_t flowing = 0;
  for (std::size_t i = 0; i < c.state.particles.n_owned; ++i) flowing += !c.state.particles.frozen[i];
  scene.particles.count = static_cast<std::int64_t>(comm.sum(flowing));
  const app::StartState start = app::start_state(scene, "", nullptr, comm);
  EXPECT_FALSE(start.whole);
  const auto r = static_cast<std::uint64_t>(comm.rank()), p = static_cast<std::uint64_t>(comm.size());
  EXPECT_EQ(start.state.particles.n_owned, particles * (r + 1) / p - particles * r / p);
  EXPECT_EQ(comm.sum(static_cast<std::uint64_t>(start.state.particles.n_owned)), particles);
  EXPECT_EQ(start.state.step, 0);
  EXPECT_TRUE(start.state.position_at_build.empty());
  EXPECT_EQ(start.origin, "initial " + path);
}

}  // namespace
}  // namespace bagnold
