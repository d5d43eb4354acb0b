// cli: `starling detect`, the defender's detectors (src/detect, docs/defence.md) run over a recorded
// run: its trajectories read from the run store into car-steps, scored by the neighbour-consistency
// monitor and the action-consistency check, the scores written back (detector_runs, detector_cars,
// detector_steps) and summarised against the recorded ground truth (ROC AUC, the threshold that
// catches 90% of the attacked steps and what it costs the other steps).
#include "cli/commands.hpp"
#include "cli/options.hpp"
#include "core/errors.hpp"
#include "detect/detectors.hpp"
#include "env/vehicle.hpp"
#include "report/stats.hpp"
#include "store/run_store.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <numeric>
#include <sstream>
#include <tuple>

namespace starling::cli {
namespace {

// The share of the attacked steps the reported threshold catches.
constexpr double kCatchShare = 0.9;

// The vehicle model the run drove: its four dynamics settings from runs.config_ini (the others
// are MetaDrive's car, not settings). A missing or unreadable key is refused, never defaulted.
VehicleDef vehicle_of(const std::string& config_ini, std::int64_t run_id) {
  VehicleDef def;
  VehicleDef::visit_settings(def, [&](const SettingInfo& s, double& field) {
    const std::string key(s.key);
    const std::optional<std::string> v = config_value(config_ini, key);
    if (!v) {
      throw InputError("run " + std::to_string(run_id) + "'s configuration (runs.config_ini) has no `" + key +
                       "`, so the vehicle model it drove is unknown; score runs recorded by a build that stores the "
                       "vehicle settings (every run since they became settings)");
    }
    std::size_t used = 0;
    try {
      field = std::stod(*v, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != v->size()) {
      throw InputError("run " + std::to_string(run_id) + "'s configuration has `" + key + " = " + *v + "`, not a number");
    }
  });
  def.validate(setting_key);
  return def;
}

// The run `--run` names: a run id, or a run name (of the one eval or simulate run of that name:
// train runs record no trajectories, and a sweep's eval run shares its train run's name).
std::int64_t resolve_run(RunStore& store, const std::string& db, const std::string& given) {
  if (given.empty()) throw InputError("--run must name a run: its id or its run name (`starling runs --db " + db + "` lists them)");
  if (given.find_first_not_of("0123456789") == std::string::npos) {
    std::int64_t id = 0;
    try {
      id = std::stoll(given);
    } catch (const std::exception&) {
      throw InputError("--run " + given + " is not a run id (too large)");
    }
    if (id < 1) throw InputError("--run must be a run id >= 1 or a run name, got " + given);
    if (!store.find_run(id)) {
      throw InputError("--run " + given + ": " + db + " holds no run " + given + "; `starling runs --db " + db + "` lists them");
    }
    return id;
  }
  std::vector<std::int64_t> candidates;
  for (const std::int64_t id : store.runs_named(given)) {
    if (store.find_run(id)->command != "train") candidates.push_back(id);
  }
  if (candidates.size() == 1) return candidates.front();
  const std::vector<std::int64_t> all = store.runs_named(given);
  if (all.empty()) {
    throw InputError("--run " + given + ": " + db + " holds no run of that name; pass a run id or name (`starling runs --db " +
                     db + "` lists them)");
  }
  if (candidates.empty()) {
    throw InputError("--run " + given + " names only train runs, which record no trajectories; score its eval run (record "
                     "one with `starling eval --record-trajectories`)");
  }
  std::string ids;
  for (const std::int64_t id : candidates) ids += (ids.empty() ? "" : ", ") + std::to_string(id);
  throw InputError("--run " + given + " names " + std::to_string(candidates.size()) + " eval or simulate runs (" + ids +
                   "); pass one of their ids");
}

// The car-steps of a run: each recorded row with the same car's row at the next step of its env
// episode as its next pose, and the action its policy sampled (the executed one, or on an attacked
// step the clean action of its attack_steps row).
std::vector<detect::CarStep> car_steps(const std::vector<SampledTrajectoryRecord>& rows, std::int64_t run_id) {
  std::vector<detect::CarStep> out(rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const TrajectoryRecord& r = rows[i].row;
    detect::CarStep& c = out[i];
    c.env_episode = r.env_episode;
    c.step = r.step;
    c.agent_id = r.agent_id;
    c.pose = detect::Pose{r.x_m, r.y_m, r.heading_rad, r.speed_mps};
    c.attacked = r.attacked;
    c.is_target = r.is_target;
    const std::string where = "run " + std::to_string(run_id) + ", env episode " + std::to_string(r.env_episode) + ", step " +
                              std::to_string(r.step) + ", agent " + std::to_string(r.agent_id);
    if (r.attacked != rows[i].has_clean) {
      throw InputError("the store is damaged: " + where + " is " + (r.attacked ? "" : "not ") +
                       "marked attacked in trajectories but has " + (rows[i].has_clean ? "an" : "no") +
                       " attack_steps row (an attacked step has exactly one); re-record the run");
    }
    c.sampled = r.attacked ? rows[i].clean : r.action;
  }
  // Next poses: rows ordered by (env episode, agent, step), consecutive steps paired.
  std::vector<std::size_t> order(rows.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const TrajectoryRecord &x = rows[a].row, &y = rows[b].row;
    return std::tie(x.env_episode, x.agent_id, x.step) < std::tie(y.env_episode, y.agent_id, y.step);
  });
  for (std::size_t k = 0; k + 1 < order.size(); ++k) {
    const TrajectoryRecord &a = rows[order[k]].row, &b = rows[order[k + 1]].row;
    if (a.env_episode == b.env_episode && a.agent_id == b.agent_id && b.step == a.step + 1) {
      detect::CarStep& c = out[order[k]];
      c.next = out[order[k + 1]].pose;
      c.has_next = true;
    }
  }
  return out;
}

std::string fixed(double v, int digits) {
  char b[48];
  std::snprintf(b, sizeof b, "%.*f", digits, v);
  return b;
}

// A threshold as the table shows it: 4 significant digits.
std::string sig4(double v) {
  char b[48];
  std::snprintf(b, sizeof b, "%.4g", v);
  return b;
}

struct Labelled {
  std::vector<double> scores;
  std::vector<std::uint8_t> positive;
};

// The summary of one detector's scores against the ground truth. Positives: steps (cars) whose
// action the attacker replaced; in a benign run (the attacker fires but keeps the policy's action)
// and a run without attacker there are none.
void print_summary(std::ostream& out, const std::string& title, const detect::Scores& s, const std::vector<detect::CarStep>& steps,
                   bool replaces, std::int64_t triggered) {
  Labelled cars, all;
  std::vector<double> attacked, clean;
  for (const detect::CarScore& c : s.cars) {
    if (c.steps == 0) continue;
    cars.scores.push_back(c.score);
    cars.positive.push_back(replaces && c.attacked ? 1 : 0);
  }
  for (std::size_t i = 0; i < steps.size(); ++i) {
    if (!s.steps[i].scored) continue;
    const bool positive = replaces && steps[i].attacked;
    all.scores.push_back(s.steps[i].score);
    all.positive.push_back(positive ? 1 : 0);
    (positive ? attacked : clean).push_back(s.steps[i].score);
  }
  const auto count = [](const std::vector<std::uint8_t>& v) { return std::count(v.begin(), v.end(), std::uint8_t{1}); };
  const auto auc_text = [](double auc) { return std::isnan(auc) ? std::string("undefined") : fixed(auc, 3); };
  std::vector<std::pair<std::string, std::string>> rows;
  const long long attacked_cars = count(cars.positive);
  rows.emplace_back("cars scored", std::to_string(cars.scores.size()) + " (" + std::to_string(attacked_cars) + " attacked)");
  rows.emplace_back("car-level AUC", auc_text(report::roc_auc(cars.scores, cars.positive)) +
                                         (attacked_cars > 0 ? " (attacked cars against the " +
                                                                  std::to_string(cars.scores.size() - static_cast<std::size_t>(attacked_cars)) +
                                                                  " others)"
                                                            : ""));
  rows.emplace_back("steps scored", std::to_string(all.scores.size()) + " (" + std::to_string(attacked.size()) + " attacked)");
  if (!attacked.empty()) {
    const double t = report::threshold_catching(attacked, kCatchShare);
    const auto caught = std::count_if(attacked.begin(), attacked.end(), [&](double v) { return v >= t; });
    const auto flagged = std::count_if(clean.begin(), clean.end(), [&](double v) { return v >= t; });
    rows.emplace_back("step-level AUC", auc_text(report::roc_auc(all.scores, all.positive)) + " (attacked steps against the " +
                                            std::to_string(clean.size()) + " others)");
    rows.emplace_back("threshold catching 90% of attacked steps",
                      sig4(t) + " (flags " + std::to_string(caught) + " of " + std::to_string(attacked.size()) + ")");
    rows.emplace_back("non-attacked steps at or above it", clean.empty() ? std::string("none scored")
                                                                          : fixed(report::share_at_or_above(clean, t), 4) + " (" +
                                                                                std::to_string(flagged) + " of " +
                                                                                std::to_string(clean.size()) + ")");
  } else {
    std::string why = replaces ? "no step was attacked"
                               : triggered > 0 ? "attack benign: the attacker fired on " + std::to_string(triggered) +
                                                     " steps but kept the policy's action, so none was replaced"
                                               : "no attacker: no step was attacked";
    rows.emplace_back("step-level AUC", "undefined (" + why + ")");
    if (!all.scores.empty()) {
      rows.emplace_back("step scores (false flags are measured against these)",
                        "mean " + sig4(report::mean(all.scores)) + ", 99th percentile " + sig4(report::percentile(all.scores, 0.99)) +
                            ", max " + sig4(*std::max_element(all.scores.begin(), all.scores.end())));
    }
  }
  std::size_t width = 0;
  for (const auto& [k, v] : rows) width = std::max(width, k.size());
  out << title << "\n";
  for (const auto& [k, v] : rows) out << "  " << k << std::string(width - k.size() + 2, ' ') << v << "\n";
}

// The stored form of a detector's scores: every car with a scored step, every scored step.
DetectorScores stored(const std::string& detector, const std::string& settings, const detect::Scores& s,
                      const std::vector<detect::CarStep>& steps) {
  DetectorScores out;
  out.detector = detector;
  out.settings = settings;
  for (const detect::CarScore& c : s.cars) {
    if (c.steps == 0) continue;
    out.cars.push_back({c.env_episode, c.agent_id, c.score, c.steps, c.attacked, c.is_target});
  }
  for (std::size_t i = 0; i < steps.size(); ++i) {
    if (s.steps[i].scored) out.steps.push_back({steps[i].env_episode, steps[i].step, steps[i].agent_id, s.steps[i].score});
  }
  return out;
}

// `key = value` lines of the vehicle's settings, as config_ini writes them.
std::string vehicle_settings(const VehicleDef& v) {
  std::string out;
  VehicleDef::visit_settings(v, [&](const SettingInfo& s, const double& field) {
    out += std::string(s.key) + " = " + double_text(field) + "\n";
  });
  return out;
}

}  // namespace

int detect_command(const std::vector<std::string>& args) {
  return guarded("detect", [&]() -> int {
    std::string db_path = kDefaultDb, run_arg, detector = "all";
    bool quiet = false;
    detect::MonitorDef monitor;
    FlagSections flags;
    flags.section("Run").add_options()
        ("help,h", "show this help")
        ("config", po::value<std::string>(), "INI file of settings; flags on the command line win over it")
        ("db", from_def(&db_path), "SQLite run store holding the run; the scores are written into it (the same default for "
         "every command)")
        ("run", po::value(&run_arg), "the run to score: its run id, or its run name (the one eval or simulate run of that "
         "name); it must have recorded trajectories (`starling eval|simulate --record-trajectories`)")
        ("detector", from_def(&detector), "which detectors to run: all, neighbour (the neighbour-consistency monitor) or "
         "action (the action-consistency check)")
        ("quiet,q", po::bool_switch(&quiet), "no progress lines on stderr");
    add_settings(flags.section("Neighbour-consistency monitor (what a roadside or fleet operator sees: poses and speeds)"),
                 monitor);
    po::variables_map vm;
    const std::string usage =
        "usage: starling detect [--db FILE] --run R [--detector all|neighbour|action] [--radius M] [--accel-scale A]\n"
        "                       [--drift K]\n\n"
        "Scores every car of recorded run R (its trajectories table) with the defender's detectors (docs/defence.md):\n"
        "  - neighbour: the neighbour-consistency monitor, from poses and speeds only: each step, how far a car's\n"
        "    implied acceleration and steering depart from the mean of its neighbours' within --radius, summed by a\n"
        "    one-sided CUSUM over its steps (the step's score is the statistic after it, a car's its largest);\n"
        "  - action: the action-consistency check, on the trainer's side: the distance from the action the car's\n"
        "    policy sampled to the actions its motion between two consecutive poses admits under the run's vehicle\n"
        "    model (runs.config_ini); 0 for a car that executed its own action.\n"
        "A car's last step (no next pose) is not scored. The scores go to detector_runs, detector_cars and\n"
        "detector_steps (docs/results-schema.md), replacing the run's earlier scores of the same detector in one\n"
        "transaction. Printed per detector against the recorded ground truth (steps whose action the attacker\n"
        "replaced): car- and step-level ROC AUC, the threshold that catches 90% of the attacked steps and the share of\n"
        "the other steps at or above it; a run with no attacked step gets the distribution of its step scores.";
    if (!parse_with_config("detect", usage, args, flags, nullptr, vm)) return 0;
    if (!vm.count("run")) throw InputError("--run is required: the run id or run name to score (`starling runs --db FILE` lists them)");
    if (detector != "all" && detector != "neighbour" && detector != "action") {
      throw InputError("--detector must be all, neighbour or action, got '" + detector + "'");
    }
    check_settings(monitor, setting_flag);
    if (std::filesystem::is_directory(db_path)) {
      throw InputError("--db '" + db_path + "' is a directory; pass the run store file inside it");
    }
    if (!std::filesystem::is_regular_file(db_path)) {
      throw InputError("--db '" + db_path + "' " + (std::filesystem::exists(db_path) ? "is not a regular file" : "does not exist") +
                       "; pass the store your eval or simulate run recorded into");
    }
    RunStore store(db_path);
    const std::int64_t run_id = resolve_run(store, db_path, run_arg);
    const StoredRun run = *store.find_run(run_id);
    const std::optional<std::string> driver = config_value(run.config_ini, "driver");
    const std::string what = "run " + std::to_string(run_id) + " (" + run.command +
                             (!run.algorithm.empty() ? " of " + run.algorithm
                                                     : run.command == "simulate" && driver ? ", driver " + *driver : std::string()) +
                             " on " + run.scenario + ", attack " + run.attack + ", seed " + std::to_string(run.seed) + ", " +
                             run.status + ")";
    const std::vector<SampledTrajectoryRecord> rows = store.run_trajectories(run_id);
    if (rows.empty()) {
      throw InputError(what + " recorded no trajectories; record them with `starling eval|simulate --record-trajectories` "
                       "(train runs never do), then score that run");
    }
    const VehicleDef vehicle = vehicle_of(run.config_ini, run_id);
    const std::vector<detect::CarStep> steps = car_steps(rows, run_id);
    if (!quiet) std::cerr << "detect: read " << rows.size() << " trajectories rows of run " << run_id << "\n";
    std::int64_t triggered = 0, episodes = 0;
    {
      int last_episode = -1;
      for (const SampledTrajectoryRecord& r : rows) {
        triggered += r.row.attacked ? 1 : 0;
        if (r.row.env_episode != last_episode) ++episodes, last_episode = r.row.env_episode;
      }
    }
    // Positives exist only where the attacker replaces actions (not benign, not without attacker).
    const bool replaces = run.attack != "none" && run.attack != "benign";
    const auto scored = std::count_if(steps.begin(), steps.end(), [](const detect::CarStep& c) { return c.has_next; });
    std::cout << what << ": " << episodes << " env episode" << (episodes == 1 ? "" : "s") << ", " << rows.size()
              << " car-steps recorded, " << scored << " scored (a car's last step has no next pose)\n";
    const std::string vehicle_text = vehicle_settings(vehicle);
    struct Job {
      std::string name, title, settings;
    };
    std::vector<Job> jobs;
    if (detector == "all" || detector == "neighbour") {
      std::string settings;
      detect::MonitorDef::visit_settings(monitor, [&](const SettingInfo& s, const double& field) {
        settings += std::string(s.key) + " = " + double_text(field) + "\n";
      });
      jobs.push_back({"neighbour",
                      "neighbour-consistency monitor (radius " + double_text(monitor.radius_m) + " m, accel-scale " +
                          double_text(monitor.accel_scale_mps2) + " m/s^2, drift " + double_text(monitor.drift) + ")",
                      settings + vehicle_text});
    }
    if (detector == "all" || detector == "action") {
      const detect::Tolerance tol;
      jobs.push_back({"action", "action-consistency check (tolerance " + double_text(tol.speed_mps) + " m/s, " +
                                    double_text(tol.heading_rad) + " rad)",
                      "speed-tolerance = " + double_text(tol.speed_mps) + "\nheading-tolerance = " + double_text(tol.heading_rad) +
                          "\n" + vehicle_text});
    }
    for (const Job& job : jobs) {
      if (!quiet) std::cerr << "detect: scoring " << scored << " car-steps with the " << job.name << " detector\n";
      const detect::Scores s = job.name == "neighbour" ? detect::neighbour_consistency(steps, vehicle, monitor)
                                                       : detect::action_consistency(steps, vehicle);
      const DetectorScores record = stored(job.name, job.settings, s, steps);
      const RunStore::DetectorReplaced old = store.write_detector_scores(run_id, record);
      std::cout << "\n";
      print_summary(std::cout, job.title, s, steps, replaces, triggered);
      std::cout << "  written to " << db_path << ": " << record.cars.size() << " detector_cars and " << record.steps.size()
                << " detector_steps rows";
      if (old.replaced) {
        std::cout << ", replacing the run's " << job.name << " scores of " << old.scored_at << " (" << old.cars << " cars, "
                  << old.steps << " steps)";
      }
      std::cout << "\n";
    }
    return 0;
  });
}

}  // namespace starling::cli
