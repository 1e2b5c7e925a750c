// `ladrc-tune report [--gains G] [--out DIR] [--retune] [--history H] [--markdown FILE]
// [--gnuplot PATH] [--scenarios DIR] [--traces] [--threads N] [--quiet]`: re-runs the
// paper's section-4 experiments (Figures 6-13, report/report_experiments.hpp) on a gain set,
// LADRC (+ fault processor) against the PID baseline, and writes report.md with one PNG per
// figure (gnuplot) and the claims table. Everything computed is written before gnuplot runs,
// so a missing or failing gnuplot costs the pictures only, and the report says so.

#include <sys/stat.h>

#include <chrono>
#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>

#include "app/commands.hpp"
#include "app/thread_option.hpp"
#include "config/gains_file.hpp"
#include "config/input_error.hpp"
#include "config/job_loader.hpp"
#include "output/atomic_file.hpp"
#include "output/directory_lock.hpp"
#include "output/gnuplot.hpp"
#include "output/output_directory.hpp"
#include "output/output_error.hpp"
#include "output/output_path.hpp"
#include "output/staged_directory.hpp"
#include "output/trace_csv.hpp"
#include "output/version.hpp"
#include "report/report_experiments.hpp"
#include "report/report_history.hpp"
#include "report/report_plot.hpp"
#include "tuning/checkpoint.hpp"
#include "tuning/tune_outputs.hpp"
#include "tuning/tuner.hpp"

namespace ladrc::app {
namespace {

namespace fs = std::filesystem;

constexpr const char* kShippedGains = "configs/gains/paper_tuned.json";

struct ReportOptions {
  std::string gains;
  std::string out = "report";
  bool retune = false;
  std::string history;
  std::string markdown;  // default OUT/report.md
  std::string gnuplot = "gnuplot";
  std::string scenarios;  // default: the built-in copies
  bool traces = false;
  int threads = 0;
  bool quiet = false;
};

// The shipped gains, from the working directory (a checkout) or else the source tree the
// binary was built from, so `build/bin/ladrc-tune report` works from anywhere in a clone.
std::string default_gains_path() {
  std::error_code error;
  if (fs::exists(kShippedGains, error)) return kShippedGains;
  const fs::path built = fs::path(LADRC_SOURCE_DIR) / kShippedGains;
  if (fs::exists(built, error)) return built.string();
  throw config::InputError(std::string("--gains: the default ") + kShippedGains +
                           " is neither in the working directory nor in " + LADRC_SOURCE_DIR +
                           "; give --gains FILE or --retune");
}

// history.csv beside a gains file: `<stem>.history.csv` (the shipped one), else the
// `history.csv` that `tune --out DIR` writes next to gains.json.
std::string default_history_for(const std::string& gains) {
  std::error_code error;
  const fs::path g(gains);
  const fs::path sibling = g.parent_path() / (g.stem().string() + ".history.csv");
  if (fs::exists(sibling, error)) return sibling.string();
  const fs::path plain = g.parent_path() / "history.csv";
  if (fs::exists(plain, error)) return plain.string();
  return "";
}

std::string provenance_line(const config::GainsFile& g) {
  if (!g.provenance.is_object()) return "no provenance recorded";
  std::ostringstream s;
  const char* keys[] = {"tool_version", "seed", "threads", "evaluations", "wall_seconds", "job"};
  bool first = true;
  for (const char* k : keys) {
    if (!g.provenance.contains(k)) continue;
    s << (first ? "" : ", ") << k << " "
      << (g.provenance[k].is_string() ? g.provenance[k].get<std::string>() : g.provenance[k].dump());
    first = false;
  }
  return first ? g.provenance.dump() : s.str();
}

std::string command_line(const ReportOptions& o, bool gains_given, bool history_given, bool markdown_given,
                         bool gnuplot_given, bool scenarios_given) {
  std::string c = "ladrc-tune report";
  if (gains_given) c += " --gains " + o.gains;
  if (o.retune) c += " --retune";
  if (history_given) c += " --history " + o.history;
  c += " --out " + o.out;
  if (markdown_given) c += " --markdown " + o.markdown;
  if (gnuplot_given) c += " --gnuplot " + o.gnuplot;
  if (scenarios_given) c += " --scenarios " + o.scenarios;
  if (o.traces) c += " --traces";
  return c;
}

// Gains the report flies: for --retune, the paper job is run first into OUT/tune. Empty
// when interrupted (the checkpoint is written; the caller exits 130 as `tune` does).
std::string retune(const ReportOptions& o) {
  const std::string dir = (fs::path(o.out) / "tune").string();
  const output::DirectoryLock lock = tuning::claim_tune_directory(dir, "--out");
  const config::Job job = config::builtin_job();
  tuning::Checkpoint checkpoint;
  checkpoint.job_text = job.text;
  checkpoint.job_source = job.source;
  checkpoint.inputs = job.inputs;
  tuning::TuneSettings settings;
  settings.out_dir = dir;
  settings.threads = o.threads;
  if (!o.quiet) std::cerr << "ladrc-tune report: --retune: running the paper job into " << dir << " (minutes)\n";
  tuning::install_stop_handlers();
  tuning::TuneOutcome outcome;
  try {
    outcome = tuning::run_tune(job, settings, checkpoint);
  } catch (const tuning::Interrupted& e) {
    // Same contract as `tune`: the checkpoint is written, resume finishes the job.
    std::cerr << "ladrc-tune: " << e.what() << "; resume with: ladrc-tune tune --resume " << dir
              << ", then ladrc-tune report --gains " << dir << "/gains.json\n";
    return "";
  }
  tuning::write_tune_outputs(dir, job, outcome, checkpoint);
  return (fs::path(dir) / "gains.json").string();
}

// `path` relative to the directory `dir` when it lies inside it (both resolved as far as
// they exist), nullopt when it lies elsewhere.
std::optional<fs::path> path_inside(const std::string& path, const std::string& dir) {
  std::error_code error;
  const fs::path relative = fs::weakly_canonical(fs::absolute(path), error).lexically_relative(dir);
  if (error || relative.empty() || *relative.begin() == "..") return std::nullopt;
  return relative;
}

// Whether `relative` (to --out) is one of the report's own outputs: what a new report
// replaces, and drops when it does not write it again (a picture not drawn this time).
bool is_report_output(const fs::path& relative) {
  const std::string top = relative.begin()->string();
  if (top == "claims.csv" || top == "claims.md" || top == "data" || top == "plots" || top == "traces") return true;
  if (std::next(relative.begin()) != relative.end()) return false;
  for (const std::string& stem : report::figure_stems())
    if (top == stem + ".png") return true;
  return false;
}

// An output of the report occupied by something it does not replace (a symlink, a FIFO, a
// directory where a file goes) is refused before any flight, as tune refuses its own.
void check_report_outputs(const std::string& out, const std::optional<fs::path>& markdown_in_out, bool traces) {
  std::vector<std::pair<fs::path, bool>> expected{
      {"claims.csv", false}, {"claims.md", false}, {"data", true}, {"plots", true}};
  if (traces) expected.emplace_back("traces", true);
  if (markdown_in_out) expected.emplace_back(*markdown_in_out, false);
  for (const std::string& stem : report::figure_stems()) {
    expected.emplace_back(stem + ".png", false);
    expected.emplace_back(fs::path("data") / (stem + ".dat"), false);
    expected.emplace_back(fs::path("plots") / (stem + ".gp"), false);
  }
  for (const auto& [name, directory] : expected) {
    const std::string path = (fs::path(out) / name).string();
    struct stat st {};
    if (::lstat(path.c_str(), &st) != 0) continue;
    if (directory ? S_ISDIR(st.st_mode) : S_ISREG(st.st_mode)) continue;
    throw config::InputError("--out " + path + ": exists and is " + output::file_type_name(st.st_mode) +
                             "; the report replaces only its own " + (directory ? "folders" : "files") +
                             ": remove it or choose another --out");
  }
}

std::string image_link(const std::string& markdown_path, const std::string& png_path) {
  const fs::path md_dir = fs::absolute(markdown_path).parent_path();
  return fs::relative(fs::absolute(png_path), md_dir).generic_string();
}

// The computed results of the report, in the stage: the claims, every figure's data and
// gnuplot script, and with --traces every flight's trace.
void write_tables_and_data(const fs::path& stage, const report::ReportContent& content, bool traces) {
  output::prepare_output_directory((stage / "data").string(), "--out");
  output::prepare_output_directory((stage / "plots").string(), "--out");
  output::write_file_atomically((stage / "claims.csv").string(), report::claims_csv(content.claims));
  output::write_file_atomically((stage / "claims.md").string(), report::claims_markdown(content.claims));
  for (const report::FigureSection& s : content.figures) {
    output::write_file_atomically((stage / "data" / (s.figure.stem + ".dat")).string(), report::figure_data(s.figure));
    output::write_file_atomically(
        (stage / "plots" / (s.figure.stem + ".gp")).string(),
        report::figure_script(s.figure, "../data/" + s.figure.stem + ".dat", "../" + s.figure.stem + ".png"));
  }
  if (!traces) return;
  output::prepare_output_directory((stage / "traces").string(), "--out");
  for (const report::Flight& f : content.flights) {
    std::string name = f.spec.id;
    for (char& c : name) c = c == '/' ? '_' : c;
    output::write_file_atomically((stage / "traces" / (name + ".csv")).string(),
                                  output::format_trace_csv(f.plant_parameters, f.columns, f.values));
  }
}

struct Pictures {
  bool have_gnuplot = false;
  std::string gnuplot_version;
  std::vector<output::PlotRun> runs;  // one per figure
  int drawn = 0;
};

// Every figure drawn by gnuplot inside the stage (a directory only this run writes into).
Pictures draw_pictures(const std::string& gnuplot, const fs::path& stage, const report::ReportContent& content) {
  Pictures p;
  p.have_gnuplot = output::gnuplot_available(gnuplot, &p.gnuplot_version);
  p.runs.resize(content.figures.size());
  for (std::size_t i = 0; i < content.figures.size() && p.have_gnuplot; ++i) {
    const std::string& stem = content.figures[i].figure.stem;
    p.runs[i] =
        output::run_gnuplot(gnuplot, (stage / "plots").string(), stem + ".gp", "../" + stem + ".png", stem + ".log");
    p.drawn += p.runs[i].drawn;
  }
  return p;
}

std::string report_markdown(const ReportOptions& o, const std::string& command, const config::GainsFile& tuned,
                            const std::string& history_path, bool scenarios_given, const report::ReportContent& content,
                            const Pictures& pictures) {
  std::ostringstream md;
  md << "# Reproduction of the paper's section 4 (Figures 6-13)\n\n"
     << "Generated by `ladrc-tune " << output::kToolVersion << "` with\n\n    " << command
     << "\n\nfrom the repository root. Do not edit by hand: re-run the command.\n\n"
     << "- Gains under test: `" << tuned.source << "` (" << provenance_line(tuned)
     << "); loops it does not list fly the hand-picked gains.\n"
     << "- Before optimisation (Fig. 6): the hand-picked set `configs/gains/hand_picked.json`, the paper job's "
        "`initial_gains`.\n"
     << "- Tuning history (Fig. 6 b): " << (history_path.empty() ? std::string("none") : "`" + history_path + "`")
     << ".\n"
     << "- Scenarios: "
     << (scenarios_given ? "`" + o.scenarios + "`"
                         : std::string("the built-in copies of `configs/scenarios/paper_*.json`"))
     << "; " << content.flights.size() << " flights.\n";
  if (!pictures.have_gnuplot) {
    md << "- **Plots: gnuplot was not found (`" << o.gnuplot
       << "` could not be started), so no PNG was drawn.** "
          "Every table below is complete; the figure data (`data/*.dat`) and gnuplot scripts (`plots/*.gp`) are "
          "written. Install gnuplot (Debian: `gnuplot-nox`, scripts/deps.sh) and re-run, or run `gnuplot NAME.gp` "
          "in `plots/`.\n";
  } else {
    md << "- Plots: " << pictures.drawn << " of " << content.figures.size() << " drawn with "
       << pictures.gnuplot_version << " (pngcairo).\n";
  }
  if (!content.warnings_markdown.empty()) md << "\n## Read this first\n\n" << content.warnings_markdown;
  md << "\n## Claims, paper against ours\n\n"
     << report::claims_markdown(content.claims) << "\n## How the numbers are measured\n\n"
     << content.definitions_markdown << "\n";
  for (std::size_t i = 0; i < content.figures.size(); ++i) {
    const report::FigureSection& s = content.figures[i];
    md << "## " << s.heading << "\n\n";
    if (pictures.runs[i].drawn) {
      md << "![" << s.heading << "](" << image_link(o.markdown, (fs::path(o.out) / (s.figure.stem + ".png")).string())
         << ")\n\n";
    } else {
      md << "*(not drawn: " << (pictures.have_gnuplot ? pictures.runs[i].message : std::string("gnuplot not found"))
         << "; data in `data/" << s.figure.stem << ".dat`, script `plots/" << s.figure.stem << ".gp`)*\n\n";
    }
    md << s.markdown << "\n";
  }
  md << "## Every flight\n\n" << content.flights_markdown;
  return md.str();
}

void print_summary(const ReportOptions& o, const report::ReportContent& content, const Pictures& pictures,
                   double seconds) {
  int reproduced = 0, partly = 0, not_reproduced = 0;
  for (const report::ClaimRow& c : content.claims) {
    reproduced += c.verdict == report::Verdict::kReproduced;
    partly += c.verdict == report::Verdict::kPartly;
    not_reproduced += c.verdict == report::Verdict::kNotReproduced;
  }
  std::cout << "report: " << content.claims.size() << " claims: " << reproduced << " reproduced, " << partly
            << " partly, " << not_reproduced << " not reproduced; " << content.flights.size() << " flights; ";
  if (pictures.have_gnuplot)
    std::cout << pictures.drawn << " of " << content.figures.size() << " figures drawn";
  else
    std::cout << "gnuplot not found (" << o.gnuplot << "): tables only, no figures";
  std::cout << "; " << std::fixed;
  std::cout.precision(2);
  std::cout << seconds << " s\nwrote " << o.markdown << " and " << (fs::path(o.out) / "claims.csv").string() << "\n";
  for (std::size_t i = 0; i < pictures.runs.size(); ++i) {
    if (pictures.have_gnuplot && !pictures.runs[i].drawn)
      std::cout << "  " << content.figures[i].figure.stem << ": " << pictures.runs[i].message << "\n";
  }
}

int run_report(ReportOptions o, bool gains_given, bool history_given, bool markdown_given, bool gnuplot_given,
               bool scenarios_given) {
  const auto started = std::chrono::steady_clock::now();
  if (o.retune && gains_given)
    throw config::InputError("--retune: reports on the gains it tunes; do not also give --gains " + o.gains);
  check_threads(o.threads);
  if (o.out.empty()) throw config::InputError("--out: must name a directory");
  if (scenarios_given && !fs::is_directory(o.scenarios))
    throw config::InputError("--scenarios " + o.scenarios + ": not a directory");
  if (o.gnuplot.empty()) throw config::InputError("--gnuplot: must name a program");
  if (!markdown_given) o.markdown = (fs::path(o.out) / "report.md").string();
  // report.md goes into the new tree when it lies in --out (the default), else beside it.
  std::error_code error;
  const std::string resolved_out = fs::weakly_canonical(fs::absolute(o.out).lexically_normal(), error).string();
  const std::optional<fs::path> markdown_in_out = path_inside(o.markdown, resolved_out);
  if (markdown_in_out && is_report_output(*markdown_in_out))
    throw config::InputError("--markdown " + o.markdown + ": is one of the report's own outputs in --out " + o.out +
                             "; give the markdown another name");
  if (markdown_given && !markdown_in_out) output::check_output_path(o.markdown, "--markdown");

  // Every input is read and checked before anything is written.
  std::string gains_path = o.gains;
  if (!o.retune && !gains_given) gains_path = default_gains_path();
  config::GainsFile tuned;
  std::vector<report::HistoryRow> history;
  std::string history_path = o.history;
  if (!o.retune) {
    try {
      tuned = config::overlay(config::hand_picked_gains(), config::load_gains_file(gains_path));
    } catch (const config::InputError& e) {
      throw config::InputError(std::string("--gains: ") + e.what());
    }
    if (!history_given) history_path = default_history_for(gains_path);
    if (!history_path.empty()) history = report::load_history_csv(history_path);
  } else if (history_given) {
    history = report::load_history_csv(history_path);  // checked now, although --retune makes its own
  }
  // The flights are on the airframe the gains were tuned for (--retune tunes the paper's job,
  // whose airframe is Table 1, the default), each scenario's own plant keys over it.
  const report::ScenarioSource scenarios(scenarios_given ? o.scenarios : "",
                                         tuned.airframe.value_or(plant::QuadrotorParams{}));
  scenarios.check_all();
  if (tuned.airframe) {
    for (const std::string& w : scenarios.airframe_warnings(gains_path)) std::cerr << w << "\n";
  }
  if (markdown_given) output::refuse_input_as_output(o.markdown, "--markdown", {gains_path, history_path});
  // Everything is written into a stage and replaces --out whole at the end (a kill or a full
  // disk leaves the previous report); report.md goes into the stage when it lies in --out.
  std::optional<output::StagedDirectory> staged_slot;
  try {
    staged_slot.emplace(o.out, "--out", [&markdown_in_out](const fs::path& relative) {
      return is_report_output(relative) || (markdown_in_out && relative == *markdown_in_out);
    });
    output::StagedDirectory& staged = *staged_slot;
    check_report_outputs(staged.target(), markdown_in_out, o.traces);
    if (!markdown_in_out) {
      const fs::path parent = fs::absolute(o.markdown).parent_path();
      output::prepare_output_directory(parent.string(), "--markdown");
    }
    if (o.retune) {
      gains_path = retune(o);
      if (gains_path.empty()) return config::kExitInterrupted;
      tuned = config::overlay(config::hand_picked_gains(), config::load_gains_file(gains_path));
      if (!history_given) {
        history_path = (fs::path(gains_path).parent_path() / "history.csv").string();
        history = report::load_history_csv(history_path);
      }
    }
    tuned.source = gains_path;

    report::ReportInputs inputs;
    inputs.tuned = &tuned;
    inputs.initial = &config::hand_picked_gains();
    inputs.gains_argument = gains_path;
    inputs.history = history;
    inputs.history_source = history_path;
    inputs.scenarios = scenarios;
    const report::ReportContent content = report::build_report(inputs);

    // The computed results first: tables, figure data and scripts, traces. An error names the
    // file as the user will find it in --out, not in the hidden stage.
    const fs::path out(o.out), stage(staged.path());
    write_tables_and_data(stage, content, o.traces);

    // Then the pictures.
    const Pictures pictures = draw_pictures(o.gnuplot, stage, content);

    const std::string md =
        report_markdown(o, command_line(o, gains_given, history_given, markdown_given, gnuplot_given, scenarios_given),
                        tuned, history_path, scenarios_given, content, pictures);
    if (markdown_in_out) {
      fs::create_directories((stage / *markdown_in_out).parent_path());
      output::write_file_atomically((stage / *markdown_in_out).string(), md);
    }
    staged.commit();
    if (!markdown_in_out) output::write_file_atomically(o.markdown, md);

    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    if (!o.quiet) print_summary(o, content, pictures, seconds);
    return config::kExitSuccess;
  } catch (const output::OutputError& e) {
    if (staged_slot) throw output::OutputError(staged_slot->shown(e.what()));
    throw;
  }
}

}  // namespace

void add_report_command(CLI::App& root, int& exit_code) {
  auto o = std::make_shared<ReportOptions>();
  CLI::App* sub = root.add_subcommand("report",
                                      "Re-run the paper's section-4 experiments (Figures 6-13) on a gain set and write "
                                      "report.md with plots and a claims table");
  sub->add_option("--gains", o->gains, std::string("Gains file under test (default ") + kShippedGains + ")");
  sub->add_option("--out", o->out, "Output directory (default ./report)");
  sub->add_flag("--retune", o->retune, "Run the paper's tuning job first (minutes) and report on its gains");
  sub->add_option(
      "--history", o->history,
      "Tuning history.csv for Fig. 6 (default: <gains stem>.history.csv or history.csv beside the gains file)");
  sub->add_option("--markdown", o->markdown,
                  "Where report.md goes (default OUT/report.md); image links are relative to it");
  sub->add_option("--gnuplot", o->gnuplot,
                  "gnuplot program (default: gnuplot on PATH); when it cannot run, tables only");
  sub->add_option("--scenarios", o->scenarios,
                  "Directory of the paper_*.json scenarios (default: the built-in copies)");
  sub->add_flag("--traces", o->traces, "Also write every flight's full trace CSV to OUT/traces/");
  sub->add_option("--threads", o->threads, "--retune: OpenMP threads (default 0 = the job's)");
  sub->add_flag("--quiet", o->quiet, "Print nothing on success");
  sub->callback([o, sub, &exit_code] {
    exit_code = run_report(*o, sub->count("--gains") > 0, sub->count("--history") > 0, sub->count("--markdown") > 0,
                           sub->count("--gnuplot") > 0, sub->count("--scenarios") > 0);
  });
}

}  // namespace ladrc::app
