// python: the `starling._core` extension (pybind11). It binds the env, seam, attack and store
// layers for Python callers: a batched environment whose numpy arrays are views of the C++
// StepBatch (observations [rows, obs_dim], alive mask, actions written in place), and the run
// store. No simulation logic lives here, and no LibTorch: the module links the layers below learn.
// The PettingZoo-style ParallelEnv is pure Python on top (python/starling/parallel_env.py).
#include "attack/attacker.hpp"
#include "core/setting.hpp"
#include "core/errors.hpp"
#include "core/records.hpp"
#include "env/world.hpp"
#include "seam/attacked_env.hpp"
#include "store/run_store.hpp"

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

namespace py = pybind11;

namespace starling::python {
namespace {

// A keyword argument into a Def's field, by the field's type: a bool only from True / False, an
// integer only from an int in the type's range, a double from an int or a float. Anything else is
// an InputError naming the keyword (pybind11's own casts would raise a bare TypeError).
template <class T>
void set_from_python(T& field, const py::handle& v, const SettingInfo& s) {
  const std::string name = setting_python(s);
  const bool is_bool = py::isinstance<py::bool_>(v);
  if constexpr (std::is_same_v<T, bool>) {
    if (!is_bool) throw InputError(name + " must be True or False, got " + std::string(py::repr(v)));
    field = v.cast<bool>();
  } else if constexpr (std::is_integral_v<T>) {
    if (is_bool || !py::isinstance<py::int_>(v)) {
      throw InputError(name + " must be an integer (" + s.range.text(true) + "), got " + std::string(py::repr(v)));
    }
    const py::int_ i = py::reinterpret_borrow<py::int_>(v);
    if (i < py::int_(std::numeric_limits<T>::min()) || i > py::int_(std::numeric_limits<T>::max())) {
      throw InputError(name + " must be " + s.range.text(true) + " (at most " + std::to_string(std::numeric_limits<T>::max()) +
                       "), got " + std::string(py::str(v)));
    }
    field = i.cast<T>();
  } else {
    if (is_bool || !(py::isinstance<py::int_>(v) || py::isinstance<py::float_>(v))) {
      throw InputError(name + " must be a number (" + s.range.text(false) + "), got " + std::string(py::repr(v)));
    }
    field = v.cast<double>();
  }
}

// Sets the row of `def` whose Python keyword is `key`; false when none is.
template <class Def>
bool set_setting(Def& def, const std::string& key, const py::handle& v) {
  bool found = false;
  Def::visit_settings(def, [&](const SettingInfo& s, auto& field) {
    if (found || s.python.empty() || s.python != key) return;
    set_from_python(field, v, s);
    found = true;
  });
  return found;
}

template <class Def>
void append_keywords(std::string& out) {
  Def::visit_settings(Def{}, [&](const SettingInfo& s, const auto&) {
    if (!s.python.empty()) out += (out.empty() ? "" : ", ") + std::string(s.python);
  });
}

// Attack settings from keyword arguments: the two choices (target, focus) and AttackDef's rows;
// unknown keys are refused by name.
AttackDef attack_def(const std::string& action, const py::dict& options, std::uint64_t seed) {
  AttackDef def;
  def.action = parse_attack_action(action);
  def.seed = seed;
  for (const auto& [k, v] : options) {
    const std::string key = py::str(k);
    if (key == "target") def.target_mode = parse_target_mode(py::cast<std::string>(v));
    else if (key == "focus") def.focus = parse_human_like_focus(py::cast<std::string>(v));
    else if (!set_setting(def, key, v)) {
      std::string valid = "target, focus";
      append_keywords<AttackDef>(valid);
      throw InputError("unknown attack option '" + key + "'; valid: " + valid);
    }
  }
  def.validate(setting_python);
  return def;
}

// Every table row Python offers, for callers and tests: def, key (the CLI flag), python, type,
// default, unit, help and the range (lo, hi, lo_open, hi_open, off or None, text).
template <class Def>
void append_rows(py::list& out, const char* def_name) {
  Def::visit_settings(Def{}, [&](const SettingInfo& s, const auto& value) {
    if (s.python.empty()) return;
    py::dict d;
    d["def"] = def_name;
    d["key"] = std::string(s.key);
    d["python"] = std::string(s.python);
    d["type"] = std::string(s.type);
    d["default"] = value;
    d["unit"] = std::string(s.unit);
    d["help"] = std::string(s.help);
    d["numeric"] = s.range.numeric;
    d["lo"] = s.range.lo;
    d["hi"] = s.range.hi;
    d["lo_open"] = s.range.lo_open;
    d["hi_open"] = s.range.hi_open;
    d["off"] = s.range.has_off ? py::object(py::float_(s.range.off)) : py::object(py::none());
    d["range"] = s.range.text(s.integer());
    out.append(d);
  });
}

py::dict episode_dict(const AgentEpisodeRecord& r) {
  py::dict d;
  d["env_episode"] = r.env_episode;
  d["agent_id"] = r.agent_id;
  d["spawn_index"] = r.spawn_index;
  d["is_target"] = r.is_target;
  d["outcome"] = std::string(to_string(r.outcome));
  d["episode_return"] = r.episode_return;
  d["length_steps"] = r.length_steps;
  d["distance_m"] = r.distance_m;
  d["route_progress_m"] = r.route_progress_m;
  d["spawn_s_m"] = r.spawn_s_m;
  d["attacked_steps"] = r.attacked_steps;
  d["steps_near_attacker"] = r.steps_near_attacker;
  d["spawn_lane"] = r.spawn_lane;
  d["exit_edge"] = r.exit_edge;
  d["spawn_step"] = r.spawn_step;
  d["end_x_m"] = r.end_x_m;
  d["end_y_m"] = r.end_y_m;
  d["end_place"] = r.end_place;
  d["crash_with"] = r.crash_with;
  return d;
}

// One environment (SUMO in this process: one per process, as libsumo allows), the attacker and
// the seam, with the caller-visible buffers.
class Env {
 public:
  // Every keyword is a row of EnvDef's or VehicleDef's table (its Python name), or attack,
  // attack_options, sumo_options; each is checked before SUMO starts.
  Env(const std::string& scenario, const py::kwargs& kwargs) {
    EnvDef def;
    std::string attack = "none";
    py::dict attack_options;
    std::vector<std::string> sumo_options;
    for (const auto& [k, v] : kwargs) {
      const std::string key = py::str(k);
      if (key == "attack") {
        if (!py::isinstance<py::str>(v)) throw InputError("attack must be a string (none, benign, random, anti-correlated, human-like)");
        attack = v.cast<std::string>();
      } else if (key == "attack_options") {
        if (!py::isinstance<py::dict>(v)) throw InputError("attack_options must be a dict of attack settings");
        attack_options = py::reinterpret_borrow<py::dict>(v);
      } else if (key == "sumo_options") {
        if (py::isinstance<py::str>(v)) throw InputError("sumo_options must be a list of strings, not one string");
        sumo_options = v.cast<std::vector<std::string>>();
      } else if (!set_setting(def, key, v) && !set_setting(def.vehicle, key, v)) {
        std::string valid;
        append_keywords<EnvDef>(valid);
        append_keywords<VehicleDef>(valid);
        throw InputError("Env: unknown keyword '" + key + "'; valid: " + valid + ", attack, attack_options, sumo_options");
      }
    }
    def.validate_settings(setting_python);
    if (attack != "none") def_attack_ = attack_def(attack, attack_options, def.seed);
    else if (!attack_options.empty()) throw InputError("attack_options given with attack='none'; pick an attack");
    world_ = open_world(scenario, def, sumo_options);
    Environment& env = *world_.env;
    if (def_attack_) {
      def_attack_->validate_against_agents(env.agents(), setting_python);
      def_attack_->validate_against_spawns(env.max_spawns(), setting_python);
      attacker_ = std::make_unique<Attacker>(*def_attack_, env.agents());
    }
    seam_ = std::make_unique<AttackedEnv>(env, attacker_.get());
    batch_.resize(env.capacity(), env.obs_dim());
    proposed_.assign(static_cast<std::size_t>(env.capacity()), Action{});
    recorded_.assign(proposed_.size(), Action{});
    attack_name_ = attack;
    agents_ = env.agents();
    max_spawns_ = env.max_spawns();
    scenario_name_ = world_.scenario->manifest().name;
    sumo_version_ = world_.bridge->sumo_version();
  }
  ~Env() {
    try {
      close();
    } catch (...) {
    }
  }

  // Fixed at construction, so they stay readable after close().
  int capacity() const { return batch_.capacity; }
  int obs_dim() const { return batch_.obs_dim; }
  int agents() const { return agents_; }
  int max_spawns() const { return max_spawns_; }
  std::string scenario_name() const { return scenario_name_; }
  std::string sumo_version() const { return sumo_version_; }
  std::string attack() const { return attack_name_; }
  int episode() const { check_open(); return world_.env->episode(); }
  int step_count() const { check_open(); return world_.env->step_count(); }
  bool episode_done() const { check_open(); return world_.env->episode_done(); }

  // Ends the simulation (SUMO closes), so another Env can be opened in this process.
  void close() {
    if (!world_.env) return;
    if (store_) store_->flush();
    record_into(py::none(), false);
    seam_.reset();
    attacker_.reset();
    world_.env.reset();  // in reverse order of construction
    world_.scenario.reset();
    world_.bridge.reset();
  }
  bool closed() const { return !world_.env; }

  void reset(int episode) {
    check_open();
    if (episode < 0) throw py::value_error("episode must be >= 0, got " + std::to_string(episode));
    flush_episode_records();
    seam_->reset(episode, batch_);
    std::fill(proposed_.begin(), proposed_.end(), Action{});
    started_ = true;
  }

  // Executes the actions buffer (rows that are alive) and advances one env step.
  void step() {
    check_open();
    if (!started_ || world_.env->episode_done()) {
      throw py::value_error("the env episode is over (or never started): call reset() first");
    }
    for (int r = 0; r < capacity(); ++r) {
      if (!batch_.alive[r]) continue;
      const Action& a = proposed_[static_cast<std::size_t>(r)];
      if (!std::isfinite(a.steering) || !std::isfinite(a.acceleration)) {
        throw py::value_error("action of agent" + std::to_string(batch_.agent_id[r]) + " (row " + std::to_string(r) +
                              ") is not finite: [" + std::to_string(a.steering) + ", " +
                              std::to_string(a.acceleration) + "]; actions must be finite (the env clips to [-1, 1])");
      }
    }
    seam_->step(proposed_, batch_, recorded_);
    if (store_) {
      for (const AgentEpisodeRecord& rec : seam_->finished()) store_->add(rec);
      for (const AttackStepRecord& rec : seam_->attack_log()) store_->add(rec);
      if (world_.env->episode_done()) store_->flush();
    }
  }

  // The pure C++ loop the benchmark compares with: n steps of one constant action for every
  // live row (resetting to the next episode when one ends), each step timed in C++. Returns the
  // seconds of each step.
  py::array_t<double> native_steps(int n, double steering, double acceleration) {
    check_open();
    if (n < 0) throw py::value_error("n must be >= 0");
    if (!started_) reset(0);
    py::array_t<double> out(n);
    auto t = out.mutable_unchecked<1>();
    for (int i = 0; i < n; ++i) {
      const auto t0 = std::chrono::steady_clock::now();
      if (world_.env->episode_done()) reset(world_.env->episode() + 1);
      for (Action& a : proposed_) a = Action{steering, acceleration};
      seam_->step(proposed_, batch_, recorded_);
      t(i) = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    }
    return out;
  }

  // Array views of the batch, valid as long as the Env (numpy keeps it alive through `base`).
  py::array obs(py::object self) {
    return py::array_t<float>({capacity(), obs_dim()}, {sizeof(float) * static_cast<std::size_t>(obs_dim()), sizeof(float)},
                              batch_.obs.data(), self);
  }
  template <class T>
  py::array column(std::vector<T>& v, py::object self) {
    return py::array_t<T>({capacity()}, {sizeof(T)}, v.data(), self);
  }
  py::array actions(py::object self) {
    static_assert(sizeof(Action) == 2 * sizeof(double));
    return py::array_t<double>({capacity(), 2}, {sizeof(Action), sizeof(double)},
                               reinterpret_cast<double*>(proposed_.data()), self);
  }
  py::array executed(py::object self) {
    check_open();
    return py::array_t<double>({capacity(), 2}, {sizeof(Action), sizeof(double)},
                               reinterpret_cast<const double*>(seam_->executed().data()), self);
  }
  StepBatch& batch() { return batch_; }

  std::vector<py::dict> finished() const {
    check_open();
    std::vector<py::dict> out;
    for (const AgentEpisodeRecord& r : seam_->finished()) out.push_back(episode_dict(r));
    return out;
  }
  std::vector<py::dict> attack_log() const {
    check_open();
    std::vector<py::dict> out;
    for (const AttackStepRecord& r : seam_->attack_log()) {
      py::dict d;
      d["env_episode"] = r.env_episode;
      d["step"] = r.step;
      d["target_agent"] = r.target_agent;
      d["neighbour_count"] = r.neighbour_count;
      d["mean_neighbour_action"] = std::vector<double>{r.mean_neighbour_action.steering, r.mean_neighbour_action.acceleration};
      d["clean_action"] = std::vector<double>{r.clean_action.steering, r.clean_action.acceleration};
      d["applied_action"] = std::vector<double>{r.applied_action.steering, r.applied_action.acceleration};
      out.push_back(d);
    }
    return out;
  }
  bool is_target(std::int64_t agent_id) const { return attacker_ && attacker_->is_target(agent_id); }

  // Records into store (a run must be open there): agent-episodes and attack steps as they end,
  // and with trajectories=True every car's pose and action per step. None stops recording.
  void record_into(py::object store, bool trajectories);

 private:
  void check_open() const {
    if (!world_.env) throw py::value_error("this Env is closed");
  }
  void flush_episode_records() {
    if (store_) store_->flush();
  }

  World world_;
  std::optional<AttackDef> def_attack_;
  std::unique_ptr<Attacker> attacker_;
  std::unique_ptr<AttackedEnv> seam_;
  StepBatch batch_;
  std::vector<Action> proposed_, recorded_;
  std::string attack_name_, scenario_name_, sumo_version_;
  int agents_ = 0, max_spawns_ = 0;
  bool started_ = false;
  py::object store_ref_;  // keeps the Python RunStore alive while recording
  RunStore* store_ = nullptr;
};

void Env::record_into(py::object store, bool trajectories) {
  if (store.is_none()) {
    if (store_) store_->flush();
    store_ = nullptr;
    store_ref_ = py::none();
    if (seam_) seam_->set_trajectory_sink({});
    return;
  }
  check_open();
  RunStore* s = store.cast<RunStore*>();
  if (s->run_id() < 0) throw py::value_error("record_into: the store has no open run; call begin_run() first");
  store_ = s;
  store_ref_ = store;
  if (trajectories) {
    seam_->set_trajectory_sink([s](std::span<const TrajectoryRecord> rows) {
      for (const TrajectoryRecord& r : rows) s->add(r);
    });
  } else {
    seam_->set_trajectory_sink({});
  }
}

RunStatus parse_status(const std::string& s) {
  if (s == "completed") return RunStatus::Completed;
  if (s == "failed") return RunStatus::Failed;
  if (s == "interrupted") return RunStatus::Interrupted;
  throw py::value_error("status must be 'completed', 'failed' or 'interrupted', got '" + s + "'");
}

}  // namespace
}  // namespace starling::python

PYBIND11_MODULE(_core, m) {
  using namespace starling;
  using namespace starling::python;
  m.doc() = "Starling's C++ core: the batched multi-agent driving env (SUMO via libsumo) and the run store";

  // InputError (bad input, the user's to fix) is a ValueError; SimulationError a RuntimeError.
  static py::exception<InputError> input_error(m, "InputError", PyExc_ValueError);
  static py::exception<SimulationError> simulation_error(m, "SimulationError", PyExc_RuntimeError);
  m.def(
      "settings",
      [] {
        py::list rows;
        append_rows<EnvDef>(rows, "env");
        append_rows<VehicleDef>(rows, "vehicle");
        append_rows<AttackDef>(rows, "attack");
        return rows;
      },
      "Every setting Python takes (Env keywords: def env / vehicle; attack_options: def attack) as dicts: python "
      "(the keyword), key (the CLI flag and INI key), type, default, unit, help, the range (lo, hi, lo_open, hi_open, "
      "off, text). One table per Def in the C++ headers declares them.");
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      input_error(e.what());
    } catch (const SimulationError& e) {
      simulation_error(e.what());
    }
  });

  m.attr("OBS_DIM") = ObservationLayout::kDim;

  // A store the Python program drops with a run still open (no end_run, an exception, the
  // interpreter's exit) ends that run 'interrupted' with the reason, instead of leaving it 'running'.
  struct EndOpenRun {
    void operator()(RunStore* s) const {
      if (s && s->run_open()) {
        try {
          s->end_run(RunStatus::Interrupted, "the Python RunStore was dropped without end_run()");
        } catch (...) {
          // a destructor must not throw; the row stays running, as after SIGKILL
        }
      }
      delete s;
    }
  };
  py::class_<RunStore, std::unique_ptr<RunStore, EndOpenRun>>(m, "RunStore", "The SQLite run store (docs/results-schema.md); one per thread.")
      .def(py::init([](const std::string& path) {
             if (path.empty() || path == ":memory:" || path.rfind("file:", 0) == 0) {
               throw InputError("RunStore: path must name a database file (got '" + path +
                                "'; an empty path or :memory: would record into a database that vanishes)");
             }
             return std::unique_ptr<RunStore, EndOpenRun>(new RunStore(path));
           }),
           py::arg("path"))
      .def(
          "begin_run",
          [](RunStore& s, const std::string& scenario, const std::string& config_ini, const py::object& seed_obj,
             const std::string& attack, const std::string& command, const std::string& algorithm,
             const std::string& sumo_version) {
            if (s.run_open()) {
              throw InputError("begin_run: run " + std::to_string(s.run_id()) + " is still open; call end_run() first");
            }
            for (const unsigned char c : scenario) {
              if (c < 0x20 || c == 0x7f) throw InputError("begin_run: scenario must be a name without control characters (a newline, a tab)");
            }
            if (scenario.empty()) throw InputError("begin_run: scenario must not be empty");
            static const std::set<std::string> kAttacks{"none", "benign", "random", "anti-correlated", "human-like"};
            if (!kAttacks.count(attack)) {
              throw InputError("begin_run: unknown attack '" + attack + "'; one of none, benign, random, anti-correlated, human-like");
            }
            if (!py::isinstance<py::int_>(seed_obj) || py::isinstance<py::bool_>(seed_obj)) {
              throw InputError("begin_run: seed must be an integer in 0..2^64-1");
            }
            const py::int_ seed_int = seed_obj;
            if (seed_int < py::int_(0) || seed_int > py::int_(std::numeric_limits<std::uint64_t>::max())) {
              throw InputError("begin_run: seed must be an integer in 0..2^64-1, got " + std::string(py::str(seed_obj)));
            }
            const auto seed = seed_int.cast<std::uint64_t>();
            RunInfo info;
            info.command = command;
            info.scenario = scenario;
            info.config_ini = config_ini;
            info.seed = seed;
            info.git_commit = "";
            info.sumo_version = sumo_version;
            info.attack = attack;
            info.algorithm = algorithm;
            return s.begin_run(info);
          },
          py::arg("scenario"), py::arg("config_ini"), py::arg("seed"), py::arg("attack") = "none",
          py::arg("command") = "python", py::arg("algorithm") = "", py::arg("sumo_version") = "")
      .def("flush", &RunStore::flush)
      .def(
          "end_run", [](RunStore& s, const std::string& status, const std::string& message) { s.end_run(parse_status(status), message); },
          py::arg("status") = "completed", py::arg("message") = "")
      .def_property_readonly("run_id", &RunStore::run_id)
      .def_property_readonly("pending_rows", &RunStore::pending_rows)
      .def(
          "find_run",
          [](RunStore& s, std::int64_t run_id) -> py::object {
            const auto r = s.find_run(run_id);
            if (!r) return py::none();
            py::dict d;
            d["command"] = r->command;
            d["scenario"] = r->scenario;
            d["config_ini"] = r->config_ini;
            d["attack"] = r->attack;
            d["algorithm"] = r->algorithm;
            d["status"] = r->status;
            d["seed"] = r->seed;
            return d;
          },
          py::arg("run_id"))
      .def(
          "trajectory",
          [](RunStore& s, std::int64_t run_id, int env_episode) {
            const auto rows = s.trajectory(run_id, env_episode);
            const auto n = static_cast<py::ssize_t>(rows.size());
            py::array_t<std::int32_t> step(n);
            py::array_t<std::int64_t> agent(n);
            py::array_t<double> pose({n, py::ssize_t{4}}), action({n, py::ssize_t{2}});
            py::array_t<bool> target(n), attacked(n);
            py::array_t<std::int32_t> nb(n);
            auto st = step.mutable_unchecked<1>();
            auto ag = agent.mutable_unchecked<1>();
            auto po = pose.mutable_unchecked<2>();
            auto ac = action.mutable_unchecked<2>();
            auto ta = target.mutable_unchecked<1>();
            auto at = attacked.mutable_unchecked<1>();
            auto nc = nb.mutable_unchecked<1>();
            for (py::ssize_t i = 0; i < n; ++i) {
              const TrajectoryRecord& r = rows[static_cast<std::size_t>(i)];
              st(i) = r.step;
              ag(i) = r.agent_id;
              po(i, 0) = r.x_m;
              po(i, 1) = r.y_m;
              po(i, 2) = r.heading_rad;
              po(i, 3) = r.speed_mps;
              ac(i, 0) = r.action.steering;
              ac(i, 1) = r.action.acceleration;
              ta(i) = r.is_target;
              at(i) = r.attacked;
              nc(i) = r.neighbour_count;
            }
            py::dict d;
            d["step"] = step;
            d["agent_id"] = agent;
            d["pose"] = pose;  // x_m, y_m, heading_rad, speed_mps
            d["action"] = action;
            d["is_target"] = target;
            d["attacked"] = attacked;
            d["neighbour_count"] = nb;
            return d;
          },
          py::arg("run_id"), py::arg("env_episode"),
          "One env episode's trajectories rows (by step, then agent) as numpy arrays.");

  py::class_<Env>(m, "Env",
                  "The batched environment: numpy views of the C++ step buffers. One per process (libsumo holds one "
                  "simulation per process).")
      .def(py::init([](const std::string& scenario, const py::kwargs& kwargs) { return std::make_unique<Env>(scenario, kwargs); }),
           py::arg("scenario"),
           "Env(scenario, **settings): keywords agents, horizon, max_agent_steps, hard_stop, wreck_steps, "
           "neighbour_radius, background_vph, seed, max_brake, brake_knee, coast_decel, friction_mu (the CLI's flags; "
           "starling._core.settings() lists each with its default and range), attack, attack_options, sumo_options")
      .def_property_readonly("capacity", &Env::capacity, "batch rows (agents + spawn lanes)")
      .def_property_readonly("obs_dim", &Env::obs_dim)
      .def_property_readonly("agents", &Env::agents, "agents at reset (the population kept until the horizon)")
      .def_property_readonly("max_spawns", &Env::max_spawns, "the most cars an env episode can spawn")
      .def_property_readonly("scenario", &Env::scenario_name)
      .def_property_readonly("sumo_version", &Env::sumo_version)
      .def_property_readonly("attack", &Env::attack)
      .def_property_readonly("episode", &Env::episode)
      .def_property_readonly("step_count", &Env::step_count)
      .def_property_readonly("episode_done", &Env::episode_done)
      .def("close", &Env::close, "ends the simulation so another Env can open in this process")
      .def_property_readonly("closed", &Env::closed)
      .def("reset", &Env::reset, py::arg("episode"), "starts env episode `episode`, seeded with seed + episode")
      .def("step", &Env::step, "executes `actions` (alive rows) and advances one env step")
      .def("native_steps", &Env::native_steps, py::arg("n"), py::arg("steering") = 0.0, py::arg("acceleration") = 0.0,
           "benchmark baseline: n env steps of one constant action in a C++ loop; returns each step's seconds")
      .def_property_readonly("obs", [](py::object self) { return self.cast<Env&>().obs(self); })
      .def_property_readonly("actions", [](py::object self) { return self.cast<Env&>().actions(self); },
                             "[capacity, 2] float64 (steering, acceleration), written in place by the caller")
      .def_property_readonly("executed", [](py::object self) { return self.cast<Env&>().executed(self); },
                             "[capacity, 2] what the simulator executed in the last step (the attacker's for attacked rows)")
      .def_property_readonly("agent_id", [](py::object self) { auto& e = self.cast<Env&>(); return e.column(e.batch().agent_id, self); })
      .def_property_readonly("alive", [](py::object self) { auto& e = self.cast<Env&>(); return e.column(e.batch().alive, self); })
      .def_property_readonly("spawned", [](py::object self) { auto& e = self.cast<Env&>(); return e.column(e.batch().spawned, self); })
      .def_property_readonly("reward", [](py::object self) { auto& e = self.cast<Env&>(); return e.column(e.batch().reward, self); })
      .def_property_readonly("terminated", [](py::object self) { auto& e = self.cast<Env&>(); return e.column(e.batch().terminated, self); })
      .def_property_readonly("truncated", [](py::object self) { auto& e = self.cast<Env&>(); return e.column(e.batch().truncated, self); })
      .def_property_readonly("outcome", [](py::object self) { auto& e = self.cast<Env&>(); return e.column(e.batch().outcome, self); })
      .def("finished", &Env::finished, "agent-episodes that ended in the last step (dicts of agent_episodes columns)")
      .def("attack_log", &Env::attack_log, "triggered attack steps of the last step")
      .def("is_target", &Env::is_target, py::arg("agent_id"))
      .def("record_into", &Env::record_into, py::arg("store"), py::arg("trajectories") = false,
           "record agent-episodes, attack steps (and trajectories) into a RunStore with an open run; None stops");
}
