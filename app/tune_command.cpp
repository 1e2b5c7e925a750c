// `ladrc-tune tune [JOB.json] [--out DIR] [--stage NAME] [--threads N] [--quiet]
//  [--log-jsonl FILE] [--rank-timeout S] | tune --resume DIR`: runs a tuning job (the
// built-in paper job when none is given), prints the tuned table, and writes the outputs of
// tune_outputs.hpp. Under an MPI launcher, rank 0 does all of that and the other ranks fly
// rollouts for it (tune_cluster.hpp).

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>

#include "app/commands.hpp"
#include "app/thread_option.hpp"
#include "cluster/tune_cluster.hpp"
#include "config/airframe_file.hpp"
#include "config/input_error.hpp"
#include "config/job_loader.hpp"
#include "config/plant_keys.hpp"
#include "output/directory_lock.hpp"
#include "output/output_error.hpp"
#include "output/output_path.hpp"
#include "output/progress.hpp"
#include "tuning/box_walls.hpp"
#include "tuning/checkpoint.hpp"
#include "tuning/tune_outputs.hpp"
#include "tuning/tuner.hpp"

namespace ladrc::app {
namespace {

struct TuneOptions {
  std::string job;
  std::string out = "out";
  std::string resume;
  bool resume_given = false;  // --resume "" is refused, not taken for no --resume
  bool out_given = false;
  std::string stage;
  std::string log_jsonl;
  int threads = 0;
  double rank_timeout = 60.0;
  bool quiet = false;
};

// Said in one write before the checkpoint is saved, and saved without fsync: after a rank
// ends, mpirun kills the others 1 s after its SIGTERM and may drop what they print late
// (docs/distributed.md).
void report_cluster_stop(const std::string& what, const std::string& out_dir) {
  const std::string message = "ladrc-tune: " + what + "; writing the checkpoint " +
                              tuning::Checkpoint::path_in(out_dir) + "\nresume with: ladrc-tune tune --resume " +
                              out_dir + " (on any number of ranks, or without mpirun: the result is the same)\n";
  std::cerr << message << std::flush;
}

// The validation flights decide nothing, but where the final gains do worse on them than
// the job's initial gains the user should hear of it, --quiet or not.
void warn_validated_worse(const tuning::ValidationOutcome& v) {
  for (const tuning::StageValidationOutcome& s : v.stages) {
    for (const tuning::ScenarioValidation& sc : s.scenarios) {
      if (!sc.worse_than_job_initial()) continue;
      std::cerr << "ladrc-tune: warning: stage " << s.stage << ", scenario " << sc.scenario
                << ": the final gains validate worse than the job-initial gains (mean cost " << sc.final.mean
                << " against " << sc.job_initial.mean << " over " << sc.flights
                << (sc.unseen ? " validation flights" : " training flights: the scenario has no noise")
                << "; metrics.json \"validation\")\n";
    }
  }
}

// The files on disk the job was read from, which --log-jsonl may not name: the job file,
// its scenario files and its initial gains file (Job::inputs); the built-in job's files are
// compiled in.
std::vector<std::string> job_input_files(const config::Job& job) {
  std::vector<std::string> files;
  for (const config::InputFile& f : job.inputs)
    if (f.path.rfind(config::kBuiltinPrefix, 0) != 0) files.push_back(f.path);
  return files;
}

int run(const TuneOptions& o) {
  check_threads(o.threads);
  if (!std::isfinite(o.rank_timeout) || o.rank_timeout <= 0.0)
    throw config::InputError("--rank-timeout: must be a number of seconds > 0, got " +
                             (std::ostringstream() << o.rank_timeout).str());
  // Every rank parsed the same command line; from here on only rank 0 reads files and
  // writes outputs, the others fly what it hands them.
  const std::unique_ptr<cluster::TuneCluster> cluster = cluster::join_tune_cluster(o.rank_timeout);
  if (cluster && cluster->rank() != 0) return cluster->serve(o.threads);
  tuning::Checkpoint checkpoint;
  config::Job job;
  std::string out_dir = o.out;
  std::optional<output::DirectoryLock> lock;
  if (o.resume_given) {
    if (o.resume.empty()) throw config::InputError("--resume: must name the directory of an interrupted run, got \"\"");
    if (!o.job.empty())
      throw config::InputError("--resume DIR takes the job from its checkpoint; do not also give " + o.job);
    // The outputs go where the checkpoint is, beside the previous outputs of the run.
    if (o.out_given)
      throw config::InputError("--out " + o.out + ": a resumed run writes its outputs to its --resume directory " +
                               o.resume + "; copy that directory first to keep it");
    // Locked before the checkpoint is read: a run still writing it (or committing its set)
    // holds the lock, and what it leaves is what the resume must start from.
    if (std::filesystem::is_directory(o.resume)) lock = tuning::lock_tune_directory(o.resume, "--resume");
    checkpoint = tuning::Checkpoint::load(o.resume);
    checkpoint.check_inputs(o.resume);
    job = config::parse_job(checkpoint.job_text, checkpoint.job_source, checkpoint.job_base_dir);
    checkpoint.check_job(job, o.resume);
    out_dir = o.resume;
  } else {
    // Validate everything before creating or touching any output.
    job = o.job.empty() ? config::builtin_job() : config::load_job(o.job);
    checkpoint.job_text = job.text;
    checkpoint.job_source = job.source;
    checkpoint.job_base_dir = o.job.empty() ? "" : std::filesystem::absolute(o.job).parent_path().string();
    checkpoint.only_stage = o.stage;
    checkpoint.inputs = job.inputs;
  }
  const std::string only_stage = o.resume_given ? checkpoint.only_stage : o.stage;
  if (!o.stage.empty() && o.resume_given && o.stage != checkpoint.only_stage)
    throw config::InputError(
        "--stage " + o.stage + ": the checkpoint in " + o.resume + " was for " +
        (checkpoint.only_stage.empty() ? std::string("every stage") : "stage " + checkpoint.only_stage));
  if (!only_stage.empty()) {
    bool found = false;
    for (const config::StageSpec& s : job.stages) found |= s.name == only_stage;
    if (!found) {
      std::string names;
      for (const config::StageSpec& s : job.stages) names += " " + s.name;
      throw config::InputError("--stage " + only_stage + ": no such stage in " + job.source + "; stages are" + names);
    }
  }
  // Every output is checked before anything is created: a refused --log-jsonl leaves no --out.
  if (!o.log_jsonl.empty()) {
    output::check_output_path(o.log_jsonl, "--log-jsonl");
    std::vector<std::string> inputs = job_input_files(job);
    if (!o.resume.empty()) inputs.push_back(tuning::Checkpoint::path_in(o.resume));
    output::refuse_input_as_output(o.log_jsonl, "--log-jsonl", inputs);
  }
  // A set name that is also an input (initial_gains: out/gains.json) would change what the
  // checkpoint hashed, and a resume after a failed commit would then be refused.
  {
    const std::vector<std::string> inputs = job_input_files(job);
    for (const std::string& name : tuning::tune_output_names())
      output::refuse_input_as_output((std::filesystem::path(out_dir) / name).string(), "--out", inputs);
  }
  if (lock)
    tuning::settle_tune_directory(*lock, out_dir);
  else
    lock.emplace(tuning::claim_tune_directory(out_dir, "--out"));
  if (cluster) cluster->share_job(checkpoint, job, o.threads);

  const bool terminal = !o.quiet && ::isatty(STDERR_FILENO);
  output::Progress progress(terminal, o.log_jsonl);
  tuning::TuneSettings settings;
  settings.out_dir = out_dir;
  settings.threads = o.threads;
  settings.only_stage = only_stage;
  settings.progress = &progress;
  settings.evaluator = cluster ? cluster->evaluator() : nullptr;
  tuning::install_stop_handlers();
  tuning::TuneOutcome outcome;
  try {
    outcome = tuning::run_tune(job, settings, checkpoint);
  } catch (const tuning::Interrupted& e) {
    if (!cluster) {
      std::cerr << "ladrc-tune: " << e.what() << "; checkpoint written to " << tuning::Checkpoint::path_in(out_dir)
                << "\nresume with: ladrc-tune tune --resume " << out_dir << "\n";
      return config::kExitInterrupted;
    }
    // A distributed batch stops mid-way (its ranks may be gone), before the tuner could
    // save: the checkpoint holds the completed batches only, the state it saves anyway.
    report_cluster_stop(std::string(e.what()) +
                            ": mpirun sends SIGTERM to every rank when one of them ends, so a rank "
                            "may have died",
                        out_dir);
    checkpoint.save(out_dir, false);
    std::cerr << "ladrc-tune: checkpoint written\n";
    cluster->abort(config::kExitInterrupted);
  } catch (const cluster::ClusterFailure& e) {
    report_cluster_stop(std::string("error: ") + e.what(), out_dir);
    checkpoint.save(out_dir, false);
    std::cerr << "ladrc-tune: checkpoint written\n";
    cluster->abort(config::kExitInternalError);
  }
  if (cluster) {
    outcome.ranks = cluster->size();
    outcome.layout = cluster->layout();
  }
  // With --log-jsonl -, stdout carries JSON lines only, for a reader that parses each line.
  std::ostream& human = o.log_jsonl == output::kStandardOutputPath ? std::cerr : std::cout;
  try {
    tuning::write_tune_outputs(out_dir, job, outcome, checkpoint);
  } catch (const output::OutputError&) {
    // The set (or, after it, the checkpoint marking it complete) could not be written; the
    // table on stdout is then a copy of the result that survives, and a resume rewrites both.
    if (!o.quiet) human << tuning::table_markdown(job, outcome);
    throw;
  }
  // Said even with --quiet: a wall is a fact about the gains, not progress.
  for (const tuning::GainAtWall& w : tuning::gains_at_walls(job, outcome))
    std::cerr << "ladrc-tune: warning: " << tuning::describe(w) << ": the box, not the flights, chose it\n";
  warn_validated_worse(outcome.validation);
  if (cluster && !o.quiet) std::cerr << "ladrc-tune: " << cluster->statistics(outcome.wall_seconds) << "\n";
  if (!o.quiet) {
    human << tuning::table_markdown(job, outcome);
    human << "outputs in " << out_dir << ": gains.json table.md table.csv gains.hpp history.csv metrics.json\n";
  }
  return config::kExitSuccess;
}

}  // namespace

void add_tune_command(CLI::App& root, int& exit_code) {
  auto options = std::make_shared<TuneOptions>();
  CLI::App* sub =
      root.add_subcommand("tune", "Tune the LADRC gains of a job (default: the paper's job, configs/paper.json)");
  sub->add_option("job", options->job, "Job file (docs/jobs.md); omitted: the built-in paper job");
  CLI::Option* out = sub->add_option("--out", options->out, "Output directory (default ./out)");
  CLI::Option* resume =
      sub->add_option("--resume", options->resume, "Continue the interrupted run whose outputs are in DIR");
  sub->add_option("--stage", options->stage, "Run this stage alone, from the job's initial gains");
  sub->add_option("--threads", options->threads, "Threads (default: the job's, 0 = every core)");
  sub->add_option("--log-jsonl", options->log_jsonl, "Write progress as one JSON object per line to FILE");
  sub->add_option("--rank-timeout", options->rank_timeout,
                  "Under MPI: seconds rank 0 waits for a rank's rollouts before ending the job as lost (default 60)");
  sub->add_flag("--quiet", options->quiet, "No progress and no table on stdout");
  sub->callback([options, out, resume, &exit_code] {
    options->out_given = out->count() > 0;
    options->resume_given = resume->count() > 0;
    exit_code = run(*options);
  });
}

void add_validate_command(CLI::App& root, int& exit_code) {
  auto job = std::make_shared<std::string>();
  CLI::App* sub = root.add_subcommand("validate", "Check a job file and report every problem with its JSON pointer");
  sub->add_option("job", *job, "Job file, or an airframe file (configs/airframes/*.json)")->required();
  sub->callback([job, &exit_code] {
    // An airframe file has no stages and only an airframe's keys; anything else is read as a
    // job, so that a job lacking its stages is told so.
    if (config::looks_like_airframe(config::read_json_file(*job))) {
      const config::AirframeFile airframe = config::load_airframe_file(*job);  // InputError: exit 2
      std::cout << *job << ": valid airframe \"" << airframe.name << "\": m = " << config::shortest(airframe.plant.mass)
                << " kg, Ts = " << config::shortest(airframe.plant.sample_time)
                << " s, w_max = " << config::shortest(airframe.plant.max_rotor_speed()) << " rad/s\n";
      exit_code = config::kExitSuccess;
      return;
    }
    const config::Job parsed = config::load_job(*job);  // throws InputError (exit 2) with every problem
    std::size_t scenarios = 0;
    for (const config::StageSpec& s : parsed.stages) scenarios += s.scenarios.size();
    std::cout << *job << ": valid job \"" << parsed.name << "\" with " << parsed.stages.size() << " stage(s) and "
              << scenarios << " stage scenario(s)";
    if (!parsed.airframe_source.empty()) std::cout << ", airframe from " << parsed.airframe_source;
    std::cout << "\n";
    // Not a problem (a scenario's plant keys take precedence, docs/jobs.md), but a job's
    // airframe replaced for some flights should not go unseen.
    for (const config::PlantOverride& p : parsed.plant_overrides)
      std::cout << "note: " << p.at << ": scenario " << p.scenario << " overrides the job's airframe: " << p.changes
                << "\n";
    exit_code = config::kExitSuccess;
  });
}

}  // namespace ladrc::app
