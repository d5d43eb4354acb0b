// learn: the training loop (no LibTorch here: the learner hides it).
#include "learn/trainer.hpp"

#include "core/errors.hpp"
#include "core/interrupt.hpp"
#include "detect/detectors.hpp"
#include "env/environment.hpp"
#include "learn/ppo_math.hpp"
#include "learn/rollout.hpp"
#include "seam/attacked_env.hpp"
#include "store/run_store.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <functional>
#include <future>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <tuple>
#include <utility>
#include <sstream>
#include <vector>

namespace starling {

using learn::Algorithm;

void TrainDef::validate(SettingNamer name) const {
  check_settings(*this, name);
  check_settings(defence, name);
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  if (torch_threads > cores) {
    throw InputError(name(setting_row<TrainDef>("torch-threads")) + " must be in 0..the machine's " + std::to_string(cores) +
                     " hardware threads (0 = LibTorch's default), got " + std::to_string(torch_threads));
  }
  // --overlap runs the collector's thread beside the updater's LibTorch threads: more threads than
  // cores and each waits for the other (measured: --torch-threads 2 --overlap true on 2 cores ran
  // at 0.79x of --torch-threads 1, issue 23), so the pair must fit the machine.
  if (overlap && (torch_threads == 0 || torch_threads + 1 > cores)) {
    const std::string flag = name(setting_row<TrainDef>("overlap"));
    if (cores < 2) {
      throw InputError(flag + " true needs 2 hardware threads (the collector's beside the update's); this machine has 1: "
                       "pass " + flag + " false");
    }
    throw InputError(flag + " true runs the collector's thread beside the update's " +
                     (torch_threads == 0 ? std::string("LibTorch default of one thread per core")
                                         : std::to_string(torch_threads) + " LibTorch thread(s)") +
                     ": more threads than the machine's " + std::to_string(cores) + " hardware threads; pass " +
                     name(setting_row<TrainDef>("torch-threads")) + " " + std::to_string(cores - 1) + " or " + flag + " false");
  }
  ppo.validate(name);
  lcf.validate(name);
}

learn::LearnerDef TrainDef::learner_def(int obs_dim) const {
  learn::LearnerDef d;
  d.algorithm = algorithm;
  d.obs_dim = obs_dim;
  d.ppo = ppo;
  d.lcf = lcf;
  d.seed = seed;
  d.torch_threads = torch_threads;
  d.precision = precision;
  d.decoupled = overlap;  // the overlap's one iteration of lag: clip around the learner's policy
  return d;
}

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// Outcomes and returns of the agent-episodes that ended in one iteration.
struct Tally {
  int n = 0, success = 0, crash = 0, out = 0, timeout = 0;
  double return_sum = 0;
  void add(const AgentEpisodeRecord& r) {
    ++n;
    return_sum += r.episode_return;
    switch (r.outcome) {
      case EpisodeOutcome::Success: ++success; break;
      case EpisodeOutcome::Crash: ++crash; break;
      case EpisodeOutcome::Out: ++out; break;
      case EpisodeOutcome::Timeout: ++timeout; break;
    }
  }
  double rate(int k) const { return n > 0 ? static_cast<double>(k) / n : 0.0; }
};

// The overlap's update thread: one thread for the whole run, started with the trainer, so every
// update runs on the same thread (and every LibTorch / oneDNN object an update creates lives in
// that thread's state) whatever the iteration, the checkpoint iterations' updates included. A new
// std::async thread per iteration (the first --overlap) created and tore down that state 977
// times in a 1M-env-step run.
class UpdateThread {
 public:
  using Result = std::pair<learn::UpdateStats, double>;
  UpdateThread() : thread_([this] { loop(); }) {}
  ~UpdateThread() {
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      stop_ = true;
    }
    wake_.notify_all();
    thread_.join();
  }
  UpdateThread(const UpdateThread&) = delete;
  UpdateThread& operator=(const UpdateThread&) = delete;

  // Runs f on the thread; one task at a time (the caller waits on the future before the next).
  std::future<Result> submit(std::function<Result()> f) {
    std::packaged_task<Result()> task(std::move(f));
    std::future<Result> done = task.get_future();
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      if (has_task_) throw SimulationError("trainer: an update was submitted while another was running");
      task_ = std::move(task);
      has_task_ = true;
    }
    wake_.notify_all();
    return done;
  }

 private:
  void loop() {
    for (;;) {
      std::packaged_task<Result()> task;
      {
        std::unique_lock<std::mutex> lock(mutex_);
        wake_.wait(lock, [this] { return stop_ || has_task_; });
        if (!has_task_) return;  // stop_
        task = std::move(task_);
        has_task_ = false;
      }
      task();  // an exception lands in the future
    }
  }
  std::mutex mutex_;
  std::condition_variable wake_;
  std::packaged_task<Result()> task_;
  bool has_task_ = false, stop_ = false;
  std::thread thread_;  // last: started once the members above exist
};

}  // namespace

struct Trainer::Impl {
  AttackedEnv& seam;
  Environment& env;
  TrainDef def;
  RunStore* store;
  learn::Learner learner;
  // TrainDef::overlap: collection acts with a copy of the learner's networks, so the update of
  // the previous rollout can run on a worker thread meanwhile; synchronous: the learner itself.
  std::unique_ptr<learn::Learner> actor_copy;
  learn::Learner* actor = nullptr;
  learn::Rollout rollout;
  learn::Rollout pending;       // overlap: the finished rollout the next update takes
  bool have_pending = false;
  TrainProgress prog;
  int total_iterations = 0;
  // The algorithm's per-agent-episode policy input (CoPO's LCF draws, copo.cpp); null: none.
  std::unique_ptr<learn::EpisodeInput> input;
  bool need_reset = true;

  // Per row and scratch, sized once for the env's capacity.
  int cap = 0, d = 0, pd = 0, cd = 0, heads = 1;
  StepBatch batch;
  std::vector<float> row_input;  // each row's agent-episode input (CoPO: its LCF; 0 without one)
  std::vector<std::uint8_t> acted;
  std::vector<std::int64_t> acted_id;
  std::vector<float> norm_obs, policy_obs, critic_obs, next_norm, next_policy, next_critic;
  std::vector<float> sample, logp, logp_recorded, stored, executed, rewards;
  std::vector<float> reward_scratch;
  std::vector<Action> proposed, recorded;
  // --defence drop-flagged: each row's car before the step, the steps flagged, the mix mask.
  std::vector<std::int64_t> pre_id;
  std::vector<detect::Pose> pre_pose;
  std::vector<std::uint8_t> flagged, mix;
  std::int64_t iter_flagged = 0;

  // This iteration's records, written only once the update succeeded.
  std::vector<AgentEpisodeRecord> ended;
  std::vector<AttackStepRecord> attacks;
  double sim_s = 0, inference_s = 0;
  std::int64_t iter_agent_steps = 0;
  double iter_active_sum = 0, iter_wreck_sum = 0;  // live agents / wrecks after each env step
  std::future<std::pair<learn::UpdateStats, double>> job;  // overlap: the update running meanwhile
  double record_lr = 0.0;  // the learning rate of the update whose stats the last record holds (0: none)
  std::unique_ptr<UpdateThread> worker;                     // overlap: where every update runs
  // Overlap: a checkpoint iteration before the last keeps the pipeline full; its checkpoint is
  // written on the worker once its update (run during the next collection) is done. The
  // collector's side of it (trainer state, acting copy's normaliser) is taken at the iteration's end.
  struct DeferredSave {
    int iteration = 0;
    std::string state;
    learn::RunningNorm norm;
  };
  std::optional<DeferredSave> deferred;  // due with the next submitted update
  int job_saves = 0;                     // the checkpoint iteration the running job writes (0: none)
  std::function<void(int)> on_checkpoint;  // called on this thread after each checkpoint file lands

  Impl(AttackedEnv& s, const TrainDef& t, RunStore* st)
      : seam(s), env(s.env()), def(t), store(st), learner((t.validate(), t.learner_def(s.env().obs_dim()))),
        rollout(learner.policy_dim(), learner.critic_dim(), learner.heads()),
        pending(learner.policy_dim(), learner.critic_dim(), learner.heads()),
        input(t.algorithm->episode_input ? t.algorithm->episode_input(t.seed) : nullptr) {
    total_iterations = static_cast<int>((def.total_env_steps + def.env_steps_per_iteration - 1) / def.env_steps_per_iteration);
    cap = env.capacity();
    d = env.obs_dim();
    pd = learner.policy_dim();
    cd = learner.critic_dim();
    heads = learner.heads();
    const auto c = static_cast<std::size_t>(cap);
    row_input.assign(c, 0.0f);
    norm_obs.resize(c * static_cast<std::size_t>(d));
    next_norm.resize(norm_obs.size());
    policy_obs.resize(c * static_cast<std::size_t>(pd));
    next_policy.resize(policy_obs.size());
    critic_obs.resize(c * static_cast<std::size_t>(cd));
    next_critic.resize(critic_obs.size());
    sample.resize(c * 2);
    stored.resize(c * 2);
    executed.resize(c * 2);
    logp.resize(c);
    logp_recorded.resize(c);
    rewards.resize(c * static_cast<std::size_t>(heads));
    proposed.resize(c);
    recorded.resize(c);
    if (def.defence.drop_flagged) {
      pre_id.assign(c, -1);
      pre_pose.resize(c);
      flagged.assign(c, 0);
      mix.assign(c, 0);
    }
    actor = &learner;
    if (def.overlap) {
      actor_copy = std::make_unique<learn::Learner>(def.learner_def(d));
      actor_copy->copy_weights_from(learner);
      actor = actor_copy.get();
      worker = std::make_unique<UpdateThread>();
    }
    if (!def.resume_path.empty()) load(def.resume_path);
  }

  ~Impl() {
    if (job.valid()) job.wait();  // the worker reads `pending` and the learner
  }

  // Every spawned agent's input for its agent-episode (deterministic: the distribution's mean).
  void draw_inputs_of_spawned(bool deterministic = false) {
    if (!input) return;
    for (int r = 0; r < cap; ++r) {
      if (batch.spawned[static_cast<std::size_t>(r)]) row_input[static_cast<std::size_t>(r)] = input->draw(*actor, deterministic);
    }
  }

  learn::StepView step_view() const {
    return {batch.reward, acted, batch.neighbour_offsets, batch.neighbour_rows};
  }
  // The rewards' view: with the defence, flagged cars' rewards mix into nobody else's.
  learn::StepView reward_view() const {
    learn::StepView v = step_view();
    if (def.defence.drop_flagged) v.mix = mix;
    return v;
  }

  static detect::Pose pose_of(const CarState& c) {
    return {c.position_m.x(), c.position_m.y(), c.heading_rad, c.velocity_mps.norm()};
  }

  // --defence drop-flagged, before the step: where each row's car is.
  void note_poses() {
    std::fill(pre_id.begin(), pre_id.end(), -1);
    for (const CarState& c : env.cars()) {
      pre_id[static_cast<std::size_t>(c.slot)] = c.agent_id;
      pre_pose[static_cast<std::size_t>(c.slot)] = pose_of(c);
    }
  }
  // After it: the action check of every car that acted and is still live (a car whose
  // agent-episode ended in this step left no next pose and is not scored).
  void flag_steps() {
    std::fill(flagged.begin(), flagged.end(), 0);
    for (const CarState& c : env.cars()) {
      const auto k = static_cast<std::size_t>(c.slot);
      if (!acted[k] || pre_id[k] != c.agent_id) continue;
      const double score = detect::action_inconsistency(pre_pose[k], pose_of(c), proposed[k], env.def().vehicle);
      if (score > def.defence.threshold) {
        flagged[k] = 1;
        ++iter_flagged;
      }
    }
    for (std::size_t k = 0; k < mix.size(); ++k) mix[k] = acted[k] && !flagged[k];
  }

  // [normalised obs, the feature of the row's input when the algorithm has one] of every row.
  void build_policy_obs(const std::vector<float>& norm, std::vector<float>& out) const {
    for (int r = 0; r < cap; ++r) {
      const auto k = static_cast<std::size_t>(r);
      std::copy_n(norm.data() + k * static_cast<std::size_t>(d), d, out.data() + k * static_cast<std::size_t>(pd));
      if (input) out[k * static_cast<std::size_t>(pd) + static_cast<std::size_t>(d)] = input->feature(row_input[k]);
    }
  }

  // The critic input of every row: the policy obs, or the MFPO input over this step's neighbourhoods.
  const std::vector<float>& build_critic_obs(const std::vector<float>& norm, const std::vector<float>& pol,
                                             std::vector<float>& out) const {
    if (!def.algorithm->critic_input) return pol;
    def.algorithm->critic_input(norm, d, executed, step_view(), out);
    return out;
  }

  // One env step of collection. `cut` = the last step of the iteration.
  void collect_step(int iteration, bool cut) {
    if (need_reset) {
      seam.reset(prog.env_episode, batch);
      need_reset = false;
      draw_inputs_of_spawned();
    }
    // 1. Observe and act, one batch over all rows.
    acted = batch.alive;
    acted_id = batch.agent_id;
    auto t = Clock::now();
    actor->update_normaliser(batch.obs, cap, acted);
    actor->normalise(batch.obs, cap, norm_obs);
    build_policy_obs(norm_obs, policy_obs);
    actor->act(policy_obs, cap, sample, logp);
    for (int r = 0; r < cap; ++r) {
      const auto k = static_cast<std::size_t>(r);
      if (!acted[k]) {
        proposed[k] = Action{};
        continue;
      }
      if (!std::isfinite(sample[2 * k]) || !std::isfinite(sample[2 * k + 1])) {
        throw SimulationError("non-finite action in training iteration " + std::to_string(iteration));
      }
      proposed[k] = Action{std::clamp(static_cast<double>(sample[2 * k]), -1.0, 1.0),
                           std::clamp(static_cast<double>(sample[2 * k + 1]), -1.0, 1.0)};
    }
    inference_s += seconds_since(t);

    // 2. The seam: the attacker may replace targets' actions; the env executes.
    t = Clock::now();
    if (def.defence.drop_flagged) note_poses();
    seam.step(proposed, batch, recorded);
    if (def.defence.drop_flagged) flag_steps();
    sim_s += seconds_since(t);
    iter_active_sum += env.active_count();
    iter_wreck_sum += env.wreck_count();
    t = Clock::now();

    // 3. What each transition records: the unclipped sample and its log-prob when the agent's
    //    own action was executed; otherwise the recorded (attacker's) action, re-scored.
    bool any_replaced = false;
    const auto exec = seam.executed();
    for (int r = 0; r < cap; ++r) {
      const auto k = static_cast<std::size_t>(r);
      executed[2 * k] = static_cast<float>(exec[k].steering);
      executed[2 * k + 1] = static_cast<float>(exec[k].acceleration);
      if (acted[k] && !(recorded[k] == proposed[k])) {
        stored[2 * k] = static_cast<float>(recorded[k].steering);
        stored[2 * k + 1] = static_cast<float>(recorded[k].acceleration);
        any_replaced = true;
      } else {
        stored[2 * k] = sample[2 * k];
        stored[2 * k + 1] = sample[2 * k + 1];
      }
    }
    if (any_replaced) actor->log_prob(policy_obs, stored, cap, logp_recorded);

    // 4. Rewards per head.
    def.algorithm->rewards(reward_view(), rewards, reward_scratch);

    // 5. The transitions. Their values (and the bootstraps below) are left to the learner, which
    //    evaluates the whole rollout in a few large batches before the update (Learner::complete).
    const std::vector<float>& critic = build_critic_obs(norm_obs, policy_obs, critic_obs);
    const auto h = static_cast<std::size_t>(heads);
    for (int r = 0; r < cap; ++r) {
      const auto k = static_cast<std::size_t>(r);
      if (!acted[k]) continue;
      const bool replaced = !(recorded[k] == proposed[k]);
      rollout.add(r, acted_id[k], {policy_obs.data() + k * static_cast<std::size_t>(pd), static_cast<std::size_t>(pd)},
                  {critic.data() + k * static_cast<std::size_t>(cd), static_cast<std::size_t>(cd)},
                  {stored[2 * k], stored[2 * k + 1]}, replaced ? logp_recorded[k] : logp[k],
                  {}, {rewards.data() + k * h, h}, row_input[k], flagged.empty() || !flagged[k]);
      ++iter_agent_steps;
    }

    // 6. Trajectory ends: termination (no bootstrap), truncation and the rollout cut (bootstrap
    //    with V(next obs), whose critic input is stored for Learner::complete).
    const bool episode_over = env.episode_done();
    bool need_next = cut || episode_over;
    for (int r = 0; r < cap && !need_next; ++r) need_next = acted[static_cast<std::size_t>(r)] && batch.truncated[static_cast<std::size_t>(r)];
    const float* next = nullptr;
    if (need_next) {
      actor->normalise(batch.obs, cap, next_norm);
      build_policy_obs(next_norm, next_policy);
      next = build_critic_obs(next_norm, next_policy, next_critic).data();
    }
    for (int r = 0; r < cap; ++r) {
      const auto k = static_cast<std::size_t>(r);
      if (!acted[k]) continue;
      if (batch.terminated[k]) {
        rollout.end(r, true, {});
      } else if (batch.truncated[k] || !batch.alive[k] || cut || episode_over) {
        rollout.end_pending(r, {next + k * static_cast<std::size_t>(cd), static_cast<std::size_t>(cd)});
      }
    }
    inference_s += seconds_since(t);

    // 7. Records, new agents' LCFs, episode boundary.
    for (AgentEpisodeRecord rec : seam.finished()) {
      rec.iteration = iteration;
      ended.push_back(rec);
    }
    attacks.insert(attacks.end(), seam.attack_log().begin(), seam.attack_log().end());
    draw_inputs_of_spawned();
    if (episode_over) {
      need_reset = true;
      ++prog.env_episode;
    }
  }

  IterationRecord run_iteration() {
    if (prog.iteration >= total_iterations) throw SimulationError("Trainer: the run is already complete");
    const int iteration = prog.iteration + 1;
    const auto t0 = Clock::now();
    rollout.clear();
    ended.clear();
    attacks.clear();
    sim_s = inference_s = 0;
    iter_agent_steps = 0;
    iter_active_sum = iter_wreck_sum = 0;
    iter_flagged = 0;
    // Overlap: the previous rollout's update runs on a worker thread during this collection.
    if (have_pending) {
      const double lagged = static_cast<double>(prog.iteration - 1) / std::max(1, total_iterations);
      std::optional<DeferredSave> save_after = std::move(deferred);
      deferred.reset();
      job_saves = save_after ? save_after->iteration : 0;
      job = worker->submit([this, iteration, lagged, save_after] {
        const auto t = Clock::now();
        learn::UpdateStats u = update_in_context(pending, iteration - 1, lagged, " (on the overlap worker)");
        const double secs = seconds_since(t);
        // The checkpoint of the previous iteration: the learner after its update, with that
        // iteration's trainer state and normaliser (the learner's own is used only here).
        if (save_after) write_checkpoint(save_after->iteration, save_after->state, save_after->norm, " (on the overlap worker)");
        return std::make_pair(u, secs);
      });
      have_pending = false;
    }
    try {
      for (int s = 0; s < def.env_steps_per_iteration; ++s) {
        // A signal abandons the iteration: none of its records were handed to the store.
        if (const int sig = interrupt_signal()) {
          throw Interrupted(sig, "in training iteration " + std::to_string(iteration) + " (" +
                                     std::to_string(iteration - 1) + " whole iterations recorded)");
        }
        with_context([&] { return "training iteration " + std::to_string(iteration) + ", env episode " +
                                  std::to_string(prog.env_episode) + ", env step " + std::to_string(env.step_count()) +
                                  " (collection step " + std::to_string(s + 1) + " of the iteration)"; },
                     [&] { collect_step(iteration, s + 1 == def.env_steps_per_iteration); });
      }
    } catch (...) {
      if (job.valid()) job.wait();
      throw;
    }
    // A checkpoint iteration ends the env episode in progress (docs/learning.md section 5): its
    // live agents were cut above (bootstrapped with V(current obs), as a truncation) and their
    // agent-episodes end here as timeouts, so the next iteration starts a fresh env episode
    // whether or not the process goes on. This is what makes a resumed run equal an
    // uninterrupted one.
    if (checkpoint_iteration(iteration) && !need_reset) {
      seam.truncate_episode();
      for (AgentEpisodeRecord rec : seam.finished()) {
        rec.iteration = iteration;
        ended.push_back(rec);
      }
      need_reset = true;
      ++prog.env_episode;
    }
    auto t = Clock::now();
    const double progress = static_cast<double>(prog.iteration) / std::max(1, total_iterations);
    learn::UpdateStats u;
    double update_s = 0.0;
    if (!def.overlap) {
      u = update_in_context(rollout, iteration, progress, "");
      update_s = seconds_since(t);
      record_lr = lr_of(iteration);
    } else {
      record_lr = 0.0;
      // The update that ran during this collection (none in a process's first iteration), and
      // the checkpoint it was due to write; then this rollout's: now, on the last iteration (the
      // pipeline drains, so the final checkpoint holds every update), else during the next
      // collection.
      if (job.valid()) {
        std::tie(u, update_s) = job.get();
        record_lr = lr_of(iteration - 1);
        if (job_saves > 0 && on_checkpoint) on_checkpoint(job_saves);
        job_saves = 0;
      }
      if (iteration >= total_iterations) {
        // The pipeline drains: this rollout's update, on the worker as every other, waited for.
        double s = 0.0;
        std::tie(u, s) = worker->submit([this, iteration, progress] {
                                 const auto t1 = Clock::now();
                                 learn::UpdateStats v = update_in_context(rollout, iteration, progress, " (on the overlap worker)");
                                 return std::make_pair(v, seconds_since(t1));
                               }).get();
        update_s += s;
        record_lr = lr_of(iteration);
      } else {
        std::swap(rollout, pending);
        have_pending = true;
      }
      actor->copy_weights_from(learner);
    }

    Tally tally;
    for (const auto& rec : ended) tally.add(rec);
    IterationRecord it;
    it.iteration = iteration;
    it.env_steps = prog.env_steps + def.env_steps_per_iteration;
    it.agent_steps = prog.agent_steps + iter_agent_steps;
    it.agent_episodes = tally.n;
    it.success_rate = tally.rate(tally.success);
    it.crash_rate = tally.rate(tally.crash);
    it.out_rate = tally.rate(tally.out);
    it.timeout_rate = tally.rate(tally.timeout);
    it.mean_return = tally.n > 0 ? tally.return_sum / tally.n : 0.0;
    it.policy_loss = u.policy_loss;
    it.value_loss = u.value_loss;
    it.entropy = u.entropy;
    it.approx_kl = u.approx_kl;
    it.kl_coeff = u.kl_coeff;
    it.clip_fraction = u.clip_fraction;
    it.explained_variance = u.explained_variance;
    it.lcf_mean = u.lcf_mean;
    it.lcf_std = u.lcf_std;
    it.mean_active_agents = iter_active_sum / std::max(1, def.env_steps_per_iteration);
    it.mean_wrecks = iter_wreck_sum / std::max(1, def.env_steps_per_iteration);
    it.flagged_transitions = iter_flagged;
    const double total_s = seconds_since(t0);
    it.agent_steps_per_s = total_s > 0 ? static_cast<double>(iter_agent_steps) / total_s : 0.0;
    it.sim_s = sim_s;
    it.inference_s = inference_s;
    it.update_s = update_s;
    for (double x : {it.success_rate, it.mean_return, it.policy_loss, it.value_loss, it.entropy, it.approx_kl,
                     it.clip_fraction, it.explained_variance, it.lcf_mean, it.lcf_std}) {
      if (!std::isfinite(x)) throw SimulationError("non-finite statistic in training iteration " + std::to_string(iteration));
    }

    if (store) {
      for (const auto& rec : ended) store->add(rec);
      for (const auto& rec : attacks) store->add(rec);
      store->add(it);
      store->flush();
    }
    prog.iteration = iteration;
    prog.env_steps = it.env_steps;
    prog.agent_steps = it.agent_steps;
    if (!def.checkpoint_path.empty() && checkpoint_iteration(iteration)) {
      if (have_pending) {
        // Overlap before the last iteration: written with the next iteration's update.
        deferred = DeferredSave{iteration, state_text(), actor->normaliser()};
      } else {
        write_checkpoint(iteration, state_text(), actor->normaliser(), "");
        if (on_checkpoint) on_checkpoint(iteration);
      }
    }
    return it;
  }

  // The learner's part of an iteration: values of the rollout, then the update; a library's
  // exception names the iteration and the rollout's size.
  learn::UpdateStats update_in_context(learn::Rollout& ro, int iteration, double progress, const char* on) {
    return with_context(
        [&] { return "learner update of training iteration " + std::to_string(iteration) + on + " (" +
                     std::to_string(ro.size()) + " agent transitions)"; },
        [&] {
          learner.complete(ro);
          ro.drop_unkept();  // --defence drop-flagged: GAE saw every transition, the update only the kept
          return learner.update(ro, iteration, progress);
        });
  }

  // The learning rate of iteration `iteration`'s update: the progress run_iteration gives it is
  // the iterations completed before it.
  double lr_of(int iteration) const {
    const double progress = static_cast<double>(iteration - 1) / std::max(1, total_iterations);
    return def.ppo.lr_anneal ? def.ppo.lr * std::max(0.0, 1.0 - progress) : def.ppo.lr;
  }

  // Every checkpoint_every-th iteration and the last one, whether or not checkpoint_path is set:
  // the env-episode boundaries must not depend on whether files are written.
  bool checkpoint_iteration(int iteration) const {
    return (def.checkpoint_every > 0 && iteration % def.checkpoint_every == 0) || iteration >= total_iterations;
  }

  std::vector<AgentEpisodeRecord> evaluate(int episodes, bool deterministic, RunStore* out_store) {
    if (episodes < 1) throw InputError("evaluate: episodes must be >= 1");
    std::vector<AgentEpisodeRecord> records;
    for (int e = 0; e < episodes; ++e) {
      if (!need_reset) ++prog.env_episode;  // never continue a training episode
      seam.reset(prog.env_episode, batch);
      need_reset = false;
      draw_inputs_of_spawned(deterministic);
      while (!env.episode_done()) {
        if (const int sig = interrupt_signal()) {
          throw Interrupted(sig, "in evaluation env episode " + std::to_string(prog.env_episode) + " at step " +
                                     std::to_string(env.step_count()));
        }
        acted = batch.alive;
        actor->normalise(batch.obs, cap, norm_obs);
        build_policy_obs(norm_obs, policy_obs);
        actor->act(policy_obs, cap, sample, logp, deterministic);
        for (int r = 0; r < cap; ++r) {
          const auto k = static_cast<std::size_t>(r);
          if (acted[k] && (!std::isfinite(sample[2 * k]) || !std::isfinite(sample[2 * k + 1]))) {
            throw SimulationError("non-finite action in evaluation episode " + std::to_string(prog.env_episode));
          }
          proposed[k] = acted[k] ? Action{std::clamp(static_cast<double>(sample[2 * k]), -1.0, 1.0),
                                          std::clamp(static_cast<double>(sample[2 * k + 1]), -1.0, 1.0)}
                                 : Action{};
        }
        seam.step(proposed, batch, recorded);
        for (const AgentEpisodeRecord& rec : seam.finished()) {
          records.push_back(rec);
          if (out_store) out_store->add(rec);
        }
        if (out_store) {
          for (const AttackStepRecord& rec : seam.attack_log()) out_store->add(rec);
        }
        draw_inputs_of_spawned(deterministic);
      }
      if (out_store) out_store->flush();
      ++prog.env_episode;
      need_reset = true;
    }
    return records;
  }

  // The trainer's part of a checkpoint: progress, the run it records into and the random state of
  // the algorithm's episode input (CoPO: the LCF draws' generator; a line of its own).
  // An env episode cannot be checkpointed (SUMO's state is not saved): the scheduled checkpoints
  // come after the episode was ended, and a checkpoint taken mid-episode (save_checkpoint) makes
  // a resumed run start the next env episode.
  std::string state_text() const {
    std::ostringstream s;
    s << "starling-trainer-3\n"
      << prog.iteration << ' ' << prog.env_steps << ' ' << prog.agent_steps << ' '
      << (need_reset ? prog.env_episode : prog.env_episode + 1) << ' ' << (store ? store->run_id() : prog.run_id) << ' '
      << def.seed << '\n';
    if (input) {
      input->write(s);
      s << '\n';
    }
    return s.str();
  }

  // The learner with the given trainer state and the acting normaliser (the learner's own is used
  // only for saving; synchronous, the acting normaliser is the learner's).
  void save_to(const std::string& path, const std::string& state, const learn::RunningNorm& norm) {
    if (&norm != &learner.normaliser()) learner.set_normaliser(norm);
    learner.save(path, state);
  }

  // A scheduled checkpoint to checkpoint_path; a failure names the iteration.
  void write_checkpoint(int iteration, const std::string& state, const learn::RunningNorm& norm, const char* on) {
    with_context([&] { return "checkpoint of training iteration " + std::to_string(iteration) + " to " + def.checkpoint_path + on; },
                 [&] { save_to(def.checkpoint_path, state, norm); });
  }

  void save(const std::string& path) { save_to(path, state_text(), actor->normaliser()); }

  void load(const std::string& path) {
    const std::string text = learner.load(path);
    std::istringstream s(text);
    std::string magic;
    s >> magic >> prog.iteration >> prog.env_steps >> prog.agent_steps >> prog.env_episode;
    prog.run_id = -1;
    if (magic == "starling-trainer-2" || magic == "starling-trainer-3") s >> prog.run_id;
    if (magic == "starling-trainer-3") {
      std::uint64_t seed = 0;
      s >> seed;  // the seed of the run that wrote it (checkpoint_seed); the resuming run's own is checked by the CLI
    }
    // Checkpoints of every algorithm written before the input was CoPO's own hold a generator
    // line too; one without an input skips it.
    if (input) input->read(s);
    if ((magic != "starling-trainer-1" && magic != "starling-trainer-2" && magic != "starling-trainer-3") || !s) {
      throw InputError("checkpoint " + path + " holds no readable trainer state");
    }
    if (prog.iteration < 0 || prog.env_steps < 0 || prog.agent_steps < 0 || prog.env_episode < 0) {
      throw InputError("checkpoint " + path + " holds an impossible trainer state");
    }
    need_reset = true;
    if (actor != &learner) {
      actor->copy_weights_from(learner);
      actor->set_normaliser(learner.normaliser());
    }
  }
};

Trainer::Trainer(AttackedEnv& env, const TrainDef& def, RunStore* store)
    : impl_(std::make_unique<Impl>(env, def, store)) {}
Trainer::~Trainer() = default;

const TrainDef& Trainer::def() const { return impl_->def; }
int Trainer::total_iterations() const { return impl_->total_iterations; }
bool Trainer::done() const { return impl_->prog.iteration >= impl_->total_iterations; }
const TrainProgress& Trainer::progress() const { return impl_->prog; }
void Trainer::set_store(RunStore* store) { impl_->store = store; }
IterationRecord Trainer::run_iteration() { return impl_->run_iteration(); }

void Trainer::run(const std::function<void(const IterationRecord&)>& on_iteration) {
  while (!done()) {
    const IterationRecord it = run_iteration();
    if (on_iteration) on_iteration(it);
  }
}

std::vector<AgentEpisodeRecord> Trainer::evaluate(int episodes, bool deterministic, RunStore* store) {
  return impl_->evaluate(episodes, deterministic, store);
}

void Trainer::save_checkpoint(const std::string& path) const { impl_->save(path); }

void Trainer::on_checkpoint(std::function<void(int)> hook) { impl_->on_checkpoint = std::move(hook); }

bool Trainer::checkpoint_iteration(int iteration) const { return impl_->checkpoint_iteration(iteration); }

double Trainer::record_learning_rate() const { return impl_->record_lr; }

std::optional<std::uint64_t> trainer_state_seed(const std::string& state_text) {
  std::istringstream s(state_text);
  std::string magic;
  long long iteration = 0, env_steps = 0, agent_steps = 0, env_episode = 0, run_id = 0;
  std::uint64_t seed = 0;
  s >> magic;
  if (magic != "starling-trainer-3") return std::nullopt;
  s >> iteration >> env_steps >> agent_steps >> env_episode >> run_id >> seed;
  if (!s) return std::nullopt;
  return seed;
}

const learn::Learner& Trainer::learner() const { return impl_->learner; }
learn::LcfDist Trainer::lcf() const { return impl_->learner.lcf(); }

}  // namespace starling
