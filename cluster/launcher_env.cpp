#include "cluster/launcher_env.hpp"

#include <charconv>
#include <cstdlib>
#include <cstring>

namespace ladrc::cluster {
namespace {

std::optional<int> count(const char* text) {
  if (text == nullptr || *text == '\0') return std::nullopt;
  int value = 0;
  const char* end = text + std::strlen(text);
  const auto [p, error] = std::from_chars(text, end, value);
  if (error != std::errc() || p != end || value < 0) return std::nullopt;
  return value;
}

}  // namespace

std::optional<LaunchedRank> launched_rank(const EnvLookup& getenv) {
  struct Pair {
    const char* rank;
    const char* size;
  };
  // Most specific first: under mpirun inside a SLURM allocation, Open MPI's own variables
  // describe the MPI job, SLURM's the allocation.
  constexpr Pair kPairs[] = {{"OMPI_COMM_WORLD_RANK", "OMPI_COMM_WORLD_SIZE"},
                             {"PMI_RANK", "PMI_SIZE"},
                             {"PMIX_RANK", "SLURM_STEP_NUM_TASKS"},
                             {"SLURM_PROCID", "SLURM_STEP_NUM_TASKS"}};
  for (const Pair& p : kPairs) {
    const std::optional<int> rank = count(getenv(p.rank));
    if (!rank) continue;
    const std::optional<int> size = count(getenv(p.size));
    return LaunchedRank{*rank, size.value_or(0), p.rank};
  }
  return std::nullopt;
}

std::optional<LaunchedRank> launched_rank() {
  return launched_rank([](const char* name) -> const char* { return std::getenv(name); });
}

}  // namespace ladrc::cluster
