// Which launcher variables say that this process is one of several MPI ranks: what decides
// whether `tune` joins a cluster, and what a build without MPI refuses.

#include "cluster/launcher_env.hpp"

#include <gtest/gtest.h>

#include <map>
#include <string>

namespace ladrc::app {
namespace {

cluster::EnvLookup env(std::map<std::string, std::string> vars) {
  return [vars = std::move(vars)](const char* name) -> const char* {
    const auto it = vars.find(name);
    return it == vars.end() ? nullptr : it->second.c_str();
  };
}

TEST(LauncherEnv, NoLauncherVariableMeansNoLaunch) { EXPECT_FALSE(cluster::launched_rank(env({{"HOME", "/root"}}))); }

TEST(LauncherEnv, OpenMpiVariablesGiveRankAndSize) {
  const auto r = cluster::launched_rank(env({{"OMPI_COMM_WORLD_RANK", "2"}, {"OMPI_COMM_WORLD_SIZE", "3"}}));
  ASSERT_TRUE(r);
  EXPECT_EQ(r->rank, 2);
  EXPECT_EQ(r->size, 3);
  EXPECT_EQ(r->launcher, "OMPI_COMM_WORLD_RANK");
}

TEST(LauncherEnv, OpenMpiWinsOverTheSlurmAllocationAroundIt) {
  const auto r = cluster::launched_rank(env({{"SLURM_PROCID", "0"},
                                             {"SLURM_STEP_NUM_TASKS", "1"},
                                             {"OMPI_COMM_WORLD_RANK", "1"},
                                             {"OMPI_COMM_WORLD_SIZE", "4"}}));
  ASSERT_TRUE(r);
  EXPECT_EQ(r->rank, 1);
  EXPECT_EQ(r->size, 4);
}

TEST(LauncherEnv, PmiAndSrunAreRecognised) {
  const auto pmi = cluster::launched_rank(env({{"PMI_RANK", "0"}, {"PMI_SIZE", "8"}}));
  ASSERT_TRUE(pmi);
  EXPECT_EQ(pmi->size, 8);
  const auto pmix = cluster::launched_rank(env({{"PMIX_RANK", "3"}, {"SLURM_STEP_NUM_TASKS", "4"}}));
  ASSERT_TRUE(pmix);
  EXPECT_EQ(pmix->rank, 3);
  EXPECT_EQ(pmix->size, 4);
  const auto srun = cluster::launched_rank(env({{"SLURM_PROCID", "1"}}));
  ASSERT_TRUE(srun);
  EXPECT_EQ(srun->rank, 1);
  EXPECT_EQ(srun->size, 0);  // unknown
}

TEST(LauncherEnv, GarbageIsNotARank) {
  EXPECT_FALSE(cluster::launched_rank(env({{"OMPI_COMM_WORLD_RANK", "one"}})));
  EXPECT_FALSE(cluster::launched_rank(env({{"PMI_RANK", "-1"}})));
  EXPECT_FALSE(cluster::launched_rank(env({{"SLURM_PROCID", ""}})));
}

}  // namespace
}  // namespace ladrc::app
