// learn: the rollout storage and its finishing (GAE per head) (rollout.hpp).
#include "learn/rollout.hpp"

#include "core/errors.hpp"
#include "learn/ppo_math.hpp"

#include <string>

namespace starling::learn {

Rollout::Rollout(int policy_dim, int critic_dim, int heads)
    : policy_dim_(policy_dim), critic_dim_(critic_dim), heads_(heads),
      values_(static_cast<std::size_t>(heads)), rewards_(static_cast<std::size_t>(heads)),
      bootstrap_(static_cast<std::size_t>(heads)), adv_(static_cast<std::size_t>(heads)),
      ret_(static_cast<std::size_t>(heads)) {
  if (policy_dim <= 0 || critic_dim <= 0 || heads <= 0) {
    throw SimulationError("Rollout: dimensions must be positive");
  }
}

void Rollout::clear() {
  policy_obs_.clear();
  critic_obs_.clear();
  actions_.clear();
  logp_.clear();
  lcf_.clear();
  for (int h = 0; h < heads_; ++h) {
    const auto k = static_cast<std::size_t>(h);
    values_[k].clear();
    rewards_[k].clear();
    bootstrap_[k].clear();
    adv_[k].clear();
    ret_[k].clear();
  }
  next_.clear();
  row_.clear();
  agent_.clear();
  ended_.clear();
  keep_.clear();
  unkept_ = 0;
  finished_ = false;
  open_last_.assign(open_last_.size(), -1);
  pending_ = given_ = false;
  boot_obs_.clear();
  boot_index_.clear();
}

void Rollout::add(int row, std::int64_t agent_id, std::span<const float> policy_obs,
                  std::span<const float> critic_obs, const std::array<float, 2>& action, float logp,
                  std::span<const float> values, std::span<const float> rewards, float lcf, bool keep) {
  if (row < 0) throw SimulationError("Rollout::add: negative row");
  if (policy_obs.size() != static_cast<std::size_t>(policy_dim_) ||
      critic_obs.size() != static_cast<std::size_t>(critic_dim_) ||
      (!values.empty() && values.size() != static_cast<std::size_t>(heads_)) ||
      rewards.size() != static_cast<std::size_t>(heads_)) {
    throw SimulationError("Rollout::add: input of the wrong size");
  }
  if ((values.empty() && given_) || (!values.empty() && pending_)) {
    throw SimulationError("Rollout::add: a rollout holds given or pending values, not both");
  }
  if (static_cast<std::size_t>(row) >= open_last_.size()) open_last_.resize(static_cast<std::size_t>(row) + 1, -1);
  const int index = static_cast<int>(logp_.size());
  int& last = open_last_[static_cast<std::size_t>(row)];
  if (last >= 0) {
    if (agent_[static_cast<std::size_t>(last)] != agent_id) {
      throw SimulationError("Rollout::add: row " + std::to_string(row) + " holds agent " +
                            std::to_string(agent_[static_cast<std::size_t>(last)]) +
                            " whose trajectory was not ended before agent " + std::to_string(agent_id));
    }
    next_[static_cast<std::size_t>(last)] = index;
  }
  last = index;
  policy_obs_.insert(policy_obs_.end(), policy_obs.begin(), policy_obs.end());
  critic_obs_.insert(critic_obs_.end(), critic_obs.begin(), critic_obs.end());
  actions_.push_back(action[0]);
  actions_.push_back(action[1]);
  logp_.push_back(logp);
  lcf_.push_back(lcf);
  for (int h = 0; h < heads_; ++h) {
    const auto k = static_cast<std::size_t>(h);
    values_[k].push_back(values.empty() ? 0.0f : values[k]);
    rewards_[k].push_back(rewards[k]);
    bootstrap_[k].push_back(0.0f);
  }
  next_.push_back(-1);
  row_.push_back(row);
  agent_.push_back(agent_id);
  ended_.push_back(0);
  keep_.push_back(keep ? 1 : 0);
  unkept_ += keep ? 0 : 1;
  (values.empty() ? pending_ : given_) = true;
}

void Rollout::end(int row, bool terminated, std::span<const float> bootstrap_values) {
  if (!open(row)) throw SimulationError("Rollout::end: row " + std::to_string(row) + " has no open trajectory");
  int& last = open_last_[static_cast<std::size_t>(row)];
  const auto i = static_cast<std::size_t>(last);
  if (!terminated && pending_) throw SimulationError("Rollout::end: the values are pending: end a truncation with end_pending");
  if (!terminated && bootstrap_values.size() != static_cast<std::size_t>(heads_)) {
    throw SimulationError("Rollout::end: bootstrap of the wrong size");
  }
  for (int h = 0; h < heads_; ++h) {
    bootstrap_[static_cast<std::size_t>(h)][i] = terminated ? 0.0f : bootstrap_values[static_cast<std::size_t>(h)];
  }
  ended_[i] = 1;
  last = -1;
}

void Rollout::end_pending(int row, std::span<const float> next_critic_obs) {
  if (!open(row)) throw SimulationError("Rollout::end_pending: row " + std::to_string(row) + " has no open trajectory");
  if (next_critic_obs.size() != static_cast<std::size_t>(critic_dim_)) {
    throw SimulationError("Rollout::end_pending: next critic input of the wrong size");
  }
  if (!pending_) throw SimulationError("Rollout::end_pending: the rollout's values were given, not pending");
  int& last = open_last_[static_cast<std::size_t>(row)];
  boot_obs_.insert(boot_obs_.end(), next_critic_obs.begin(), next_critic_obs.end());
  boot_index_.push_back(last);
  ended_[static_cast<std::size_t>(last)] = 1;
  last = -1;
}

void Rollout::set_values(std::span<const float> values, std::span<const float> bootstrap) {
  const auto h = static_cast<std::size_t>(heads_);
  if (!pending_) throw SimulationError("Rollout::set_values: no values are pending");
  if (values.size() != size() * h || bootstrap.size() != boot_index_.size() * h) {
    throw SimulationError("Rollout::set_values: values of the wrong size");
  }
  for (std::size_t i = 0; i < size(); ++i) {
    for (std::size_t k = 0; k < h; ++k) values_[k][i] = values[i * h + k];
  }
  for (std::size_t b = 0; b < boot_index_.size(); ++b) {
    for (std::size_t k = 0; k < h; ++k) bootstrap_[k][static_cast<std::size_t>(boot_index_[b])] = bootstrap[b * h + k];
  }
  pending_ = false;
  given_ = true;
}

bool Rollout::open(int row) const {
  return row >= 0 && static_cast<std::size_t>(row) < open_last_.size() && open_last_[static_cast<std::size_t>(row)] >= 0;
}

std::vector<int> Rollout::open_rows() const {
  std::vector<int> out;
  for (std::size_t r = 0; r < open_last_.size(); ++r) {
    if (open_last_[r] >= 0) out.push_back(static_cast<int>(r));
  }
  return out;
}

void Rollout::finish(std::span<const double> gammas, double lambda) {
  if (gammas.size() != static_cast<std::size_t>(heads_)) throw SimulationError("Rollout::finish: one gamma per head");
  if (!open_rows().empty()) throw SimulationError("Rollout::finish: trajectories still open (missing cut)");
  if (pending_) throw SimulationError("Rollout::finish: values are still pending (Learner::complete)");
  for (int h = 0; h < heads_; ++h) {
    const auto k = static_cast<std::size_t>(h);
    adv_[k].assign(size(), 0.0f);
    gae_linked(rewards_[k], values_[k], bootstrap_[k], next_,
               gammas[k], lambda, adv_[k]);
    ret_[k].resize(size());
    for (std::size_t i = 0; i < size(); ++i) ret_[k][i] = adv_[k][i] + values_[k][i];
  }
  finished_ = true;
}

namespace {
// Keeps the entries of v (each `width` wide) whose keep flag is set, in order.
template <class T>
void compact(std::vector<T>& v, std::span<const std::uint8_t> keep, std::size_t width) {
  std::size_t out = 0;
  for (std::size_t i = 0; i < keep.size(); ++i) {
    if (!keep[i]) continue;
    for (std::size_t j = 0; j < width; ++j) v[out * width + j] = v[i * width + j];
    ++out;
  }
  v.resize(out * width);
}
}  // namespace

std::size_t Rollout::drop_unkept() {
  if (!finished_) throw SimulationError("Rollout::drop_unkept: finish the rollout first (its GAE needs every transition)");
  if (unkept_ == 0) return 0;
  const std::size_t n = size();
  std::vector<int> moved(n, -1);  // old transition -> new
  int kept = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (keep_[i]) moved[i] = kept++;
  }
  for (std::size_t i = 0; i < n; ++i) next_[i] = next_[i] >= 0 ? moved[static_cast<std::size_t>(next_[i])] : -1;
  const std::vector<std::uint8_t> keep = keep_;
  compact(policy_obs_, keep, static_cast<std::size_t>(policy_dim_));
  compact(critic_obs_, keep, static_cast<std::size_t>(critic_dim_));
  compact(actions_, keep, 2);
  for (auto* v : {&logp_, &lcf_}) compact(*v, keep, 1);
  for (int h = 0; h < heads_; ++h) {
    const auto k = static_cast<std::size_t>(h);
    for (auto* v : {&values_[k], &rewards_[k], &bootstrap_[k], &adv_[k], &ret_[k]}) compact(*v, keep, 1);
  }
  compact(next_, keep, 1);
  compact(row_, keep, 1);
  compact(agent_, keep, 1);
  compact(ended_, keep, 1);
  keep_.assign(static_cast<std::size_t>(kept), 1);
  const std::size_t dropped = unkept_;
  unkept_ = 0;
  return dropped;
}

}  // namespace starling::learn
