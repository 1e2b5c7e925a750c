// Broken input, made by mutating the shipped configs, fed to every parser and to every
// subcommand that reads it (issue 10, item 3). Every mutation must be refused with
// config::InputError (exit code 2 in the CLI) whose message names the file and the JSON pointer
// of what is wrong, and nothing may be written.
//
// The exhaustive walks (every value of every shipped job, scenario and gains file replaced by
// a wrong-typed one, an unknown key in every object) run in-process through the same parse
// functions the CLI calls; a deterministic sample of them, and every whole-file breakage,
// also goes through the CLI, so the suite stays at a few hundred process launches.

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "config/gains_file.hpp"
#include "config/input_error.hpp"
#include "config/job_loader.hpp"
#include "config/json_reader.hpp"
#include "config/scenario_loader.hpp"
#include "test_support.hpp"

namespace ladrc {
namespace {

namespace fs = std::filesystem;
using config::Json;
using namespace ladrc::testing;

// ---------------------------------------------------------------------------------------
// Mutations

struct Mutation {
  std::string pointer;  // the value that was replaced, or the object a key was added to
  std::string expect;   // the pointer the message must name
  std::string what;
  Json document;
};

// Pointers of every value in `node`, the root first.
void collect(const Json& node, const std::string& pointer, std::vector<std::string>& out) {
  out.push_back(pointer);
  if (node.is_object()) {
    for (const auto& [key, value] : node.items()) collect(value, pointer + "/" + key, out);
  } else if (node.is_array()) {
    for (std::size_t i = 0; i < node.size(); ++i) collect(node[i], pointer + "/" + std::to_string(i), out);
  }
}

// A value of a type the reader at that place never accepts. A number is not used for an
// object, since a number is a valid reference (the constant shorthand).
Json wrong_type_for(const Json& v) {
  if (v.is_number()) return "7";
  if (v.is_string()) return 7;
  if (v.is_boolean()) return "true";
  if (v.is_object()) return Json::array();
  if (v.is_array()) return Json::object();
  return 1;
}

using Skip = std::function<bool(const std::string& pointer)>;

std::vector<Mutation> mutations_of(const Json& doc, const Skip& skip) {
  std::vector<std::string> pointers;
  collect(doc, "", pointers);
  std::vector<Mutation> out;
  for (const std::string& p : pointers) {
    if (skip(p)) continue;
    const Json::json_pointer at(p);
    for (const Json& replacement : {wrong_type_for(doc[at]), Json(nullptr)}) {
      Mutation m{p, p, "replaced by " + replacement.dump(), doc};
      m.document[at] = replacement;
      out.push_back(std::move(m));
    }
    if (doc[at].is_object()) {
      Mutation m{p, p + "/bogus_key", "unknown key added", doc};
      m.document[at]["bogus_key"] = 1;
      out.push_back(std::move(m));
    }
  }
  return out;
}

bool never_skip(const std::string&) { return false; }

// Gains files carry informational sections that are shown, never read into gains: their
// contents are free, and the type each section must have is tested on its own below.
bool gains_informational(const std::string& p) {
  for (const char* section : {"/provenance", "/cost", "/optimizer", "/job"}) {
    if (p.rfind(section, 0) == 0) return true;
  }
  return false;
}

// The message of the InputError `load` throws, or "" when it loads.
std::string refusal(const std::function<void()>& load) {
  try {
    load();
  } catch (const config::InputError& e) {
    return e.what();
  }
  return "";
}

// "FILE:/pointer: ..." is how JsonIssues names a field.
bool names_field(const std::string& message, const std::string& file, const std::string& pointer) {
  return message.find(file + ":" + (pointer.empty() ? std::string("/") : pointer)) != std::string::npos;
}

void expect_every_mutation_refused(const std::vector<Mutation>& mutations, const std::string& file,
                                   const std::function<void(const std::string& text)>& load) {
  std::vector<std::string> failures;
  for (const Mutation& m : mutations) {
    const std::string message = refusal([&] { load(m.document.dump(2)); });
    if (message.empty())
      failures.push_back(m.pointer + " " + m.what + ": accepted");
    else if (!names_field(message, file, m.expect))
      failures.push_back(m.pointer + " " + m.what + ": message does not name " + file + ":" + m.expect + "\n" +
                         message);
  }
  EXPECT_TRUE(failures.empty()) << failures.size() << " of " << mutations.size() << " mutations of " << file
                                << " not refused as they should be; first:\n"
                                << (failures.empty() ? "" : failures.front());
  EXPECT_GT(mutations.size(), 20u);
}

const std::vector<std::string>& shipped_scenarios() {
  static const std::vector<std::string> files = [] {
    std::vector<std::string> out;
    for (const auto& e : fs::directory_iterator(source_path("configs/scenarios")))
      if (e.path().extension() == ".json") out.push_back(e.path().string());
    std::sort(out.begin(), out.end());
    return out;
  }();
  return files;
}

TEST(BadInput, EveryWrongTypedValueAndUnknownKeyOfTheShippedJobsIsRefusedByField) {
  for (const char* name : {"configs/quick.json", "configs/paper.json"}) {
    const std::string file = source_path(name);
    const auto mutations = mutations_of(Json::parse(read_text(file)), never_skip);
    expect_every_mutation_refused(
        mutations, file, [&](const std::string& text) { (void)config::parse_job(text, file, source_path("configs")); });
  }
}

TEST(BadInput, EveryWrongTypedValueAndUnknownKeyOfTheShippedScenariosIsRefusedByField) {
  for (const std::string& file : shipped_scenarios()) {
    const auto mutations = mutations_of(Json::parse(read_text(file)), never_skip);
    expect_every_mutation_refused(mutations, file,
                                  [&](const std::string& text) { (void)config::load_scenario_text(text, file); });
  }
}

TEST(BadInput, EveryWrongTypedValueAndUnknownKeyOfTheGainsFileIsRefusedByField) {
  const std::string file = source_path("configs/gains/hand_picked.json");
  const auto mutations = mutations_of(Json::parse(read_text(file)), gains_informational);
  expect_every_mutation_refused(mutations, file, [&](const std::string& text) {
    (void)config::parse_gains(config::parse_json_text(text, file), file);
  });
}

TEST(BadInput, InformationalSectionsOfAGainsFileMustHaveTheTypeTuneWritesButTheirContentsAreFree) {
  const std::string file = source_path("configs/gains/paper_tuned.json");
  const Json shipped = Json::parse(read_text(file));
  const std::vector<std::pair<std::string, Json>> broken = {{"/provenance", 7},
                                                            {"/provenance", nullptr},
                                                            {"/cost", "itae"},
                                                            {"/optimizer", Json::array()},
                                                            {"/job", nullptr},
                                                            {"/description", 3},
                                                            {"/controllers/x/cascade", 5}};
  for (const auto& [pointer, value] : broken) {
    Json doc = shipped;
    doc[Json::json_pointer(pointer)] = value;
    const std::string message = refusal([&] { (void)config::parse_gains(doc, file); });
    EXPECT_TRUE(names_field(message, file, pointer)) << pointer << " = " << value.dump() << ": " << message;
  }
  // What the sections hold is shown, never read: a hand edit inside them is no error.
  Json doc = shipped;
  doc["provenance"]["seed"] = "seven";
  doc["job"]["name"] = 7;
  doc["cost"]["note"] = "hand-edited";
  EXPECT_EQ(refusal([&] { (void)config::parse_gains(doc, file); }), "");
}

// ---------------------------------------------------------------------------------------
// Through the CLI: a workspace with the shipped configs copied, so relative paths resolve.

class BadInputCli : public ::testing::Test {
 protected:
  void SetUp() override {
    fs::copy(source_path("configs"), dir.path() / "configs", fs::copy_options::recursive);
    job = dir.file("configs/quick.json");
    quick = Json::parse(read_text(job));
  }

  std::string write(const std::string& name, const std::string& text) const { return dir.write(name, text); }
  std::string out(const std::string& name) const { return dir.file(name); }

  // The command exits 2, its output names every one of `names`, and nothing at `outputs`
  // exists afterwards.
  void expect_refused(const std::string& arguments, const std::vector<std::string>& names,
                      const std::vector<std::string>& outputs) const {
    const CommandResult r = run_cli(arguments);
    EXPECT_EQ(r.exit_code, 2) << arguments << "\n" << r.output;
    for (const std::string& n : names)
      EXPECT_NE(r.output.find(n), std::string::npos) << arguments << ": no " << n << "\n" << r.output;
    EXPECT_EQ(r.output.find("internal error"), std::string::npos) << r.output;
    for (const std::string& o : outputs) EXPECT_FALSE(fs::exists(o)) << arguments << " wrote " << o;
  }

  // A job goes to every subcommand that reads jobs.
  void expect_job_refused(const std::string& path, const std::vector<std::string>& names) const {
    const std::string tune_out = out("tune-out"), compare_out = out("compare-out");
    expect_refused("validate " + path, names, {});
    expect_refused("tune " + path + " --quiet --out " + tune_out, names, {tune_out});
    expect_refused("compare " + path + " --quiet --seeds 1 --budget 20 --optimizers pso --out " + compare_out, names,
                   {compare_out});
  }

  // A scenario file goes to simulate directly, with every output asked for.
  void expect_scenario_refused(const std::string& path, const std::vector<std::string>& names) const {
    const std::string trace = out("trace.csv"), metrics = out("metrics.json");
    expect_refused("simulate " + path + " --quiet --trace " + trace + " --metrics " + metrics, names, {trace, metrics});
  }

  void expect_gains_refused(const std::string& path, const std::vector<std::string>& names) const {
    const std::string trace = out("trace.csv"), metrics = out("metrics.json");
    expect_refused("simulate " + dir.file("configs/scenarios/paper_mass_plus30.json") + " --quiet --gains " + path +
                       " --trace " + trace + " --metrics " + metrics,
                   names, {trace, metrics});
  }

  TempDir dir;
  std::string job;
  Json quick;
};

// Every k-th mutation, so that every kind of node is sampled without launching the CLI
// for each of them.
template <typename F>
void every_kth(const std::vector<Mutation>& all, std::size_t k, F&& f) {
  for (std::size_t i = 0; i < all.size(); i += k) f(all[i]);
}

TEST_F(BadInputCli, SampledJobMutationsExitTwoInEverySubcommandNamingFileAndField) {
  const auto all = mutations_of(quick, never_skip);
  every_kth(all, all.size() / 25, [&](const Mutation& m) {
    const std::string path = write("configs/broken.json", m.document.dump(2));
    expect_job_refused(path, {"broken.json", m.expect.empty() ? "/:" : m.expect + ":"});
  });
}

TEST_F(BadInputCli, SampledScenarioMutationsExitTwoInSimulateAndInEveryJobThatNamesThem) {
  const std::string original = dir.file("configs/scenarios/paper_hover_noise.json");
  const auto all = mutations_of(Json::parse(read_text(original)), never_skip);
  const std::string pristine = read_text(original);
  std::size_t n = 0;
  every_kth(all, all.size() / 20, [&](const Mutation& m) {
    const std::string field = (m.expect.empty() ? "/" : m.expect) + ":";
    expect_scenario_refused(write("broken_scenario.json", m.document.dump(2)), {"broken_scenario.json", field});
    // Every fourth also through the job that flies it: the message names the scenario file.
    if (n++ % 4 == 0) {
      write("configs/scenarios/paper_hover_noise.json", m.document.dump(2));
      expect_job_refused(job, {"quick.json", "paper_hover_noise.json", field});
      write("configs/scenarios/paper_hover_noise.json", pristine);
    }
  });
}

TEST_F(BadInputCli, SampledGainsMutationsExitTwoInSimulateNamingFileAndField) {
  const auto all =
      mutations_of(Json::parse(read_text(dir.file("configs/gains/hand_picked.json"))), gains_informational);
  every_kth(all, all.size() / 20, [&](const Mutation& m) {
    expect_gains_refused(write("broken_gains.json", m.document.dump(2)),
                         {"broken_gains.json", (m.expect.empty() ? "/" : m.expect) + ":"});
  });
}

// Whole-file breakage: truncated at several places, empty, blank, not JSON at all, binary.
std::vector<std::pair<std::string, std::string>> broken_texts(const std::string& good) {
  std::vector<std::pair<std::string, std::string>> out = {{"empty", ""},
                                                          {"blank", "  \n\t\n"},
                                                          {"prose", "this is not JSON\n"},
                                                          {"binary", std::string("\x00\xff\xfe{", 4)},
                                                          {"array root", "[1, 2]"},
                                                          {"number root", "42"},
                                                          {"trailing garbage", good + "}"}};
  for (int k = 1; k <= 6; ++k)
    out.push_back({"truncated at " + std::to_string(k) + "/7", good.substr(0, good.size() * k / 7)});
  return out;
}

TEST_F(BadInputCli, TruncatedEmptyAndNonJsonFilesExitTwoNamingTheFile) {
  for (const auto& [what, text] : broken_texts(read_text(job))) {
    SCOPED_TRACE(what);
    expect_job_refused(write("configs/broken.json", text), {"broken.json"});
  }
  const std::string scenario = read_text(dir.file("configs/scenarios/paper_disturbance.json"));
  for (const auto& [what, text] : broken_texts(scenario)) {
    SCOPED_TRACE(what);
    expect_scenario_refused(write("broken_scenario.json", text), {"broken_scenario.json"});
  }
  const std::string gains = read_text(dir.file("configs/gains/hand_picked.json"));
  for (const auto& [what, text] : broken_texts(gains)) {
    SCOPED_TRACE(what);
    expect_gains_refused(write("broken_gains.json", text), {"broken_gains.json"});
  }
}

TEST_F(BadInputCli, TruncatedJsonNamesTheLineAndTheFieldItStoppedIn) {
  const std::string text = read_text(job);
  // Cut where the value of swarm_size should start: the parser stops inside that field.
  const std::size_t cut = text.find("\"swarm_size\"") + std::string("\"swarm_size\": ").size();
  const CommandResult r = run_cli("validate " + write("configs/broken.json", text.substr(0, cut)));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("line "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("/optimizer/swarm_size"), std::string::npos) << r.output;
}

// Replaces the first `"key": <number>` in `text` by `"key": literal`.
std::string with_literal(const std::string& text, const std::string& key, const std::string& literal) {
  const std::size_t k = text.find("\"" + key + "\"");
  EXPECT_NE(k, std::string::npos) << key;
  const std::size_t start = text.find_first_not_of(": ", k + key.size() + 2);
  const std::size_t end = text.find_first_of(",\n}", start);
  return text.substr(0, start) + literal + text.substr(end);
}

TEST_F(BadInputCli, NanInfinityAndOverflowingLiteralsExitTwoNamingTheField) {
  const std::string text = read_text(job);
  const std::string scenario = read_text(dir.file("configs/scenarios/paper_disturbance.json"));
  const std::string gains = read_text(dir.file("configs/gains/hand_picked.json"));
  for (const char* literal : {"NaN", "Infinity", "-Infinity", "1e400", "-1e400", "nan", "inf"}) {
    SCOPED_TRACE(literal);
    expect_job_refused(write("configs/broken.json", with_literal(text, "swarm_size", literal)),
                       {"broken.json", "/optimizer/swarm_size"});
    expect_scenario_refused(write("broken_scenario.json", with_literal(scenario, "duration", literal)),
                            {"broken_scenario.json", "/duration"});
    expect_gains_refused(write("broken_gains.json", with_literal(gains, "w0", literal)),
                         {"broken_gains.json", "/controllers/x/w0"});
  }
}

// Job fields, set through a pointer, with the pointer the message must name.
struct Edit {
  std::string pointer;
  Json value;
  std::string named;  // "" : the pointer itself
};

void apply(Json& doc, const Edit& e) { doc[Json::json_pointer(e.pointer)] = e.value; }

TEST_F(BadInputCli, InvertedBoundsZeroNegativeSizesAndAbsurdBudgetsExitTwoNamingTheField) {
  const std::vector<Edit> edits = {
      {"/stages/1/bounds", {{"theta", {{"w0", {200, 5}}}}}, "/stages/1/bounds/theta/w0"},
      {"/stages/1/bounds", {{"theta", {{"wc", {3, 3}}}}}, "/stages/1/bounds/theta/wc"},
      {"/stages/1/bounds", {{"theta", {{"b0", {0, 5}}}}}, "/stages/1/bounds/theta/b0/0"},
      {"/stages/1/bounds", {{"theta", {{"b0", {-5, 5}}}}}, "/stages/1/bounds/theta/b0/0"},
      {"/stages/1/bounds", {{"theta", {{"w0", {1, 2, 3}}}}}, "/stages/1/bounds/theta/w0"},
      {"/optimizer/swarm_size", 0, ""},
      {"/optimizer/swarm_size", -3, ""},
      {"/optimizer/swarm_size", 1000000000, ""},
      {"/optimizer/iterations", -1, ""},
      {"/optimizer/budget", -1, ""},
      {"/optimizer/budget", 1e20, ""},
      {"/optimizer/budget", 2.5, ""},
      {"/optimizer/iterations", 1e12, ""},
      {"/optimizer/descent_iterations", 0, ""},
      {"/optimizer/initial_step", 0, ""},
      {"/optimizer/fd_step", -1e-6, ""},
      {"/checkpoint_every", 0, ""},
      {"/threads", -1, ""},
      {"/threads", 100000, ""},
      {"/seed", -1, ""},
      {"/plant/sample_time", 0, ""},
      {"/plant/mass", -1.0, ""},
      {"/plant/substeps", 0, ""},
      {"/cost/divergence_penalty", 0, ""},
      {"/cost/smoothness_weight", -1.0, ""},
      {"/stages/2/cost/tilt_weight", -0.5, ""},
      {"/ensemble/cvar_alpha", 0, ""},
      {"/stages/0/loops", Json::array(), ""},
      {"/stages/0/scenarios", Json::array(), ""},
      {"/stages/0/scenarios/0",
       {{"file", "scenarios/paper_hover_noise.json"}, {"weight", 0}},
       "/stages/0/scenarios/0/weight"},
      {"/stages/0/scenarios/0",
       {{"file", "scenarios/paper_hover_noise.json"}, {"variants", {{"mass_scale", Json::array()}}}},
       "/stages/0/scenarios/0/variants/mass_scale"},
      {"/stages/0/scenarios/0",
       {{"file", "scenarios/paper_hover_noise.json"}, {"variants", {{"mass_scale", {0.0}}}}},
       "/stages/0/scenarios/0/variants/mass_scale/0"},
  };
  for (const Edit& e : edits) {
    SCOPED_TRACE(e.pointer + " = " + e.value.dump());
    Json doc = quick;
    apply(doc, e);
    const std::string named = e.named.empty() ? e.pointer : e.named;
    const std::string message =
        refusal([&] { (void)config::parse_job(doc.dump(2), "broken.json", dir.file("configs")); });
    EXPECT_TRUE(names_field(message, "broken.json", named)) << message;
  }
  // A sample through every subcommand.
  for (std::size_t i : {0, 5, 10, 20}) {
    Json doc = quick;
    apply(doc, edits[i]);
    expect_job_refused(write("configs/broken.json", doc.dump(2)),
                       {"broken.json", edits[i].named.empty() ? edits[i].pointer : edits[i].named});
  }
}

TEST_F(BadInputCli, ZeroNegativeAndOversizedScenarioValuesExitTwoNamingTheField) {
  const Json base = Json::parse(read_text(dir.file("configs/scenarios/paper_disturbance.json")));
  const std::vector<Edit> edits = {
      {"/duration", 0, ""},
      {"/duration", -5, ""},
      {"/duration", 1e9, ""},
      {"/plant", {{"sample_time", 0}}, "/plant/sample_time"},
      // 3600 s at 1 ns would be 3.6e12 periods: refused before any allocation.
      {"/plant", {{"sample_time", 1e-9}}, "/duration"},
      {"/plant", {{"sample_time", 100.0}}, "/plant/sample_time"},  // longer than a control period may be
      {"/plant", {{"substeps", 0}}, "/plant/substeps"},
      {"/plant", {{"rotor_speed_max", 1.0}}, "/plant/rotor_speed_max"},
      {"/noise/level", -0.05, ""},
      {"/noise/level", 5.0, ""},
      {"/disturbances/0/duration", 0, ""},
      {"/disturbances/0/duration", -1, ""},
      {"/references/psi/steps/0/t", -1, ""},
      {"/plant_variation", {{"mass_scale", 0}}, "/plant_variation/mass_scale"},
      {"/divergence", {{"max_tilt", -1}}, "/divergence/max_tilt"},
      {"/faults", {{{"rotor", 5}, {"alpha", 0.5}}}, "/faults/0/rotor"},
      {"/faults", {{{"rotor", 1}, {"alpha", 1.5}}}, "/faults/0/alpha"},
  };
  for (const Edit& e : edits) {
    SCOPED_TRACE(e.pointer + " = " + e.value.dump());
    Json doc = base;
    apply(doc, e);
    const std::string message = refusal([&] { (void)config::load_scenario_text(doc.dump(2), "broken.json"); });
    EXPECT_TRUE(names_field(message, "broken.json", e.named.empty() ? e.pointer : e.named)) << message;
  }
  for (std::size_t i : {0, 4, 8}) {
    Json doc = base;
    apply(doc, edits[i]);
    expect_scenario_refused(write("broken_scenario.json", doc.dump(2)),
                            {"broken_scenario.json", edits[i].named.empty() ? edits[i].pointer : edits[i].named});
  }
  // The same tiny sample time set by the job's plant reaches every scenario of the job.
  Json doc = quick;
  doc["plant"] = {{"sample_time", 1e-9}};
  expect_job_refused(write("configs/broken.json", doc.dump(2)), {"broken.json", "/duration"});
}

TEST_F(BadInputCli, MissingAndUnreadableFilesExitTwoNamingThem) {
  expect_job_refused(out("no_such_job.json"), {"no_such_job.json"});
  // Tests run as root in CI, where a chmod 000 file stays readable: a directory is a job
  // that cannot be read whoever runs it. The chmod case runs when it means something.
  fs::create_directory(out("a_directory.json"));
  expect_job_refused(out("a_directory.json"), {"a_directory.json", "directory"});
  expect_scenario_refused(out("a_directory.json"), {"a_directory.json", "directory"});
  expect_gains_refused(out("a_directory.json"), {"a_directory.json", "directory"});
  if (::geteuid() != 0) {
    const std::string locked = write("configs/locked.json", read_text(job));
    ::chmod(locked.c_str(), 0);
    expect_job_refused(locked, {"locked.json"});
  }
  expect_scenario_refused(out("no_such_scenario.json"), {"no_such_scenario.json"});
  expect_gains_refused(out("no_such_gains.json"), {"no_such_gains.json"});

  Json doc = quick;
  doc["stages"][2]["scenarios"][1] = "scenarios/paper_atitude_steps.json";
  expect_job_refused(write("configs/broken.json", doc.dump(2)),
                     {"/stages/2/scenarios/1", "paper_atitude_steps.json", "not found"});
  doc = quick;
  doc["initial_gains"] = "gains/missing.json";
  expect_job_refused(write("configs/broken.json", doc.dump(2)), {"/initial_gains", "gains/missing.json"});
}

TEST_F(BadInputCli, UnwritableOutputPathsExitTwoBeforeAnythingRuns) {
  const std::string file = write("plain_file", "I am a file\n");
  const std::string under_file = file + "/out";
  expect_refused("tune " + job + " --quiet --out " + under_file, {"--out", under_file}, {});
  expect_refused("compare " + job + " --quiet --seeds 1 --budget 20 --optimizers pso --out " + under_file,
                 {"--out", under_file}, {});
  expect_refused("simulate " + dir.file("configs/scenarios/paper_mass_plus30.json") + " --quiet --trace " + under_file +
                     "/trace.csv",
                 {"trace.csv"}, {});
  expect_refused("simulate " + dir.file("configs/scenarios/paper_mass_plus30.json") + " --quiet --metrics " +
                     under_file + "/metrics.json",
                 {"metrics.json"}, {});
  EXPECT_EQ(read_text(file), "I am a file\n");
}

TEST_F(BadInputCli, BrokenScenarioInTheReportsScenarioDirectoryExitsTwoAndCreatesNoOutFolder) {
  const std::string scenarios = dir.file("configs/scenarios");
  const std::string report_out = out("report-out");
  const std::string report = "report --scenarios " + scenarios + " --gnuplot /bin/false --quiet --out " + report_out;
  struct Case {
    std::string file, pointer;
    Json value;
    std::string named;
  };
  // Flown by the report (the first Figure 7 flight, the last experiment, a tiny sample time
  // that would need 1e12 periods), and paper_ellipse.json, in the directory but not flown.
  const std::vector<Case> cases = {
      {"paper_hover_noise.json", "/duration", nullptr, "/duration"},
      {"paper_ellipse_fault.json", "/faults/0/alpha", 2.0, "/faults/0/alpha"},
      {"paper_disturbance.json", "/plant", Json::object({{"sample_time", 1e-9}}), "/duration"},
      {"paper_ellipse.json", "/references", "x", "/references"}};
  for (const Case& c : cases) {
    SCOPED_TRACE(c.file + ":" + c.pointer);
    const std::string path = dir.file("configs/scenarios/" + c.file);
    const std::string pristine = read_text(path);
    Json doc = Json::parse(pristine);
    doc[Json::json_pointer(c.pointer)] = c.value;
    write("configs/scenarios/" + c.file, doc.dump(2));
    expect_refused(report, {c.file, c.named + ":"}, {report_out});
    write("configs/scenarios/" + c.file, pristine);
  }
  write("configs/scenarios/paper_rotor_fault.json", "{\"name\": ");
  expect_refused(report, {"paper_rotor_fault.json", "not valid JSON"}, {report_out});
}

TEST_F(BadInputCli, BrokenGainsExitTwoInReportAndAsAJobsInitialGainsWritingNothing) {
  Json gains = Json::parse(read_text(dir.file("configs/gains/paper_tuned.json")));
  gains["controllers"]["theta"].erase("w0");
  const std::string broken = write("configs/gains/broken_gains.json", gains.dump(2));
  const std::string report_out = out("report-out");
  expect_refused("report --gains " + broken + " --gnuplot /bin/false --quiet --out " + report_out,
                 {"broken_gains.json", "/controllers/theta/w0:"}, {report_out});
  Json job_doc = quick;
  job_doc["initial_gains"] = "gains/broken_gains.json";
  expect_job_refused(write("configs/starts_from_broken.json", job_doc.dump(2)),
                     {"starts_from_broken.json", "/initial_gains", "broken_gains.json", "/controllers/theta/w0:"});
}

TEST_F(BadInputCli, ZeroedOrDeletedWeightThatLeavesAStageUnscoredNamesTheStagesWeights) {
  for (const bool erase : {true, false}) {
    Json doc = quick;
    if (erase)
      doc["stages"][0]["cost"]["weights"].erase("z");
    else
      doc["stages"][0]["cost"]["weights"]["z"] = 0.0;
    const CommandResult r = run_cli("validate " + write("configs/broken.json", doc.dump(2)));
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.output.find("broken.json:/stages/0/cost/weights:"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("track x, y, z"), std::string::npos) << r.output;
  }
}

TEST_F(BadInputCli, BadJobLeavesAnExistingOutputFolderUnchanged) {
  const std::string previous = out("previous");
  fs::create_directory(previous);
  const std::vector<std::string> names = {"gains.json", "table.md", "gains.hpp", "checkpoint.json", "compare.md"};
  for (const std::string& n : names) write("previous/" + n, "previous " + n + "\n");
  Json doc = quick;
  doc["stages"][3]["loops"][0] = "psy";
  const std::string path = write("configs/broken.json", doc.dump(2));
  expect_refused("tune " + path + " --quiet --out " + previous, {"/stages/3/loops/0", "psi"}, {});
  expect_refused("compare " + path + " --quiet --out " + previous, {"/stages/3/loops/0"}, {});
  std::size_t count = 0;
  for (const auto& e : fs::directory_iterator(previous)) {
    ++count;
    EXPECT_EQ(read_text(e.path().string()), "previous " + e.path().filename().string() + "\n");
  }
  EXPECT_EQ(count, names.size());
}

// ---------------------------------------------------------------------------------------
// Issue 17: special files, nesting, sizes, work limits, words.

// A JSON document nested `depth` arrays deep, inside `key` of an object.
std::string nested(const std::string& key, std::size_t depth) {
  return "{\"" + key + "\": " + std::string(depth, '[') + std::string(depth, ']') + "}";
}

TEST_F(BadInputCli, DeeplyNestedJsonInAJobScenarioGainsOrCheckpointExitsTwoNamingThePointer) {
  const std::string deep = nested("stages", 60000);  // 120 kB: it crashed every reader
  expect_job_refused(write("configs/deep.json", deep), {"deep.json", "/stages/0/0/0", "nested deeper than 64"});
  expect_scenario_refused(write("deep_scenario.json", nested("references", 60000)),
                          {"deep_scenario.json", "/references/0", "nested deeper"});
  expect_gains_refused(write("deep_gains.json", nested("controllers", 60000)),
                       {"deep_gains.json", "/controllers/0", "nested deeper"});
  fs::create_directories(out("run"));
  write("run/checkpoint.json", nested("stage_batches", 60000));
  expect_refused("tune --resume " + out("run") + " --quiet", {"checkpoint.json", "nested deeper"}, {});
  // Nesting a reader needs passes: the shipped jobs nest 6 deep.
  EXPECT_NO_THROW(config::parse_json_text(std::string(64, '[') + std::string(64, ']'), "ok"));
  EXPECT_THROW(config::parse_json_text(std::string(65, '[') + std::string(65, ']'), "deep"), config::InputError);
}

// Runs the CLI under `timeout` so that a read that blocks fails the test instead of hanging it.
CommandResult run_cli_within(int seconds, const std::string& arguments) {
  return run_shell("timeout " + std::to_string(seconds) + " " + std::string(LADRC_CLI_PATH) + " " + arguments);
}

TEST_F(BadInputCli, FifosDevicesAndDirectoriesAsInputsAreRefusedWithinASecondNamingThePath) {
  // Made inside this test's own directory, never under /dev: a FIFO nobody writes (a read
  // blocks forever), a copy of /dev/zero's node (a read never ends) and a directory.
  std::vector<std::pair<std::string, std::string>> specials;
  const std::string fifo = out("fifo.json");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  specials.emplace_back(fifo, "FIFO");
  const std::string zero = out("zero.json");
  if (::mknod(zero.c_str(), S_IFCHR | 0600, makedev(1, 5)) == 0) specials.emplace_back(zero, "character device");
  fs::create_directory(out("dir.json"));
  specials.emplace_back(out("dir.json"), "is a directory");
  const std::string scenario = dir.file("configs/scenarios/paper_mass_plus30.json");
  for (const auto& [path, kind] : specials) {
    std::vector<std::string> commands = {"validate " + path, "simulate " + path + " --quiet",
                                         "simulate " + scenario + " --quiet --gains " + path};
    Json as_scenario = quick;
    as_scenario["stages"][0]["scenarios"][0] = path;
    commands.push_back("validate " + write("configs/special_scenario.json", as_scenario.dump(2)));
    Json as_gains = quick;
    as_gains["initial_gains"] = path;
    commands.push_back("validate " + write("configs/special_gains.json", as_gains.dump(2)));
    for (const std::string& command : commands) {
      const auto start = std::chrono::steady_clock::now();
      const CommandResult r = run_cli_within(10, command);
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      EXPECT_EQ(r.exit_code, 2) << command << "\n" << r.output;
      EXPECT_LT(seconds, 1.0) << command;
      EXPECT_NE(r.output.find(path + ": " + (kind == "is a directory" ? "" : "is a ") + kind), std::string::npos)
          << command << "\n"
          << r.output;
      EXPECT_EQ(r.output.find("empty"), std::string::npos) << r.output;
    }
  }
}

TEST_F(BadInputCli, InputsOverSixteenMebibytesAreRefusedNamingTheFile) {
  const std::string big = write("configs/big.json", "{\"name\": \"" + std::string(17u << 20, 'a') + "\"}");
  expect_refused("validate " + big, {"big.json", "16 MiB"}, {});
}

TEST_F(BadInputCli, ThreadsOutOfRangeExitTwoInEverySubcommandNamingTheOption) {
  const std::string scenario = dir.file("configs/scenarios/paper_mass_plus30.json");
  for (const std::string& command :
       {"tune " + job + " --quiet --out " + out("t"), "compare " + job + " --quiet --out " + out("c"),
        "report --quiet --out " + out("r"), "simulate " + scenario + " --quiet --fault-sweep",
        std::string("optimize --problem sphere --dim 2")}) {
    for (const char* threads : {"100000", "-1"})
      expect_refused(command + " --threads " + threads, {"--threads"}, {out("t"), out("c"), out("r")});
  }
}

TEST_F(BadInputCli, FaultSweepStepsThatOverflowOrQueueMillionsOfFlightsExitTwoAtOnce) {
  const std::string scenario = dir.file("configs/scenarios/paper_rotor_fault.json");
  for (const char* step : {"1e-9", "1e-4", "1e-300"}) {
    const CommandResult r =
        run_cli_within(10, "simulate " + scenario + " --quiet --fault-sweep --fault-time 5 --sweep-step " + step);
    EXPECT_EQ(r.exit_code, 2) << step << "\n" << r.output;
    EXPECT_NE(r.output.find("--sweep-step"), std::string::npos) << r.output;
  }
}

TEST_F(BadInputCli, NonUtf8JobAndScenarioFileNamesExitTwo) {
  const std::string bad = std::string("caf\xff");
  const std::string job_path = write("configs/" + bad + ".json", read_text(job));
  expect_refused("validate '" + job_path + "'", {"UTF-8"}, {});
  expect_refused("tune '" + job_path + "' --quiet --out " + out("t"), {"UTF-8"}, {out("t")});
  const std::string scenario = dir.file("configs/scenarios/" + bad + ".json");
  fs::copy(dir.file("configs/scenarios/paper_mass_plus30.json"), scenario);
  expect_refused("simulate '" + scenario + "' --quiet --metrics " + out("m.json"), {"UTF-8"}, {out("m.json")});
  // A path inside a job is a JSON string, which the parser holds to UTF-8; the byte reaches
  // a scenario's path only through the job's directory.
  fs::create_directories(dir.file("configs/" + bad));
  fs::copy(dir.file("configs/scenarios"), dir.file("configs/" + bad + "/scenarios"), fs::copy_options::recursive);
  const std::string nested_job = write("configs/" + bad + "/job.json", read_text(job));
  expect_refused("validate '" + nested_job + "'", {"UTF-8"}, {});
  expect_refused("tune '" + nested_job + "' --quiet --out " + out("t"), {"UTF-8"}, {out("t")});
}

TEST_F(BadInputCli, DuplicateKeysNulBytesAndMalformedNumbersNameTheirPointer) {
  std::string text = quick.dump(2);
  const std::string name_line = "\"name\": \"quick\"";
  std::string dup = text;
  dup.insert(dup.find(name_line), name_line + ",\n  ");
  expect_job_refused(write("configs/dup.json", dup), {"dup.json:/name:", "duplicate key"});
  expect_job_refused(write("configs/nul.json", text + std::string(1, '\0') + "garbage"), {"nul.json", "NUL"});
  // The job's seed, whatever it is, written as hexadecimal and with a leading zero.
  const std::string seed_line = "\"seed\": " + quick["seed"].dump();
  ASSERT_NE(text.find(seed_line), std::string::npos) << text;
  std::string seed = text;
  seed.replace(seed.find(seed_line), seed_line.size(), "\"seed\": 0x2");
  expect_job_refused(write("configs/hex.json", seed), {"hex.json", "at /seed"});
  seed = text;
  seed.replace(seed.find(seed_line), seed_line.size(), "\"seed\": 02");
  expect_job_refused(write("configs/octal.json", seed), {"octal.json", "at /seed"});
}

TEST_F(BadInputCli, ParseErrorsOfTheCommandLineCarryThePrefixAndASuggestion) {
  const CommandResult typo = run_cli("tune --thread 2");
  EXPECT_EQ(typo.exit_code, 2);
  EXPECT_EQ(typo.output.rfind("ladrc-tune: error: ", 0), 0u) << typo.output;
  EXPECT_NE(typo.output.find("did you mean --threads"), std::string::npos) << typo.output;
  EXPECT_NE(typo.output.find("ladrc-tune tune --help"), std::string::npos) << typo.output;
  const CommandResult command = run_cli("tnue");
  EXPECT_EQ(command.exit_code, 2);
  EXPECT_EQ(command.output.rfind("ladrc-tune: error: ", 0), 0u) << command.output;
  EXPECT_NE(command.output.find("did you mean tune"), std::string::npos) << command.output;
  const CommandResult value = run_cli("simulate x.json --threads many");
  EXPECT_EQ(value.output.rfind("ladrc-tune: error: ", 0), 0u) << value.output;
}

// In-process: what validate (parse_job) refuses before any flight is prepared.
class BadInputWork : public BadInputCli {
 protected:
  // quick.json with its first stage flying `entry` alone; parse_job as validate runs it.
  std::string refusal(const Json& entry, const Json& validation = Json()) const {
    return refusal_of_entries(Json::array({entry}), validation);
  }
  std::string refusal_of_entries(const Json& entries, const Json& validation = Json()) const {
    Json doc = quick;
    doc["stages"] = Json::array({doc["stages"][0]});
    doc["stages"][0]["scenarios"] = entries;
    if (!validation.is_null()) doc["validation"] = validation;
    try {
      config::parse_job(doc.dump(), "work.json", dir.file("configs"));
    } catch (const config::InputError& e) {
      return e.what();
    }
    return "accepted";
  }
  std::string scenario(const Json& edits) const {
    Json s = Json::parse(read_text(dir.file("configs/scenarios/paper_hover_noise.json")));
    s.merge_patch(edits);
    write("configs/scenarios/edited.json", s.dump(2));
    return "scenarios/edited.json";
  }
};

TEST_F(BadInputWork, WorkLimitsAreRefusedByValidateAtTheirPointerBeforeMemoryRunsOut) {
  // A 3600 s flight whose reference is a rectangular wave of a 10 us period: 7.2e8 edges.
  const std::string wave =
      scenario({{"duration", 3600}, {"references", {{"z", {{"rectangular", {{"amplitude", 1}, {"period", 1e-5}}}}}}}});
  EXPECT_NE(refusal(wave).find("/references/z/rectangular/period"), std::string::npos) << refusal(wave);
  // 200 noise seeds on a 2000 s flight: 4e7 control periods kept for the run.
  Json seeds = Json::array();
  for (int i = 1; i <= 200; ++i) seeds.push_back(i);
  const std::string longer = scenario({{"duration", 2000}});
  const Json many = {{"file", longer}, {"variants", {{"noise_seeds", seeds}}}};
  EXPECT_NE(refusal(many).find("/stages/0/scenarios: the job's flights"), std::string::npos) << refusal(many);
  // 10^6 variant combinations, refused before they are listed.
  Json hundred = Json::array();
  for (int i = 1; i <= 100; ++i) hundred.push_back(1.0 + i * 1e-3);
  const Json combos = {{"file", "scenarios/paper_hover_noise.json"},
                       {"variants", {{"noise_seeds", seeds}, {"mass_scale", hundred}, {"inertia_scale", hundred}}}};
  EXPECT_NE(refusal(combos).find("/stages/0/scenarios/0/variants: gives 2000000 flights"), std::string::npos)
      << refusal(combos);
  // Training fits, the validation flights of 1000 seeds on a 200 s noisy flight do not.
  const std::string medium = scenario({{"duration", 200}});
  EXPECT_EQ(refusal(medium), "accepted");
  EXPECT_NE(refusal(medium, {{"noise_seeds", 1000}}).find("/validation/noise_seeds"), std::string::npos);
}

TEST_F(BadInputWork, EntriesEachUnderTheFlightLimitAreRefusedBeforeTheirSumIsListed) {
  // 9 000 flights per entry (100 seeds x 90 masses): the second entry would take the stage
  // past 10 000 and is refused before its flights are made.
  Json seeds = Json::array(), masses = Json::array();
  for (int i = 1; i <= 100; ++i) seeds.push_back(i);
  for (int i = 1; i <= 90; ++i) masses.push_back(1.0 + i * 1e-3);
  const Json entry = {{"file", "scenarios/paper_hover_noise.json"},
                      {"variants", {{"noise_seeds", seeds}, {"mass_scale", masses}}}};
  const std::string message = refusal_of_entries(Json::array({entry, entry, entry}));
  EXPECT_NE(message.find("/stages/0/scenarios/1/variants: gives 9000 flights (the product of its lists' lengths) "
                         "after the stage's 9000 earlier ones"),
            std::string::npos)
      << message;
}

TEST_F(BadInputWork, AStageWithNoFlightIsRefusedByValidate) {
  EXPECT_NE(refusal("").find("/stages/0/scenarios/0: must name a scenario file"), std::string::npos) << refusal("");
  const Json no_file = {{"file", ""}};
  EXPECT_NE(refusal(no_file).find("/stages/0/scenarios/0/file"), std::string::npos) << refusal(no_file);
  const Json no_fault = {{"file", "scenarios/paper_hover_noise.json"}, {"variants", {{"rotor_faults", Json::array()}}}};
  EXPECT_NE(refusal(no_fault).find("/stages/0/scenarios/0/variants/rotor_faults: must not be empty"), std::string::npos)
      << refusal(no_fault);
}

}  // namespace
}  // namespace ladrc
