// join_tune_cluster with MPI: the ranks of one `tune` run (tune_cluster.hpp,
// docs/distributed.md). Rank 0 runs the tuner; its StageEvaluator (tuning/stage_evaluator.hpp)
// spreads every live batch's (candidate, scenario) rollouts over all ranks with
// distributed::Farm and aggregates them with StageObjective::aggregate, exactly as a single
// process does.
//
// Commands rank 0 sends (the first word of a kCommand body):
//   kLoadJob    {job text, source, base dir}  -> reply {tool build, threads, host}
//   kBeginStage {stage index, base gains}     -> reply {scenario costs of the base gains}
//   kBatch      {batch id, rows, points}      (no reply; sent with a rank's first chunk of it)
// The kBeginStage reply is a check, not a result: a rank whose scenario files or build
// differ from rank 0's would fly other rollouts, and the costs of the base gains show it
// before any of them reaches the optimiser.

#include <time.h>

#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <optional>

#include "cluster/launcher_env.hpp"
#include "cluster/tune_cluster.hpp"
#include "config/input_error.hpp"
#include "config/job_loader.hpp"
#include "distributed/link.hpp"
#include "distributed/mpi_runtime.hpp"
#include "distributed/work_farm.hpp"
#include "output/version.hpp"
#include "tuning/stage_evaluator.hpp"
#include "tuning/stage_setup.hpp"
#include "tuning/tuner.hpp"

namespace ladrc::cluster {
namespace {

namespace dist = ladrc::distributed;
using Clock = std::chrono::steady_clock;

enum Command : std::uint64_t { kLoadJob = 1, kBeginStage = 2, kBatch = 3 };
constexpr std::uint64_t kBadInputFailure = 1;  // failure kind: the worker threw InputError

// The build every rank must run: one tool version from one compiler, so that a rollout's
// floating-point result is the same wherever it is flown.
std::string build_id() { return std::string(output::kToolVersion) + " / " + __VERSION__; }

double process_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

void put_gains(dist::Packet& p, const objectives::LadrcGainSet& g) {
  for (const auto& l : g) p.put_f64(l.b0).put_f64(l.w0).put_f64(l.wc);
}

objectives::LadrcGainSet take_gains(dist::Packet& p) {
  objectives::LadrcGainSet g{};
  for (auto& l : g) {
    l.b0 = p.f64();
    l.w0 = p.f64();
    l.wc = p.f64();
  }
  return g;
}

// A worker rank: the job and the stage objective rank 0 told it of, and the current batch.
class TuneWorker final : public dist::FarmHandler {
 public:
  explicit TuneWorker(int threads_option, std::string host) : threads_option_(threads_option), host_(std::move(host)) {}

  std::optional<dist::Packet> command(dist::Packet& body) override {
    switch (body.u64()) {
      case kLoadJob: {
        const std::string text = body.string(), source = body.string(), base_dir = body.string();
        job_ = config::parse_job(text, source, base_dir);
        threads_ = tuning::resolve_threads(threads_option_, *job_);
        dist::Packet reply;
        reply.put_string(build_id()).put_u64(static_cast<std::uint64_t>(threads_)).put_string(host_);
        return reply;
      }
      case kBeginStage: {
        if (!job_) throw std::runtime_error("stage begun before the job was loaded");
        const std::uint64_t index = body.u64();
        if (index >= job_->stages.size())
          throw std::runtime_error("stage index " + std::to_string(index) + " out of the job");
        const objectives::LadrcGainSet base = take_gains(body);
        objective_ = tuning::make_stage_objective(*job_, job_->stages[index], base, threads_);
        dist::Packet reply;
        reply.put_f64s(objective_->scenario_costs(base));
        return reply;
      }
      case kBatch: {
        batch_ = body.u64();
        const auto rows = static_cast<Eigen::Index>(body.u64());
        const std::vector<double> values = body.f64s();
        if (rows <= 0 || values.size() % static_cast<std::size_t>(rows) != 0)
          throw std::runtime_error("batch of a bad shape");
        points_ =
            Eigen::Map<const Eigen::MatrixXd>(values.data(), rows, static_cast<Eigen::Index>(values.size()) / rows);
        return std::nullopt;
      }
      default:
        throw std::runtime_error("unknown command from rank 0");
    }
  }

  void compute(std::uint64_t job, std::size_t first, std::size_t last, std::span<double> out) override {
    if (!objective_ || job != batch_)
      throw std::runtime_error("chunk of batch " + std::to_string(job) + ", which this rank does not hold");
    objective_->fly_pairs(points_, first, last, out);
  }

  std::uint64_t failure_kind(const std::exception& e) const override {
    return dynamic_cast<const config::InputError*>(&e) != nullptr ? kBadInputFailure : 0;
  }

 private:
  int threads_option_;
  std::string host_;
  std::optional<config::Job> job_;
  int threads_ = 1;
  std::unique_ptr<objectives::StageObjective> objective_;
  std::uint64_t batch_ = 0;
  Eigen::MatrixXd points_;
};

// What a failure on another rank means to the user of rank 0.
[[noreturn]] void rethrow_as_app_error(const std::string& context) {
  try {
    throw;
  } catch (const dist::RankLost& e) {
    throw ClusterFailure(context + ": " + e.what());
  } catch (const dist::RemoteFailure& e) {
    const std::string what = context + ": rank " + std::to_string(e.rank()) + ": " + e.what();
    if (e.kind() == kBadInputFailure) throw config::InputError(what);
    throw std::runtime_error(what);
  }
}

class MpiStageEvaluator final : public tuning::StageEvaluator {
 public:
  MpiStageEvaluator(dist::Farm& farm, const std::vector<std::string>& hosts) : farm_(farm), hosts_(hosts) {}
  void set_job(const config::Job& job, int threads) {
    job_ = &job;
    threads_ = threads;
  }

  void begin_stage(std::size_t stage_index, const objectives::StageObjective& objective) override {
    stage_index_ = stage_index;
    base_ = objective.base();
    stage_sent_ = false;  // sent with the first live batch: a replayed stage needs no worker
    stage_batches_ = 0;
  }

  void evaluate(const objectives::StageObjective& objective, const Eigen::MatrixXd& points, std::span<double> costs,
                std::span<double> per_flight) override {
    ++stage_batches_;
    const std::string context = "stage " + stage_name() + ", live batch " + std::to_string(stage_batches_);
    const auto check_stop = [&] {
      if (tuning::g_stop_requested)
        throw tuning::Interrupted("interrupted during " + context + " (a signal reached rank 0)");
    };
    try {
      if (!stage_sent_) {
        send_stage(objective, check_stop);
        stage_sent_ = true;
      }
      ++batch_;
      dist::Packet batch;
      batch.put_u64(kBatch).put_u64(batch_).put_u64(static_cast<std::uint64_t>(points.rows()));
      batch.put_f64s(std::span<const double>(points.data(), static_cast<std::size_t>(points.size())));
      const std::size_t pairs = static_cast<std::size_t>(points.cols()) * objective.scenarios().size();
      if (!per_flight.empty() && per_flight.size() != pairs) throw std::invalid_argument("per_flight: wrong size");
      std::vector<double> own(per_flight.empty() ? pairs : 0);
      const std::span<double> pair_costs = per_flight.empty() ? std::span<double>(own) : per_flight;
      const auto start = Clock::now();
      const double start_cpu = process_cpu_seconds();
      farm_.run(
          batch_, &batch, pair_costs, static_cast<std::size_t>(threads_),
          [&](std::size_t first, std::size_t last, std::span<double> out) {
            const double local_start = process_cpu_seconds();
            objective.fly_pairs(points, first, last, out);
            local_cpu_seconds_ += process_cpu_seconds() - local_start;
            local_pairs_ += last - first;
          },
          check_stop);
      farm_seconds_ += std::chrono::duration<double>(Clock::now() - start).count();
      farm_cpu_seconds_ += process_cpu_seconds() - start_cpu;
      pairs_ += pairs;
      objective.aggregate(points, pair_costs, costs);
    } catch (const dist::RankLost&) {
      rethrow_as_app_error(context);
    } catch (const dist::RemoteFailure&) {
      rethrow_as_app_error(context);
    }
  }

  // CPU figures are rank 0's process CPU time (all its threads): on a shared machine they
  // say what the work costs, where wall time says how much of a core it was given.
  std::string statistics(double wall_seconds) const {
    char text[640];
    std::snprintf(
        text, sizeof text,
        "MPI: %llu live batches of %zu rollouts in all took %.2f s; rank 0 flew %zu of them (%.3f ms of CPU each) "
        "and took over %zu chunks from the other ranks; the rest of the run took %.2f s (%.2f s of CPU) on rank 0 "
        "alone",
        static_cast<unsigned long long>(batch_), pairs_, farm_seconds_, local_pairs_,
        local_pairs_ > 0 ? 1e3 * local_cpu_seconds_ / static_cast<double>(local_pairs_) : 0.0,
        farm_.chunks_taken_over(), wall_seconds - farm_seconds_,
        process_cpu_seconds() - start_cpu_ - farm_cpu_seconds_);
    return text;
  }

 private:
  void send_stage(const objectives::StageObjective& objective, const dist::WaitCallback& check_stop) {
    dist::Packet begin;
    begin.put_u64(kBeginStage).put_u64(stage_index_);
    put_gains(begin, base_);
    std::vector<dist::Packet> replies = farm_.command_all(begin, true, check_stop);
    const std::vector<double> mine = objective.scenario_costs(base_);
    for (std::size_t w = 0; w < replies.size(); ++w) {
      const std::vector<double> theirs = replies[w].f64s();
      for (std::size_t s = 0; s < mine.size(); ++s) {
        if (theirs.size() != mine.size() ||
            std::bit_cast<std::uint64_t>(theirs[s]) != std::bit_cast<std::uint64_t>(mine[s])) {
          throw config::InputError(
              "rank " + std::to_string(farm_.workers()[w].rank) + " on " + hosts_[w] +
              " flies other rollouts than rank 0: scenario " + objective.scenarios()[s].name + " of stage " +
              stage_name() + " costs " + std::to_string(s < theirs.size() ? theirs[s] : NAN) + " there and " +
              std::to_string(mine[s]) +
              " here with the same gains; every rank must run the same build and read the same scenario files");
        }
      }
    }
  }

  std::string stage_name() const { return job_ ? job_->stages.at(stage_index_).name : std::to_string(stage_index_); }

  dist::Farm& farm_;
  const std::vector<std::string>& hosts_;
  const config::Job* job_ = nullptr;
  int threads_ = 1;
  std::size_t stage_batches_ = 0;
  std::size_t stage_index_ = 0;
  objectives::LadrcGainSet base_{};
  bool stage_sent_ = false;
  std::uint64_t batch_ = 0;
  // For statistics(): rollouts flown in batches, and rank 0's part of them.
  std::size_t pairs_ = 0, local_pairs_ = 0;
  double farm_seconds_ = 0.0, farm_cpu_seconds_ = 0.0, local_cpu_seconds_ = 0.0;
  double start_cpu_ = process_cpu_seconds();
};

// A worker outlives SIGTERM and SIGINT by this long. When one rank dies, mpirun sends
// SIGTERM to all and SIGKILL 1 s later (odls_base_sigkill_timeout), but a child that exits
// in between cuts that second short (its SIGCHLD ends mpirun's wait): workers that died at
// once on SIGTERM left rank 0 no time to write its checkpoint. Rank 0 ends them sooner
// (MPI_Abort) once it has.
constexpr auto kWorkerGrace = std::chrono::seconds(10);
volatile std::sig_atomic_t g_worker_signalled = 0;

void hold_on_after_stop_signals() {
  struct sigaction action {};
  action.sa_handler = [](int) { g_worker_signalled = 1; };
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

std::vector<dist::FarmWorker> all_workers(int size) {
  std::vector<dist::FarmWorker> workers;
  for (int r = 1; r < size; ++r) workers.push_back({r, 1});
  return workers;
}

class MpiTuneCluster final : public TuneCluster {
 public:
  explicit MpiTuneCluster(double rank_timeout_seconds)
      : link_(rank_timeout_seconds), farm_(link_, all_workers(runtime_.size())), evaluator_(farm_, hosts_) {}

  ~MpiTuneCluster() override {
    if (runtime_.rank() != 0) return;
    try {
      farm_.shutdown();
    } catch (const std::exception&) {
      runtime_.abort(config::kExitInternalError);  // a rank is gone: MPI_Finalize could wait for it forever
    }
  }

  int rank() const override { return runtime_.rank(); }
  int size() const override { return runtime_.size(); }

  int serve(int threads_option) override {
    TuneWorker worker(threads_option, runtime_.host());
    hold_on_after_stop_signals();
    Clock::time_point first_seen{};
    dist::serve(link_, worker, [&] {
      if (!g_worker_signalled) return;
      const auto now = Clock::now();
      if (first_seen == Clock::time_point{}) first_seen = now;
      if (now - first_seen > kWorkerGrace) std::_Exit(config::kExitInterrupted);
    });
    return config::kExitSuccess;
  }

  void share_job(const tuning::Checkpoint& checkpoint, const config::Job& job, int threads_option) override {
    local_threads_ = tuning::resolve_threads(threads_option, job);
    evaluator_.set_job(job, local_threads_);
    dist::Packet load;
    load.put_u64(kLoadJob)
        .put_string(checkpoint.job_text)
        .put_string(checkpoint.job_source)
        .put_string(checkpoint.job_base_dir);
    std::vector<dist::Packet> replies;
    try {
      replies = farm_.command_all(load, true);
    } catch (const dist::RankLost&) {
      rethrow_as_app_error("loading the job on every rank");
    } catch (const dist::RemoteFailure&) {
      rethrow_as_app_error("loading the job on every rank");
    }
    for (std::size_t w = 0; w < replies.size(); ++w) {
      const std::string build = replies[w].string();
      const auto threads = replies[w].u64();
      hosts_.push_back(replies[w].string());
      if (build != build_id())
        throw config::InputError("rank " + std::to_string(farm_.workers()[w].rank) + " on " + hosts_.back() +
                                 " runs ladrc-tune " + build + ", rank 0 runs " + build_id() +
                                 ": every rank must run the same build");
      threads_.push_back(static_cast<int>(threads));
      farm_.set_threads(w, threads);
    }
  }

  tuning::StageEvaluator* evaluator() override { return runtime_.size() > 1 ? &evaluator_ : nullptr; }

  std::string layout() const override {
    int threads = local_threads_;
    std::vector<std::string> hosts{runtime_.host()};
    for (std::size_t w = 0; w < hosts_.size(); ++w) {
      threads += threads_[w];
      if (std::find(hosts.begin(), hosts.end(), hosts_[w]) == hosts.end()) hosts.push_back(hosts_[w]);
    }
    return std::to_string(runtime_.size()) + " MPI ranks with " + std::to_string(threads) + " threads in all on " +
           std::to_string(hosts.size()) + " host(s)";
  }

  std::string statistics(double wall_seconds) const override { return evaluator_.statistics(wall_seconds); }

  [[noreturn]] void abort(int exit_code) override { runtime_.abort(exit_code); }

 private:
  dist::MpiRuntime runtime_;  // first: initialised before, finalised after the rest
  dist::Link link_;
  dist::Farm farm_;
  std::vector<std::string> hosts_;
  std::vector<int> threads_;  // per worker
  int local_threads_ = 1;
  MpiStageEvaluator evaluator_;
};

}  // namespace

std::unique_ptr<TuneCluster> join_tune_cluster(double rank_timeout_seconds) {
  const std::optional<LaunchedRank> launched = launched_rank();
  if (!launched || (launched->rank == 0 && launched->size <= 1)) return nullptr;
  auto cluster = std::make_unique<MpiTuneCluster>(rank_timeout_seconds);
  if (cluster->size() == 1) {
    // srun without an MPI plugin starts N processes that each see a world of one.
    throw config::InputError("started as rank " + std::to_string(launched->rank) + " of " +
                             std::to_string(launched->size) + " (" + launched->launcher +
                             "), but MPI sees a single rank: the launcher did not wire the ranks "
                             "together (with SLURM use srun --mpi=pmix or --mpi=pmi2; docs/distributed.md)");
  }
  return cluster;
}

}  // namespace ladrc::cluster
