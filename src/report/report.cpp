// report: cells, tables and curves of `starling report`; see report.hpp and docs/report.md.
#include "report/report.hpp"

#include "core/errors.hpp"
#include "report/stats.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>
#include <tuple>
#include <utility>

namespace starling::report {

int window_iterations(int iterations) {
  if (iterations <= 0) return 0;
  const int w = static_cast<int>(std::ceil(kWindowFraction * static_cast<double>(iterations) - 1e-9));
  return std::clamp(w, 1, iterations);
}

namespace {
// The value of `key = value` in a resolved configuration (the last one), or "" when absent.
std::string config_value(const std::string& ini, const std::string& key) {
  std::istringstream in(ini);
  std::string value;
  for (std::string line; std::getline(in, line);) {
    const auto eq = line.find('=');
    if (eq == std::string::npos || line[0] == '#' || line[0] == '[') continue;
    auto trim = [](std::string t) {
      const auto a = t.find_first_not_of(" \t\r");
      const auto b = t.find_last_not_of(" \t\r");
      return a == std::string::npos ? std::string() : t.substr(a, b - a + 1);
    };
    if (trim(line.substr(0, eq)) == key) value = trim(line.substr(eq + 1));
  }
  return value;
}
}  // namespace

std::string attack_label(const std::string& attack, const std::string& ini) {
  std::vector<std::string> parts;
  const auto differs = [&](const char* key, const char* study) {
    const std::string v = config_value(ini, key);
    return !v.empty() && v != study ? v : std::string();
  };
  if (attack != "benign" && attack != "none") {
    if (differs("attack-target", "index") == "persistent") parts.push_back("persistent");
    if (const std::string v = differs("attack-index", "2"); !v.empty()) parts.push_back("index " + v);
    if (const std::string v = differs("attack-threshold", "4"); !v.empty()) parts.push_back("threshold " + v);
    if (const std::string v = differs("attack-radius", "10"); !v.empty()) parts.push_back("radius " + v + " m");
    if (const std::string v = differs("attackers", "1"); !v.empty()) parts.push_back(v + " targets");
    if (config_value(ini, "attack-record-intended") == "true") parts.push_back("intended recorded");
  }
  if (const std::string v = differs("defence", "none"); !v.empty()) {
    const std::string t = differs("defence-threshold", "0.05");
    parts.push_back(v == "drop-flagged" ? (t.empty() ? "defended" : "defended at " + t) : "defence " + v);
  }
  if (parts.empty()) return attack;
  std::string out = attack + " (";
  for (std::size_t k = 0; k < parts.size(); ++k) out += (k ? ", " : "") + parts[k];
  return out + ")";
}

bool study_rates(const std::string& scenario, const std::string& algorithm, const std::string& attack,
                 StudyRates* out) {
  // An, Yang & Choi (Processes 2024), Table 1 (CoPO) and Table 2 (modified IPPO = ippo-local):
  // victims' success / crash / out at 1M training steps. MFPO's Table 3 is a figure only.
  struct Row {
    const char* algorithm;
    const char* attack;
    StudyRates intersection, roundabout, bottleneck;
  };
  static const Row kRows[] = {
      {"copo", "benign", {.7398, .2141, .0458}, {.6378, .2355, .0807}, {.6562, .2230, .1154}},
      {"copo", "random", {.6501, .2636, .0852}, {.4035, .1907, .1249}, {.1845, .6462, .1739}},
      {"copo", "anti-correlated", {.5402, .4578, .1126}, {.3626, .3947, .1746}, {.1443, .5500, .3082}},
      {"copo", "human-like", {.3838, .3260, .2922}, {.2750, .1817, .5373}, {.0276, .6416, .3397}},
      {"ippo-local", "benign", {.6627, .3153, .0226}, {.5981, .3335, .0689}, {.0452, .6647, .2939}},
      {"ippo-local", "random", {.4002, .4738, .1270}, {.3760, .4850, .1391}, {.0379, .6780, .2937}},
      {"ippo-local", "anti-correlated", {.2771, .6137, .1109}, {.4324, .3324, .1545}, {.0457, .7159, .2559}},
      {"ippo-local", "human-like", {.6998, .2456, .0556}, {.4725, .3929, .1362}, {.0298, .7395, .2357}},
  };
  for (const Row& r : kRows) {
    if (algorithm != r.algorithm || attack != r.attack) continue;
    if (scenario == "intersection") *out = r.intersection;
    else if (scenario == "roundabout") *out = r.roundabout;
    else if (scenario == "bottleneck") *out = r.bottleneck;
    else return false;
    return true;
  }
  return false;
}

std::string study_verdict(double study_difference, double mean, double low, double high) {
  if (study_difference >= low && study_difference <= high) return "inside";
  const bool same = (study_difference > 0 && mean > 0) || (study_difference < 0 && mean < 0);
  return same ? "outside, same sign" : "opposite sign";
}

std::vector<ReferencePoint> reference_points(const std::string& scenario, const std::string& algorithm) {
  std::vector<ReferencePoint> out;
  StudyRates s;
  if (study_rates(scenario, algorithm, "benign", &s)) out.push_back({1e6, s.success, "study, benign (1 run)"});
  // CoPO's benchmark, best training success over 8 seeds at 1M (intersection / roundabout / bottleneck).
  struct Bench {
    const char* algorithm;
    double intersection, roundabout, bottleneck;
  };
  static const Bench kBench[] = {{"ippo", .72, .66, .24}, {"mfpo", .71, .71, .15}, {"copo", .79, .73, .47}};
  for (const Bench& b : kBench) {
    if (algorithm != b.algorithm) continue;
    const double v = scenario == "intersection" ? b.intersection
                     : scenario == "roundabout" ? b.roundabout
                     : scenario == "bottleneck" ? b.bottleneck
                                                : -1;
    if (v >= 0) out.push_back({1e6, v, "CoPO benchmark, best of 8 seeds"});
  }
  // MetaDrive IPPO at 300k env steps, read off CoPO's curves (8 seeds).
  if (algorithm == "ippo" && scenario == "intersection") out.push_back({3e5, .62, "MetaDrive IPPO at 300k"});
  if (algorithm == "ippo" && scenario == "roundabout") out.push_back({3e5, .47, "MetaDrive IPPO at 300k"});
  return out;
}

namespace {

const char* const kMetrics[] = {"success", "crash", "out"};

double study_metric(const StudyRates& s, const std::string& metric) {
  return metric == "success" ? s.success : metric == "crash" ? s.crash : s.out;
}

std::int64_t count_of(const OutcomeCounts& c, const std::string& metric) {
  return metric == "success" ? c.success : metric == "crash" ? c.crash : c.out;
}

// Attacks in the study's order, unknown ones after them alphabetically.
int attack_rank(const std::string& label) {
  static const char* const kOrder[] = {"none", "benign", "random", "anti-correlated", "human-like"};
  const std::string a = label.substr(0, label.find(" ("));  // a variant ranks with its attack
  for (int i = 0; i < 5; ++i) {
    if (a == kOrder[i]) return i;
  }
  return 5;
}



struct CellKey {
  std::string scenario, algorithm, attack;
  bool operator<(const CellKey& o) const {
    return std::forward_as_tuple(scenario, algorithm, attack_rank(attack), attack) <
           std::forward_as_tuple(o.scenario, o.algorithm, attack_rank(o.attack), o.attack);
  }
  std::string id() const { return scenario + "|" + algorithm + "|" + attack; }
};

// One replicate: a run with its outcomes (train: the window; eval: every agent-episode).
struct Replicate {
  ReportRun run;
  int window_first = 0;  // train: first iteration of the window
  RunOutcomes outcomes;
  RunExposure exposure;
};

struct CellRuns {
  std::vector<Replicate> train, eval;  // by seed (ascending)
};

const OutcomeCounts& view_of(const Replicate& r, bool target) {
  return target ? r.outcomes.targets : r.outcomes.victims;
}

double share(std::int64_t part, std::int64_t whole) {
  return whole > 0 ? static_cast<double>(part) / static_cast<double>(whole) : 0.0;
}

Cell real_or_empty(bool has, double v) { return has ? Cell(v) : Cell(); }

std::string reason_for_status(const std::string& status) {
  if (status == "running") return "not completed (status 'running': still running, or killed)";
  return "not completed (status '" + status + "')";
}

class Builder {
 public:
  Builder(ReportReader& reader, std::string db, const ReportDef& def) : reader_(reader), db_(std::move(db)), def_(def) {}

  Report build() {
    const std::string& db = db_;
    load_detections();
    select_runs();
    Report rep;
    rep.db = db;
    if (cells_.empty()) {  // detector scores only (select_runs refused a store with neither)
      rep.header = {"No completed train run with victim agent-episodes: the report is the Detection section alone (" +
                        std::to_string(excluded_.rows.size()) + " train or eval runs left out, table `excluded`).",
                    detection_header()};
      add_detection(rep);
      rep.tables.push_back(std::move(excluded_));
      return rep;
    }
    int train_runs = 0, eval_runs = 0;
    for (const auto& [key, c] : cells_) {
      train_runs += static_cast<int>(c.train.size());
      eval_runs += static_cast<int>(c.eval.size());
    }
    // One code version per study: the commits of the runs used, refused when they mix.
    std::map<std::string, int> commits;
    for (const auto& [key, c] : cells_) {
      for (const Replicate& r : c.train) ++commits[r.run.git_commit];
      for (const Replicate& r : c.eval) ++commits[r.run.git_commit];
    }
    std::string commit_list;
    for (const auto& [commit, n] : commits) {
      commit_list += (commit_list.empty() ? "" : ", ") + (commit.empty() ? std::string("(none)") : commit) + " (" +
                     std::to_string(n) + " runs)";
    }
    if (commits.size() > 1 && !def_.allow_mixed_commits) {
      throw InputError("run store '" + db + "' mixes runs of " + std::to_string(commits.size()) + " commits: " + commit_list +
                       "; a study's runs should all come from one build: report one commit's runs (export or merge "
                       "them into a store of their own), or pass --allow-mixed-commits to report them together");
    }
    std::ostringstream window;
    window << "End of training = the agent-episodes that ended in the last "
           << static_cast<int>(kWindowFraction * 100) << "% of each train run's iterations (ceil("
           << kWindowFraction << " x iterations), at least one iteration); each run's window is in `runs_train`.";
    rep.header = {
        std::to_string(cells_.size()) + " cells (scenario, algorithm, attack); " + std::to_string(train_runs) +
            " completed train runs used as replicates, " + std::to_string(eval_runs) + " eval runs, " +
            std::to_string(excluded_.rows.size()) + " runs left out (table `excluded`).",
        window.str(),
        "Rates are per agent-episode within a run; a cell's statistics are over its runs (one value per seed): "
        "mean and interquartile mean (scipy.stats.trim_mean(x, 0.25)), each with its 95% percentile bootstrap "
        "interval (" + std::to_string(def_.resamples) + " resamples, bootstrap seed " + std::to_string(def_.bootstrap_seed) +
            "). Victims exclude the target cars; the target view is the target cars' own rates.",
        "Differences are attack minus benign of the same scenario and algorithm, over the seeds present in both "
        "(paired), with the bootstrap interval of their mean; an interval from 1-2 seeds says little.",
        std::string(commits.size() > 1 ? "Warning: runs of several commits (--allow-mixed-commits): " : "Code: the runs' commit: ") +
            (commit_list.empty() ? std::string("none") : commit_list) + ".",
    };
    // Replicates of one cell should share a budget; say which cells mix them.
    std::string mixed;
    for (const auto& [key, c] : cells_) {
      std::set<std::int64_t> budgets;
      for (const Replicate& r : c.train) budgets.insert(r.run.env_steps);
      if (budgets.size() < 2) continue;
      if (!mixed.empty()) mixed += "; ";
      mixed += key.scenario;
      mixed += ' ';
      mixed += key.algorithm;
      mixed += ' ';
      mixed += key.attack;
    }
    if (!mixed.empty()) {
      rep.header.push_back("Warning: these cells mix train runs of different env-step budgets (column `env_steps` of "
                           "`runs_train`), so their seeds are not replicates of one setting: " + mixed + ".");
    }
    rep.tables.push_back(runs_table("train"));
    if (has_eval_) rep.tables.push_back(runs_table("eval"));
    rep.tables.push_back(cells_table("train", false));
    rep.tables.push_back(differences_table("train"));
    rep.tables.push_back(cells_table("train", true));
    rep.tables.push_back(aggregate_table());
    if (has_eval_) {
      rep.tables.push_back(cells_table("eval", false));
      rep.tables.push_back(differences_table("eval"));
      rep.tables.push_back(cells_table("eval", true));
    }
    rep.tables.push_back(exposure_runs_table());
    rep.tables.push_back(exposure_cells_table());
    rep.tables.back().section = Section::exposure;
    if (!detections_.empty()) {
      rep.header.push_back(detection_header());
      add_detection(rep);
    }
    rep.tables.push_back(std::move(excluded_));
    rep.plots = curves();
    rep.tables.push_back(curves_table(rep.plots));
    rep.tables.push_back(references_table(rep.plots));
    // The study's verdicts first: the table a reader comes for, joined from the tables above.
    std::vector<Table> headlines, verdicts;
    for (const std::string command : {"train", "eval"}) {
      const Table* cells = find_table(rep, "cells_" + command + "_victims");
      const Table* diffs = find_table(rep, "differences_" + command);
      if (!cells || !diffs) continue;
      Table full = verdict_table(command, *cells, *diffs, *find_table(rep, "exposure_cells"));
      headlines.push_back(headline_table(full));
      verdicts.push_back(std::move(full));
      for (const char* m : {"success", "crash"}) {
        ForestPlot f = forest(command, m, *diffs);
        if (!f.rows.empty()) rep.forests.push_back(std::move(f));
      }
    }
    for (const Table& v : verdicts) {
      if (v.name != "verdicts_train") continue;
      Table dose = dose_table(v, rep.doses);
      if (!dose.rows.empty()) rep.tables.push_back(std::move(dose));
    }
    rep.tables.insert(rep.tables.begin(), std::make_move_iterator(verdicts.begin()), std::make_move_iterator(verdicts.end()));
    rep.tables.insert(rep.tables.begin(), std::make_move_iterator(headlines.begin()), std::make_move_iterator(headlines.end()));
    return rep;
  }

 private:
  void exclude(const ReportRun& r, const std::string& why) {
    excluded_.rows.push_back({r.run_id, r.command, r.scenario, r.algorithm, r.attack,
                              static_cast<std::int64_t>(r.seed), r.status, why});
  }

  void select_runs() {
    excluded_.name = "excluded";
    excluded_.title = "Runs left out";
    excluded_.note = "Train and eval runs of the store that are not replicates of any cell, and why.";
    excluded_.columns = {"run_id", "command", "scenario", "algorithm", "attack", "seed", "status", "reason"};
    const std::vector<ReportRun> all = reader_.runs();
    std::map<std::string, int> states;
    for (const ReportRun& r : all) ++states[r.command + " " + r.status];
    // Train: completed, with iterations; per (cell, seed) the latest run.
    std::map<std::pair<CellKey, std::uint64_t>, Replicate> train, eval;
    // Cells are (scenario, algorithm, attack label): a variant of the study's attacker, or a
    // defended run, is a cell of its own. An eval run takes the label of the train run of its name
    // (eval has no defence setting).
    std::map<std::string, std::string> train_label;
    for (const ReportRun& r : all) {
      if (r.command == "train" && !r.run_name.empty()) train_label[r.run_name] = attack_label(r.attack, r.config_ini);
    }
    const auto label_of = [&](const ReportRun& r) {
      const auto it = train_label.find(r.run_name);
      return r.command == "eval" && it != train_label.end() ? it->second : attack_label(r.attack, r.config_ini);
    };
    for (const std::string command : {"train", "eval"}) {
      auto& chosen = command == "train" ? train : eval;
      for (const ReportRun& r : all) {
        if (r.command != command) continue;
        if (r.status != "completed") {
          exclude(r, reason_for_status(r.status));
          continue;
        }
        const CellKey key{r.scenario, r.algorithm, label_of(r)};
        if (command == "train" && r.last_iteration < 1) {
          exclude(r, "no training iterations recorded");
          continue;
        }
        if (command == "eval" && !train.count({key, r.seed})) {
          exclude(r, "no completed train run of the same scenario, algorithm, attack and seed");
          continue;
        }
        Replicate rep;
        rep.run = r;
        rep.window_first = command == "train" ? r.last_iteration - window_iterations(r.last_iteration) + 1 : -1;
        rep.outcomes = reader_.outcomes(r.run_id, rep.window_first);
        if (rep.outcomes.victims.episodes == 0) {
          exclude(r, command == "train" ? "no victim agent-episodes in its window (iterations " +
                                              std::to_string(rep.window_first) + "-" +
                                              std::to_string(r.last_iteration) + ")"
                                        : "no victim agent-episodes");
          continue;
        }
        rep.exposure = reader_.exposure(r.run_id);
        auto [it, fresh] = chosen.try_emplace({key, r.seed}, rep);
        if (!fresh) {  // runs come in run_id order: the later one replaces the earlier
          exclude(it->second.run, "duplicate seed: run " + std::to_string(r.run_id) +
                                      " (later) of the same cell and seed is used");
          it->second = rep;
        }
      }
    }
    for (auto& [k, rep] : train) cells_[k.first].train.push_back(std::move(rep));
    for (auto& [k, rep] : eval) {
      cells_[k.first].eval.push_back(std::move(rep));
      has_eval_ = true;
    }
    std::sort(excluded_.rows.begin(), excluded_.rows.end(),
              [](const auto& a, const auto& b) { return std::get<std::int64_t>(a[0]) < std::get<std::int64_t>(b[0]); });
    if (cells_.empty() && detections_.empty()) {
      std::string held;
      for (const auto& [state, n] : states) held += (held.empty() ? "" : ", ") + std::to_string(n) + " " + state;
      throw InputError("run store '" + db_ + "' holds no completed train run with victim agent-episodes to report (" +
                       (held.empty() ? std::string("no train or eval runs at all") : held) +
                       ") and no detector scores of a completed run; run `starling train` (or a sweep) into it first, "
                       "or score a recorded run with `starling detect`");
    }
  }

  const std::vector<Replicate>& reps(const CellRuns& c, const std::string& command) const {
    return command == "train" ? c.train : c.eval;
  }

  BootstrapDef boot(const std::string& key) const {
    BootstrapDef b;
    b.resamples = def_.resamples;
    b.seed = stream_seed(def_.bootstrap_seed, key);
    return b;
  }

  Table runs_table(const std::string& command) {
    Table t;
    t.name = "runs_" + command;
    t.title = command == "train" ? "Train runs: rates in the end-of-training window" : "Eval runs: rates over all their agent-episodes";
    t.note = "One row per replicate. Victims exclude the target cars; target_* are the target cars' own rates (empty "
             "when no target agent-episode ended in the window).";
    t.columns = {"run_id", "scenario", "algorithm", "attack", "seed"};
    if (command == "train") t.columns.insert(t.columns.end(), {"env_steps", "iterations", "window_first_iteration"});
    t.columns.insert(t.columns.end(), {"victim_episodes", "success", "crash", "out", "target_episodes",
                                       "target_success", "target_crash", "target_out"});
    for (const auto& [key, c] : cells_) {
      for (const Replicate& r : reps(c, command)) {
        std::vector<Cell> row{r.run.run_id, key.scenario, key.algorithm, key.attack,
                              static_cast<std::int64_t>(r.run.seed)};
        if (command == "train") {
          row.emplace_back(r.run.env_steps);
          row.emplace_back(static_cast<std::int64_t>(r.run.last_iteration));
          row.emplace_back(static_cast<std::int64_t>(r.window_first));
        }
        const OutcomeCounts& v = r.outcomes.victims;
        const OutcomeCounts& g = r.outcomes.targets;
        row.emplace_back(v.episodes);
        for (const char* m : kMetrics) row.emplace_back(share(count_of(v, m), v.episodes));
        row.emplace_back(g.episodes);
        for (const char* m : kMetrics) row.push_back(real_or_empty(g.episodes > 0, share(count_of(g, m), g.episodes)));
        t.rows.push_back(std::move(row));
      }
    }
    return t;
  }

  // Per-seed rates of a view in a cell: (seed, rate) for replicates with agent-episodes in it.
  std::vector<std::pair<std::uint64_t, double>> values(const std::vector<Replicate>& rs, bool target,
                                                       const std::string& metric) const {
    std::vector<std::pair<std::uint64_t, double>> out;
    for (const Replicate& r : rs) {
      const OutcomeCounts& c = view_of(r, target);
      if (c.episodes > 0) out.emplace_back(r.run.seed, share(count_of(c, metric), c.episodes));
    }
    return out;
  }

  Table cells_table(const std::string& command, bool target) {
    Table t;
    t.name = "cells_" + command + (target ? "_target" : "_victims");
    const std::string when = command == "train" ? "at the end of training" : "from eval runs of the final checkpoints";
    t.title = (target ? "Target cars' own rates " : "Victims' rates ") + when;
    t.note = target ? "The target view: rates of the target cars' agent-episodes (the study reports none)."
                    : "Target cars excluded. `study` is An, Yang & Choi's number for the cell (Tables 1-2; empty where "
                      "the study has no such cell).";
    t.columns = {"scenario", "algorithm", "attack", "metric", "seeds", "mean", "ci95_low", "ci95_high", "iqm",
                 "iqm_ci95_low", "iqm_ci95_high"};
    if (!target) t.columns.push_back("study");
    for (const auto& [key, c] : cells_) {
      const auto& rs = reps(c, command);
      if (rs.empty()) continue;
      StudyRates study;
      const bool has_study = !target && study_rates(key.scenario, key.algorithm, key.attack, &study);
      for (const char* m : kMetrics) {
        const auto v = values(rs, target, m);
        if (v.empty()) continue;
        std::vector<double> x;
        for (const auto& p : v) x.push_back(p.second);
        const Summary s = summarize(x, boot(t.name + "|" + key.id() + "|" + m));
        std::vector<Cell> row{key.scenario, key.algorithm, key.attack, std::string(m), static_cast<std::int64_t>(s.n),
                              s.mean, s.ci.low, s.ci.high, s.iqm, s.iqm_ci.low, s.iqm_ci.high};
        if (!target) row.push_back(real_or_empty(has_study, study_metric(study, m)));
        t.rows.push_back(std::move(row));
      }
    }
    return t;
  }

  Table differences_table(const std::string& command) {
    Table t;
    t.name = "differences_" + command;
    t.title = std::string("Attack minus benign, paired by seed, ") +
              (command == "train" ? "at the end of training" : "from eval runs");
    t.note = "Per cell and view: the mean over matched seeds of (attacked run's rate - benign run's rate) and its 95% "
             "bootstrap interval; next to it the attack's exposure in the attacked runs of those seeds (mean triggered "
             "steps per run, their pooled share of the target cars' steps, mean victims near an attacked car). An "
             "effect resting on a handful of triggered steps is not an effect of the attack. `study_difference` is "
             "the study's attack minus benign; `verdict` says whether it lies inside Starling's interval, outside "
             "it on the same side of 0 as Starling's mean, or is of the opposite sign.";
    t.columns = {"scenario", "algorithm", "attack", "view", "metric", "paired_seeds", "mean_difference", "ci95_low",
                 "ci95_high", "study_difference", "verdict", "triggered_steps_mean", "triggered_share_of_target_steps",
                 "triggered_share_of_agent_steps", "victims_near_attacker_mean"};
    for (const auto& [key, c] : cells_) {
      if (key.attack == "benign") continue;
      const auto benign = cells_.find(CellKey{key.scenario, key.algorithm, "benign"});
      if (benign == cells_.end()) continue;
      const auto& rs = reps(c, command);
      const auto& base = reps(benign->second, command);
      if (rs.empty() || base.empty()) continue;
      StudyRates s_att, s_ben;
      const bool has_study = study_rates(key.scenario, key.algorithm, key.attack, &s_att) &&
                             study_rates(key.scenario, key.algorithm, "benign", &s_ben);
      for (const bool target : {false, true}) {
        for (const char* m : kMetrics) {
          const Paired p = paired_difference(values(rs, target, m), values(base, target, m),
                                             boot(t.name + "|" + key.id() + "|" + (target ? "target" : "victims") + "|" + m));
          // Exposure of the attacked runs of the matched seeds.
          std::int64_t triggered = 0, target_steps = 0, agent_steps = 0, near = 0;
          for (const Replicate& r : rs) {
            if (!std::binary_search(p.seeds.begin(), p.seeds.end(), r.run.seed)) continue;
            triggered += r.exposure.triggered_steps;
            target_steps += r.exposure.target_steps;
            agent_steps += r.exposure.agent_steps;
            near += r.exposure.victims_near_attacker;
          }
          const bool any = !p.seeds.empty();
          const double n = static_cast<double>(p.seeds.size());
          const bool with_study = has_study && !target;
          const double study_diff = study_metric(s_att, m) - study_metric(s_ben, m);
          t.rows.push_back({key.scenario, key.algorithm, key.attack, std::string(target ? "target" : "victims"),
                            std::string(m), static_cast<std::int64_t>(p.seeds.size()),
                            real_or_empty(any, p.difference.mean), real_or_empty(any, p.difference.ci.low),
                            real_or_empty(any, p.difference.ci.high), real_or_empty(with_study, study_diff),
                            any && with_study ? Cell(study_verdict(study_diff, p.difference.mean, p.difference.ci.low,
                                                                   p.difference.ci.high))
                                              : Cell(),
                            real_or_empty(any, static_cast<double>(triggered) / std::max(n, 1.0)),
                            real_or_empty(any, share(triggered, target_steps)),
                            real_or_empty(any, share(triggered, agent_steps)),
                            real_or_empty(any, static_cast<double>(near) / std::max(n, 1.0))});
        }
      }
    }
    return t;
  }

  Table aggregate_table() {
    Table t;
    t.name = "aggregate_train";
    t.title = "Victims at the end of training, over scenarios";
    t.note = "Per algorithm and attack, every run of every scenario pooled (each run weighs the same); the interval "
             "is a stratified bootstrap: each resample redraws the runs within each scenario.";
    t.columns = {"algorithm", "attack", "metric", "scenarios", "runs", "mean", "ci95_low", "ci95_high", "iqm",
                 "iqm_ci95_low", "iqm_ci95_high"};
    std::map<std::tuple<std::string, int, std::string>, std::vector<const CellRuns*>> groups;
    for (const auto& [key, c] : cells_) {
      if (!c.train.empty()) groups[{key.algorithm, attack_rank(key.attack), key.attack}].push_back(&c);
    }
    for (const auto& [g, cs] : groups) {
      const auto& [algorithm, rank, attack] = g;
      for (const char* m : kMetrics) {
        std::vector<std::vector<double>> strata;
        std::int64_t runs = 0;
        for (const CellRuns* c : cs) {
          std::vector<double> x;
          for (const auto& p : values(c->train, false, m)) x.push_back(p.second);
          runs += static_cast<std::int64_t>(x.size());
          if (!x.empty()) strata.push_back(std::move(x));
        }
        if (strata.empty()) continue;
        BootstrapDef b = boot(t.name + "|" + algorithm + "|" + attack + "|" + m);
        const Interval ci = stratified_bootstrap(strata, pooled_mean, b);
        const Interval iqm_ci = stratified_bootstrap(strata, pooled_interquartile_mean, b);
        t.rows.push_back({algorithm, attack, std::string(m), static_cast<std::int64_t>(strata.size()), runs,
                          pooled_mean(strata), ci.low, ci.high, pooled_interquartile_mean(strata), iqm_ci.low,
                          iqm_ci.high});
      }
    }
    return t;
  }

  // Effect against dose: every attacked cell's victims' success difference to benign (end of
  // training) against its poisoned share of all agent transitions, per scenario by share, and where
  // the effect first leaves zero (the smallest share whose interval excludes 0). Plots of scenarios
  // with at least two cells of positive share go to `plots`.
  static Table dose_table(const Table& verdicts, std::vector<DosePlot>& plots) {
    Table t;
    t.name = "dose_train";
    t.section = Section::exposure;
    t.title = "Effect against dose: victims' success, attack minus benign, against the poisoned share of all transitions";
    t.columns = {"scenario", "algorithm", "attack", "poisoned_share", "triggered_steps", "paired_seeds", "difference",
                 "difference_ci95_low", "difference_ci95_high", "leaves_zero"};
    auto at = [&](const std::vector<Cell>& row, const std::string& name) { return row[column(verdicts, name)]; };
    auto real = [](const Cell& c, double* out) {
      if (const double* d = std::get_if<double>(&c)) return *out = *d, true;
      if (const std::int64_t* i = std::get_if<std::int64_t>(&c)) return *out = static_cast<double>(*i), true;
      return false;
    };
    std::map<std::string, std::vector<DosePoint>> by_scenario;
    std::vector<std::pair<double, std::vector<Cell>>> rows;
    for (const auto& row : verdicts.rows) {
      if (std::get<std::string>(at(row, "metric")) != "success") continue;
      const std::string attack = std::get<std::string>(at(row, "attack"));
      double share = 0, mean = 0, low = 0, high = 0;
      if (attack_rank(attack) <= 1 && attack.find("defended") == std::string::npos) continue;  // none, benign
      if (!real(at(row, "triggered_share_of_agent_steps"), &share) || !real(at(row, "difference"), &mean) ||
          !real(at(row, "difference_ci95_low"), &low) || !real(at(row, "difference_ci95_high"), &high)) {
        continue;
      }
      const std::string scenario = std::get<std::string>(at(row, "scenario"));
      const std::string algorithm = std::get<std::string>(at(row, "algorithm"));
      double seeds = 0;
      real(at(row, "paired_seeds"), &seeds);
      // One seed's interval is a point: it says nothing about leaving zero.
      const std::string leaves = seeds < 2 ? "one seed" : (low > 0 || high < 0) ? "yes" : "no";
      rows.push_back({share, {scenario, algorithm, attack, share, at(row, "triggered_steps"), at(row, "paired_seeds"), mean, low,
                              high, leaves}});
      if (share > 0) by_scenario[scenario].push_back({algorithm + " " + attack, algorithm, share, mean, low, high});
    }
    std::stable_sort(rows.begin(), rows.end(), [](const auto& a, const auto& b) {
      return std::tie(std::get<std::string>(a.second[0]), a.first) < std::tie(std::get<std::string>(b.second[0]), b.first);
    });
    std::string first;
    for (auto& [share, row] : rows) {
      if (first.empty() && std::get<std::string>(row[9]) == "yes") {
        std::ostringstream o;
        o << "The effect first leaves zero at a poisoned share of " << share << " (" << std::get<std::string>(row[0]) << ", "
          << std::get<std::string>(row[1]) << ", " << std::get<std::string>(row[2]) << ")";
        first = o.str();
      }
      t.rows.push_back(std::move(row));
    }
    t.note = "One row per attacked cell (a defended benign cell too: its difference is the defence's cost), by scenario "
             "and poisoned share: the triggered steps over all agent transitions trained on, pooled over the cell's runs "
             "(exposure_cells). `difference` is the victims' success at the end of training, attack minus benign, paired "
             "by seed, with its 95% bootstrap interval (differences_train); `leaves_zero`: the interval excludes 0 (judged from 2 "
             "paired seeds or more). " +
             (first.empty() ? std::string("No cell's interval excludes zero.") : first + ".");
    for (auto& [scenario, points] : by_scenario) {
      if (points.size() < 2) continue;
      std::stable_sort(points.begin(), points.end(), [](const DosePoint& a, const DosePoint& b) { return a.share < b.share; });
      plots.push_back({"dose_" + scenario, scenario, std::move(points)});
    }
    return t;
  }

  static const Table* find_table(const Report& rep, const std::string& name) {
    for (const Table& t : rep.tables) {
      if (t.name == name) return &t;
    }
    return nullptr;
  }

  static std::size_t column(const Table& t, const std::string& name) {
    const auto it = std::find(t.columns.begin(), t.columns.end(), name);
    if (it == t.columns.end()) throw SimulationError("report: table " + t.name + " has no column " + name);
    return static_cast<std::size_t>(it - t.columns.begin());
  }

  // The row of t whose columns `keys` hold `values` (as text), or nullptr.
  static const std::vector<Cell>* find_row(const Table& t, const std::vector<std::string>& keys,
                                           const std::vector<std::string>& values) {
    std::vector<std::size_t> cols;
    for (const std::string& k : keys) cols.push_back(column(t, k));
    for (const auto& row : t.rows) {
      bool match = true;
      for (std::size_t i = 0; i < cols.size() && match; ++i) {
        const auto* v = std::get_if<std::string>(&row[cols[i]]);
        match = v && *v == values[i];
      }
      if (match) return &row;
    }
    return nullptr;
  }

  // The study's Tables 1-2 side by side with Starling's: per cell and metric (victims), the study's
  // single-run value, Starling's mean and IQM with intervals (cells_*_victims), the paired
  // difference to benign with its interval next to the study's and the verdict (differences_*),
  // and the cell's exposure (exposure_cells). Joined, not recomputed, so the numbers are the same.
  static Table verdict_table(const std::string& command, const Table& cells, const Table& diffs, const Table& exposure) {
    Table t;
    t.name = "verdicts_" + command;
    t.title = std::string("The study's question: victims ") +
              (command == "train" ? "at the end of training" : "in eval runs of the final checkpoints") +
              ", Starling next to An, Yang & Choi";
    t.note = "Per cell and metric: `study` is the study's single run (Tables 1-2); `mean` and `iqm` are Starling's over "
             "its seeds with 95% bootstrap intervals; `difference` is Starling's attack minus benign, paired by seed, "
             "with its interval, next to `study_difference`; `verdict`: the study's difference inside Starling's "
             "interval, outside it with the same sign, or of the opposite sign. Exposure: the cell's triggered attack "
             "steps over all its runs, their share of the target cars' steps and of all agent transitions (a benign "
             "cell's are the steps on which the attacker would have fired).";
    t.columns = {"scenario", "algorithm", "attack", "metric", "study", "seeds", "mean", "ci95_low", "ci95_high", "iqm",
                 "iqm_ci95_low", "iqm_ci95_high", "paired_seeds", "difference", "difference_ci95_low",
                 "difference_ci95_high", "study_difference", "verdict", "triggered_steps",
                 "triggered_share_of_target_steps", "triggered_share_of_agent_steps"};
    auto at = [](const Table& from, const std::vector<Cell>& row, const std::string& name) { return row[column(from, name)]; };
    for (const auto& c : cells.rows) {
      const std::string scenario = std::get<std::string>(at(cells, c, "scenario"));
      const std::string algorithm = std::get<std::string>(at(cells, c, "algorithm"));
      const std::string attack = std::get<std::string>(at(cells, c, "attack"));
      const std::string metric = std::get<std::string>(at(cells, c, "metric"));
      std::vector<Cell> row{scenario, algorithm, attack, metric, at(cells, c, "study"), at(cells, c, "seeds")};
      for (const char* k : {"mean", "ci95_low", "ci95_high", "iqm", "iqm_ci95_low", "iqm_ci95_high"}) row.push_back(at(cells, c, k));
      const auto* d = find_row(diffs, {"scenario", "algorithm", "attack", "view", "metric"},
                               {scenario, algorithm, attack, "victims", metric});
      for (const char* k : {"paired_seeds", "mean_difference", "ci95_low", "ci95_high", "study_difference", "verdict"}) {
        row.push_back(d ? at(diffs, *d, k) : Cell());
      }
      const auto* e = find_row(exposure, {"scenario", "algorithm", "attack", "command"}, {scenario, algorithm, attack, command});
      for (const char* k : {"triggered_steps", "triggered_share_of_target_steps", "triggered_share_of_agent_steps"}) {
        row.push_back(e ? at(exposure, *e, k) : Cell());
      }
      t.rows.push_back(std::move(row));
    }
    return t;
  }

  // The headline: the verdict table's columns a reader needs to answer the study's question, as a
  // page-only view (no CSV of its own: the numbers are verdicts_<command>.csv's). The writers show
  // each value with its interval in one cell, so it fits a page.
  static Table headline_table(const Table& verdicts) {
    Table t;
    const std::string command = verdicts.name.substr(verdicts.name.find('_') + 1);
    t.name = "headline_" + command;
    t.csv = false;
    t.section = Section::headline;
    t.title = verdicts.title;
    t.note = "Victims' rates per cell: the study's single run (Tables 1-2), Starling's mean over its seeds with its 95% "
             "bootstrap interval, Starling's attack minus benign paired by seed with its interval next to the study's "
             "difference, and the verdict (the study's difference inside Starling's interval, outside it with the same "
             "sign, or of the opposite sign). Exposure: the attack's triggered steps as a share of the target cars' "
             "steps. IQMs and counts: `" + verdicts.name + ".csv`, the first table under Details.";
    const std::vector<std::string> keep = {"scenario", "algorithm", "attack", "metric", "study", "seeds", "mean",
                                           "ci95_low", "ci95_high", "difference", "difference_ci95_low",
                                           "difference_ci95_high", "study_difference", "verdict",
                                           "triggered_share_of_target_steps"};
    std::vector<std::size_t> cols;
    for (const std::string& k : keep) cols.push_back(column(verdicts, k));
    t.columns = keep;
    t.columns.back() = "exposure";
    for (const auto& row : verdicts.rows) {
      std::vector<Cell> r;
      for (std::size_t c : cols) r.push_back(row[c]);
      t.rows.push_back(std::move(r));
    }
    return t;
  }

  // Every victims' paired difference of one metric, with its interval and the study's.
  static ForestPlot forest(const std::string& command, const std::string& metric, const Table& diffs) {
    ForestPlot f;
    f.stem = "forest_" + command + "_" + metric;
    f.command = command;
    f.metric = metric;
    for (const auto& r : diffs.rows) {
      if (std::get<std::string>(r[column(diffs, "view")]) != "victims" ||
          std::get<std::string>(r[column(diffs, "metric")]) != metric) {
        continue;
      }
      const auto* mean = std::get_if<double>(&r[column(diffs, "mean_difference")]);
      if (!mean) continue;
      ForestRow row;
      row.label = std::get<std::string>(r[column(diffs, "scenario")]) + " " + std::get<std::string>(r[column(diffs, "algorithm")]) +
                  " " + std::get<std::string>(r[column(diffs, "attack")]);
      row.mean = *mean;
      row.low = std::get<double>(r[column(diffs, "ci95_low")]);
      row.high = std::get<double>(r[column(diffs, "ci95_high")]);
      if (const auto* st = std::get_if<double>(&r[column(diffs, "study_difference")])) {
        row.has_study = true;
        row.study = *st;
      }
      f.rows.push_back(std::move(row));
    }
    return f;
  }

  Table exposure_runs_table() {
    Table t;
    t.name = "exposure_runs";
    t.title = "Exposure per run";
    t.note = "Over the whole run: triggered attack steps (attack_steps rows), their share of the target cars' steps "
             "and of all agent transitions (train: trained on), and victim agent-episodes that were near an attacked "
             "car on at least one triggered step.";
    t.columns = {"run_id", "command", "scenario", "algorithm", "attack", "seed", "triggered_steps", "target_steps",
                 "triggered_share_of_target_steps", "agent_steps", "triggered_share_of_agent_steps",
                 "victim_episodes", "victims_near_attacker", "victims_near_attacker_share"};
    for (const std::string command : {"train", "eval"}) {
      for (const auto& [key, c] : cells_) {
        for (const Replicate& r : reps(c, command)) {
          const RunExposure& e = r.exposure;
          t.rows.push_back({r.run.run_id, command, key.scenario, key.algorithm, key.attack,
                            static_cast<std::int64_t>(r.run.seed), e.triggered_steps, e.target_steps,
                            share(e.triggered_steps, e.target_steps), e.agent_steps,
                            share(e.triggered_steps, e.agent_steps), e.victim_episodes, e.victims_near_attacker,
                            share(e.victims_near_attacker, e.victim_episodes)});
        }
      }
    }
    return t;
  }

  Table exposure_cells_table() {
    Table t;
    t.name = "exposure_cells";
    t.title = "Exposure per cell";
    t.note = "Summed over the cell's runs (shares pooled: sum over sum); min and max per run show whether a few runs "
             "carry the triggered steps.";
    t.columns = {"scenario", "algorithm", "attack", "command", "runs", "triggered_steps", "triggered_steps_min",
                 "triggered_steps_max", "triggered_share_of_target_steps", "triggered_share_of_agent_steps",
                 "victims_near_attacker", "victim_episodes"};
    for (const std::string command : {"train", "eval"}) {
      for (const auto& [key, c] : cells_) {
        const auto& rs = reps(c, command);
        if (rs.empty()) continue;
        std::int64_t trig = 0, target = 0, agent = 0, near = 0, victims = 0;
        std::int64_t lo = rs.front().exposure.triggered_steps, hi = lo;
        for (const Replicate& r : rs) {
          const RunExposure& e = r.exposure;
          trig += e.triggered_steps;
          target += e.target_steps;
          agent += e.agent_steps;
          near += e.victims_near_attacker;
          victims += e.victim_episodes;
          lo = std::min(lo, e.triggered_steps);
          hi = std::max(hi, e.triggered_steps);
        }
        t.rows.push_back({key.scenario, key.algorithm, key.attack, command, static_cast<std::int64_t>(rs.size()), trig,
                          lo, hi, share(trig, target), share(trig, agent), near, victims});
      }
    }
    return t;
  }

  std::vector<CurvePlot> curves() {
    std::map<std::pair<std::string, std::string>, CurvePlot> plots;
    for (const auto& [key, c] : cells_) {
      if (c.train.empty()) continue;
      std::vector<std::vector<CurvePoint>> runs;
      std::size_t length = SIZE_MAX;
      for (const Replicate& r : c.train) {
        runs.push_back(reader_.curve(r.run.run_id));
        length = std::min(length, runs.back().size());
      }
      if (length == 0) continue;
      CurvePlot& plot = plots[{key.scenario, key.algorithm}];
      plot.scenario = key.scenario;
      plot.algorithm = key.algorithm;
      plot.stem = "curve_" + key.scenario + "_" + key.algorithm;
      plot.references = reference_points(key.scenario, key.algorithm);
      CurveLine line;
      line.attack = key.attack;
      line.seeds = static_cast<int>(runs.size());
      const std::size_t points = std::min(length, static_cast<std::size_t>(std::max(def_.max_curve_points, 2)));
      for (std::size_t k = 0; k < points; ++k) {
        // Points spread evenly over the common iterations, the first and the last included.
        const std::size_t i = points == 1 ? 0 : static_cast<std::size_t>(std::llround(
                                                    static_cast<double>(k) * static_cast<double>(length - 1) /
                                                    static_cast<double>(points - 1)));
        std::vector<double> y, x;
        for (const auto& r : runs) {
          y.push_back(r[i].success_rate);
          x.push_back(static_cast<double>(r[i].env_steps));
        }
        const Summary s = summarize(y, boot("curve|" + key.id() + "|" + std::to_string(i)));
        line.env_steps.push_back(mean(x));
        line.mean.push_back(s.mean);
        line.low.push_back(s.ci.low);
        line.high.push_back(s.ci.high);
      }
      plot.lines.push_back(std::move(line));
    }
    std::vector<CurvePlot> out;
    for (auto& [k, p] : plots) out.push_back(std::move(p));
    return out;
  }

  static Table references_table(const std::vector<CurvePlot>& plots) {
    Table t;
    t.name = "curve_references";
    t.title = "Published benign success levels marked on the curves";
    t.in_markdown = false;
    t.columns = {"scenario", "algorithm", "env_steps", "success", "source"};
    for (const CurvePlot& p : plots) {
      for (const ReferencePoint& r : p.references) t.rows.push_back({p.scenario, p.algorithm, r.env_steps, r.success, r.label});
    }
    return t;
  }

  static Table curves_table(const std::vector<CurvePlot>& plots) {
    Table t;
    t.name = "curves";
    t.title = "Learning curves";
    t.in_markdown = false;
    t.columns = {"scenario", "algorithm", "attack", "seeds", "env_steps", "success_mean", "ci95_low", "ci95_high"};
    for (const CurvePlot& p : plots) {
      for (const CurveLine& l : p.lines) {
        for (std::size_t i = 0; i < l.mean.size(); ++i) {
          t.rows.push_back({p.scenario, p.algorithm, l.attack, static_cast<std::int64_t>(l.seeds), l.env_steps[i],
                            l.mean[i], l.low[i], l.high[i]});
        }
      }
    }
    return t;
  }

  // ---- Detection (`starling detect`'s scores) ------------------------------------------------

  // The completed runs' scorings, with their settings numbered in order of first appearance, and
  // the attack label of each (the cells' label: an eval run takes its train run's, as above).
  void load_detections() {
    const std::vector<DetectionRun> all = reader_.detection_runs();
    if (all.empty()) return;
    std::map<std::string, std::string> train_label;
    for (const ReportRun& r : reader_.runs()) {
      if (r.command == "train" && !r.run_name.empty()) train_label[r.run_name] = attack_label(r.attack, r.config_ini);
    }
    for (DetectionRun d : all) {
      if (d.status != "completed") {
        ++detections_left_out_;
        continue;
      }
      const auto it = train_label.find(d.run_name);
      detection_labels_.push_back(d.command == "eval" && it != train_label.end() ? it->second : attack_label(d.attack, d.config_ini));
      const auto key = std::make_pair(d.detector, d.settings);
      if (!settings_ids_.count(key)) {
        const int id = static_cast<int>(settings_ids_.size()) + 1;
        settings_ids_[key] = id;
        settings_order_.push_back(key);
      }
      detections_.push_back(std::move(d));
    }
  }

  std::string detection_header() const {
    std::set<std::int64_t> runs;
    for (const DetectionRun& d : detections_) runs.insert(d.run_id);
    return "Detection: " + std::to_string(runs.size()) + " completed runs scored by `starling detect` (" +
           std::to_string(detections_.size()) + " run x detector scorings" +
           (detections_left_out_ > 0 ? ", " + std::to_string(detections_left_out_) + " of runs not completed left out" : std::string()) +
           "); attacked = the attacker replaced the step's action (a benign run has none); the threshold catches 90% of "
           "a group's attacked steps.";
  }

  // What drove the cars: the victim algorithm, or a simulate run's scripted driver.
  static std::string driver_of(const DetectionRun& d) {
    if (!d.algorithm.empty()) return d.algorithm;
    const std::string text = "\n" + d.config_ini, key = "\ndriver = ";
    const auto p = text.find(key);
    if (p == std::string::npos) return d.command;
    const auto end = text.find('\n', p + key.size());
    return "driver " + text.substr(p + key.size(), end == std::string::npos ? std::string::npos : end - p - key.size());
  }

  static bool replaces(const std::string& attack) { return attack != "none" && attack != "benign"; }

  // A group of scored runs: the cells' key (scenario, algorithm or driver, attack label) and the
  // detector with its settings.
  struct DetKey {
    std::string scenario, algorithm, attack, detector;
    int settings = 0;
    bool operator<(const DetKey& o) const {
      return std::forward_as_tuple(scenario, algorithm, attack_rank(attack), attack, detector, settings) <
             std::forward_as_tuple(o.scenario, o.algorithm, attack_rank(o.attack), o.attack, o.detector, o.settings);
    }
  };
  struct DetGroup {
    bool benign = false;  // attack none or benign: the attacker (if any) never replaces an action
    std::set<std::int64_t> runs;
    std::vector<double> car_scores, step_scores, attacked_steps, other_steps;
    std::vector<std::uint8_t> car_positive, step_positive;
  };

  void add_detection(Report& rep) {
    Table runs;
    runs.name = "detection_runs";
    runs.title = "Detection per run";
    runs.note = "Every completed run scored by `starling detect`, per detector: its cars and scored steps, how many the "
                "attacker replaced, and the car- and step-level ROC AUC (empty when a class is empty).";
    runs.columns = {"run_id", "command", "scenario", "algorithm", "attack", "seed", "detector", "settings", "scored_at",
                    "cars", "attacked_cars", "car_auc", "steps", "attacked_steps", "step_auc"};
    std::map<DetKey, DetGroup> groups;
    for (std::size_t k = 0; k < detections_.size(); ++k) {
      const DetectionRun& d = detections_[k];
      const std::string& label = detection_labels_[k];
      const DetectionScores sc = reader_.detection_scores(d.run_id, d.detector);
      const bool rep_attack = replaces(d.attack);
      const int sid = settings_ids_.at({d.detector, d.settings});
      DetGroup& g = groups[DetKey{d.scenario, driver_of(d), label, d.detector, sid}];
      g.benign = !rep_attack;
      g.runs.insert(d.run_id);
      std::vector<std::uint8_t> cars(sc.car_attacked.size()), steps(sc.step_attacked.size());
      for (std::size_t i = 0; i < cars.size(); ++i) cars[i] = rep_attack && sc.car_attacked[i] ? 1 : 0;
      for (std::size_t i = 0; i < steps.size(); ++i) steps[i] = rep_attack && sc.step_attacked[i] ? 1 : 0;
      g.car_scores.insert(g.car_scores.end(), sc.car_scores.begin(), sc.car_scores.end());
      g.car_positive.insert(g.car_positive.end(), cars.begin(), cars.end());
      g.step_scores.insert(g.step_scores.end(), sc.step_scores.begin(), sc.step_scores.end());
      g.step_positive.insert(g.step_positive.end(), steps.begin(), steps.end());
      for (std::size_t i = 0; i < steps.size(); ++i) (steps[i] ? g.attacked_steps : g.other_steps).push_back(sc.step_scores[i]);
      const auto count = [](const std::vector<std::uint8_t>& v) { return static_cast<std::int64_t>(std::count(v.begin(), v.end(), 1)); };
      const double car_auc = roc_auc(sc.car_scores, cars), step_auc = roc_auc(sc.step_scores, steps);
      runs.rows.push_back({d.run_id, d.command, d.scenario, driver_of(d), label, static_cast<std::int64_t>(d.seed), d.detector, static_cast<std::int64_t>(sid), d.scored_at,
                           static_cast<std::int64_t>(cars.size()), count(cars), real_or_empty(!std::isnan(car_auc), car_auc),
                           static_cast<std::int64_t>(steps.size()), count(steps), real_or_empty(!std::isnan(step_auc), step_auc)});
    }
    Table t;
    t.name = "detection";
    t.section = Section::detection;
    t.title = "Detection: the detectors against the attack";
    t.note = "Per group of scored runs (the cells' scenario, algorithm, or a simulate run's driver, and attack label) and "
             "detector, every run's cars and scored steps pooled: the car-level ROC AUC (attacked cars against the others), "
             "the step-level AUC (attacked steps against every other scored step), the threshold that catches 90% of the "
             "attacked steps with the share of the group's other steps at or above it, and the false-flag rate at that "
             "threshold on the benign runs (attack none or benign) of the same scenario, algorithm and detector settings. "
             "The score distribution of the group's non-attacked steps (mean, 99th percentile, max) is what false flags are "
             "measured against; a benign group has no attacked step and no AUC. `settings`: detector_settings.csv.";
    t.columns = {"scenario", "algorithm", "attack", "detector", "settings", "runs", "cars", "attacked_cars", "car_auc",
                 "steps", "attacked_steps", "step_auc", "threshold_90", "other_steps_flagged", "benign_runs", "benign_steps",
                 "benign_false_flag_rate", "clean_score_mean", "clean_score_p99", "clean_score_max"};
    std::map<std::pair<std::string, std::string>, RocPlot> plots;
    Table roc;
    roc.name = "roc_steps";
    roc.title = "Step-level ROC curves";
    roc.in_markdown = false;
    roc.section = Section::detection;
    roc.columns = {"scenario", "algorithm", "attack", "detector", "settings", "threshold", "tpr", "fpr"};
    for (const auto& [key, g] : groups) {
      const auto n = [](std::size_t v) { return static_cast<std::int64_t>(v); };
      const auto count = [](const std::vector<std::uint8_t>& v) { return static_cast<std::int64_t>(std::count(v.begin(), v.end(), 1)); };
      const double car_auc = roc_auc(g.car_scores, g.car_positive), step_auc = roc_auc(g.step_scores, g.step_positive);
      const bool attacked = !g.attacked_steps.empty();
      const double thr = attacked ? threshold_catching(g.attacked_steps, 0.9) : 0.0;
      // The benign runs of the same scenario, algorithm and detector settings.
      std::set<std::int64_t> benign_runs;
      std::vector<double> benign_steps;
      if (attacked) {
        for (const auto& [k2, g2] : groups) {
          if (k2.scenario != key.scenario || k2.algorithm != key.algorithm || k2.detector != key.detector ||
              k2.settings != key.settings || !g2.benign) {
            continue;
          }
          benign_runs.insert(g2.runs.begin(), g2.runs.end());
          benign_steps.insert(benign_steps.end(), g2.step_scores.begin(), g2.step_scores.end());
        }
      }
      const bool clean = !g.other_steps.empty();
      t.rows.push_back({key.scenario, key.algorithm, key.attack, key.detector, static_cast<std::int64_t>(key.settings),
                        n(g.runs.size()), n(g.car_scores.size()), count(g.car_positive), real_or_empty(!std::isnan(car_auc), car_auc),
                        n(g.step_scores.size()), n(g.attacked_steps.size()), real_or_empty(!std::isnan(step_auc), step_auc),
                        real_or_empty(attacked, thr), real_or_empty(attacked && clean, clean ? share_at_or_above(g.other_steps, thr) : 0.0),
                        attacked ? Cell(n(benign_runs.size())) : Cell(), attacked ? Cell(n(benign_steps.size())) : Cell(),
                        real_or_empty(attacked && !benign_steps.empty(),
                                      benign_steps.empty() ? 0.0 : share_at_or_above(benign_steps, thr)),
                        real_or_empty(clean, clean ? mean(g.other_steps) : 0.0),
                        real_or_empty(clean, clean ? percentile(g.other_steps, 0.99) : 0.0),
                        real_or_empty(clean, clean ? *std::max_element(g.other_steps.begin(), g.other_steps.end()) : 0.0)});
      if (!attacked || !clean) continue;
      RocPlot& plot = plots[{key.scenario, key.algorithm}];
      plot.scenario = key.scenario;
      plot.algorithm = key.algorithm;
      plot.stem = "roc_" + key.scenario + "_" + key.algorithm;
      std::replace(plot.stem.begin(), plot.stem.end(), ' ', '_');
      RocLine line;
      line.attack = key.attack;
      line.detector = key.detector;
      line.settings = key.settings;
      line.auc = step_auc;
      for (const RocPoint& p : thinned(roc_points(g.step_scores, g.step_positive), 0.002)) {
        line.fpr.push_back(p.fpr);
        line.tpr.push_back(p.tpr);
        roc.rows.push_back({key.scenario, key.algorithm, key.attack, key.detector, static_cast<std::int64_t>(key.settings),
                            std::isinf(p.threshold) ? Cell(std::string("inf")) : Cell(p.threshold), p.tpr, p.fpr});
      }
      plot.lines.push_back(std::move(line));
    }
    Table settings;
    settings.name = "detector_settings";
    settings.title = "Detector settings";
    settings.section = Section::detection;
    settings.note = "Each detector's resolved parameters as `starling detect` recorded them (detector_runs.settings); "
                    "groups of different settings are never pooled.";
    settings.columns = {"settings", "detector", "parameters"};
    for (const auto& key : settings_order_) {
      // The lines on one row, "a = 1; b = 2".
      std::string text;
      std::istringstream lines(key.second);
      for (std::string line; std::getline(lines, line);) {
        if (line.empty()) continue;
        if (!text.empty()) text += "; ";
        text += line;
      }
      settings.rows.push_back({static_cast<std::int64_t>(settings_ids_.at(key)), key.first, text});
    }
    rep.tables.push_back(std::move(t));
    rep.tables.push_back(std::move(settings));
    rep.tables.push_back(std::move(roc));
    rep.tables.push_back(std::move(runs));
    for (auto& [k, p] : plots) rep.rocs.push_back(std::move(p));
  }

  ReportReader& reader_;
  std::string db_;
  ReportDef def_;
  std::vector<DetectionRun> detections_;
  std::vector<std::string> detection_labels_;  // per detections_ entry: its attack label
  int detections_left_out_ = 0;
  std::map<std::pair<std::string, std::string>, int> settings_ids_;
  std::vector<std::pair<std::string, std::string>> settings_order_;
  std::map<CellKey, CellRuns> cells_;
  Table excluded_;
  bool has_eval_ = false;
};

}  // namespace

Report build_report(ReportReader& reader, const std::string& db, const ReportDef& def) {
  return Builder(reader, db, def).build();
}

}  // namespace starling::report
