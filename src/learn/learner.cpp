// learn: the learner (policy, value nets, optimisers, LCF) and the PPO / CoPO updates.
#include "learn/learner.hpp"

#include "core/errors.hpp"
#include "learn/checkpoint_file.hpp"
#include "learn/flat_adam.hpp"
#include "learn/learner_core.hpp"
#include "learn/trainer.hpp"

#include <ATen/CPUGeneratorImpl.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

namespace starling::learn {

void LearnerDef::validate() const {
  if (obs_dim < 1) throw InputError("learner: obs_dim must be >= 1");
  if (torch_threads < 0) throw InputError("learner: torch_threads must be >= 0");
  ppo.validate();
  lcf.validate();
}

namespace {

constexpr const char* kFormat = "starling-learner-1";

std::vector<torch::Tensor> params_of(const torch::nn::Module& m) { return m.parameters(); }

// Running means of the per-minibatch diagnostics.
struct Meter {
  double policy_loss = 0, value_loss = 0, entropy = 0, approx_kl = 0, clip_fraction = 0, dual_clip_fraction = 0, kl = 0;
  double policy_grad_norm = 0, value_grad_norm = 0;
  int n = 0;
  void add(const PolicyTerm& s, double value_loss_v, double entropy_v, double pg_norm, double vg_norm, double kl_v) {
    kl += kl_v;
    policy_loss += s.loss;
    value_loss += value_loss_v;
    entropy += entropy_v;
    approx_kl += s.approx_kl;
    clip_fraction += s.clip_fraction;
    dual_clip_fraction += s.dual_clip_fraction;
    policy_grad_norm += pg_norm;
    value_grad_norm += vg_norm;
    ++n;
  }
  void write(UpdateStats& out) const {
    const double k = n > 0 ? 1.0 / n : 0.0;
    out.policy_loss = policy_loss * k;
    out.value_loss = value_loss * k;
    out.entropy = entropy * k;
    out.approx_kl = approx_kl * k;
    out.clip_fraction = clip_fraction * k;
    out.dual_clip_fraction = dual_clip_fraction * k;
    out.kl = kl * k;
    out.policy_grad_norm = policy_grad_norm * k;
    out.value_grad_norm = value_grad_norm * k;
    out.minibatches = n;
  }
};

}  // namespace

void require_finite(const torch::Tensor& t, const std::string& what, int iteration) {
  if (!torch::isfinite(t).all().item<bool>()) {
    throw SimulationError("non-finite " + what + " in training iteration " + std::to_string(iteration));
  }
}

LearnerCore::LearnerCore(const LearnerDef& d)
    : def(d), spec(&d.algorithm.spec()), gen(at::detail::createCPUGenerator(d.seed)) {
  def.validate();
  if (def.torch_threads > 0) set_compute_threads(def.torch_threads);
  policy_dim = def.obs_dim + (spec->uses_lcf ? 1 : 0);
  critic_dim = spec->critic_dim(def.obs_dim, policy_dim);
  heads = spec->heads;
  policy = GaussianPolicy(policy_dim, def.ppo.hidden, kActionDim, def.ppo.init_log_std, gen, def.ppo.layers);
  std::vector<torch::Tensor> all = params_of(*policy);
  for (int h = 0; h < heads; ++h) {
    value_nets.push_back(ValueNet(critic_dim, def.ppo.hidden, gen, def.ppo.layers));
    for (auto& p : value_nets.back()->parameters()) all.push_back(p);
  }
  optimizer = std::make_unique<torch::optim::Adam>(
      all, torch::optim::AdamOptions(def.ppo.lr).eps(def.ppo.adam_eps));
  lcf_params = torch::tensor({std::atanh(def.lcf.init_mean), std::log(def.lcf.init_std)},
                             torch::kFloat32).set_requires_grad(true);
  if (spec->uses_lcf) {
    old_policy = GaussianPolicy(policy_dim, def.ppo.hidden, kActionDim, def.ppo.init_log_std, gen, def.ppo.layers);
    lcf_optimizer = std::make_unique<torch::optim::Adam>(std::vector<torch::Tensor>{lcf_params},
                                                         torch::optim::AdamOptions(def.lcf.lr));
  }
  flat.tensors = all;
  flat.lr = def.ppo.lr;
  kl_coeff = def.ppo.kl_coeff;
  flatten();
  norm = RunningNorm(def.obs_dim, def.ppo.obs_clip);
  if (def.precision == Precision::Bf16) {
    for (GaussianPolicy* p : {&policy, &old_policy}) {
      if (*p) (*p)->net->compute = torch::kBFloat16;
    }
    for (auto& v : value_nets) v->net->compute = torch::kBFloat16;
  }
}

torch::Tensor LearnerCore::lcf_mean() const { return torch::clamp(torch::tanh(lcf_params[0]), -1 + 1e-6, 1 - 1e-6); }
torch::Tensor LearnerCore::lcf_std() const { return torch::exp(torch::clamp(lcf_params[1], -20.0, 2.0)); }

void LearnerCore::set_lr(double progress) {
  flat.lr = def.ppo.lr_anneal ? def.ppo.lr * std::max(0.0, 1.0 - progress) : def.ppo.lr;
  for (auto& group : optimizer->param_groups()) {
    static_cast<torch::optim::AdamOptions&>(group.options()).lr(flat.lr);
  }
}

void LearnerCore::flatten() {
  torch::NoGradGuard no_grad;
  std::int64_t n = 0;
  for (const auto& t : flat.tensors) n += t.numel();
  if (!flat.params.defined() || flat.params.numel() != n) {
    flat.params = torch::empty({n}, torch::kFloat32);
    flat.grads = torch::zeros({n}, torch::kFloat32);
    flat.exp_avg = torch::zeros({n}, torch::kFloat32);
    flat.exp_avg_sq = torch::zeros({n}, torch::kFloat32);
  }
  flat.policy_numel = 0;
  for (const auto& t : policy->parameters()) flat.policy_numel += t.numel();
  std::int64_t at = 0;
  for (auto& t : flat.tensors) {
    const std::int64_t k = t.numel();
    torch::Tensor slot = flat.params.narrow(0, at, k).view(t.sizes());
    if (slot.data_ptr() != t.data_ptr()) {
      slot.copy_(t);
      t.set_data(slot);
    }
    t.mutable_grad() = flat.grads.narrow(0, at, k).view(t.sizes());
    at += k;
  }
}

void LearnerCore::moments_to_optimizer() {
  if (flat.step == 0) return;  // as torch's Adam: no state before its first step
  std::int64_t at = 0;
  for (const auto& t : flat.tensors) {
    const std::int64_t k = t.numel();
    auto state = std::make_unique<torch::optim::AdamParamState>();
    state->step(flat.step);
    state->exp_avg(flat.exp_avg.narrow(0, at, k).view(t.sizes()).clone());
    state->exp_avg_sq(flat.exp_avg_sq.narrow(0, at, k).view(t.sizes()).clone());
    optimizer->state()[c10::guts::to_string(t.unsafeGetTensorImpl())] = std::move(state);
    at += k;
  }
}

void LearnerCore::moments_from_optimizer() {
  torch::NoGradGuard no_grad;
  flat.step = 0;
  flat.exp_avg.zero_();
  flat.exp_avg_sq.zero_();
  std::int64_t at = 0;
  for (const auto& t : flat.tensors) {
    const std::int64_t k = t.numel();
    const auto it = optimizer->state().find(c10::guts::to_string(t.unsafeGetTensorImpl()));
    if (it != optimizer->state().end()) {
      const auto& state = static_cast<const torch::optim::AdamParamState&>(*it->second);
      if (flat.step != 0 && state.step() != flat.step) {
        throw InputError("checkpoint: the optimiser's parameters hold different step counts");
      }
      flat.step = state.step();
      flat.exp_avg.narrow(0, at, k).copy_(state.exp_avg().reshape({k}));
      flat.exp_avg_sq.narrow(0, at, k).copy_(state.exp_avg_sq().reshape({k}));
    }
    at += k;
  }
}

std::pair<double, double> LearnerCore::step(int iteration, const std::function<void()>& fill) {
  flat.grads.zero_();
  fill();
  // Every gradient was added into the flat buffer (the grads are views of it); nothing may have
  // replaced a view.
  float* g = flat.grads.data_ptr<float>();
  {
    std::int64_t at = 0;
    for (const auto& t : flat.tensors) {
      if (t.grad().data_ptr() != static_cast<void*>(g + at)) {
        throw SimulationError("learner: a gradient left the flat buffer in training iteration " + std::to_string(iteration));
      }
      at += t.numel();
    }
  }
  const auto np = static_cast<std::size_t>(flat.policy_numel);
  const auto nv = static_cast<std::size_t>(flat.grads.numel()) - np;
  // The joint norms are finite exactly when every gradient entry is: one check instead of a
  // pass over every gradient. Clipping only rescales gradients, so throwing here still leaves
  // every parameter unchanged.
  const double pg = std::sqrt(sum_squares(g, np));
  const double vg = std::sqrt(sum_squares(g + np, nv));
  if (!std::isfinite(pg)) throw SimulationError("non-finite policy gradient in training iteration " + std::to_string(iteration));
  if (!std::isfinite(vg)) throw SimulationError("non-finite value gradient in training iteration " + std::to_string(iteration));
  const double max_norm = def.ppo.max_grad_norm;
  if (max_norm > 0.0 && pg > max_norm) scale(g, np, max_norm / (pg + 1e-6));
  if (max_norm > 0.0 && vg > max_norm) scale(g + np, nv, max_norm / (vg + 1e-6));
  // The parameters change in place through their buffer (no autograd graph holds them).
  ++flat.step;
  adam_step(flat.params.data_ptr<float>(), g, flat.exp_avg.data_ptr<float>(), flat.exp_avg_sq.data_ptr<float>(),
            static_cast<std::size_t>(flat.params.numel()), flat.lr, 0.9, 0.999, def.ppo.adam_eps, flat.step);
  // As an in-place op would: the version counters tell autograd (and the inference cast cache,
  // nets.hpp) that the parameters changed.
  for (const auto& t : flat.tensors) torch::autograd::impl::bump_version(t);
  return {pg, vg};
}

Batch LearnerCore::tensors(const Rollout& ro) {
  Batch b;
  b.n = static_cast<std::int64_t>(ro.size());
  b.obs = to_tensor(ro.policy_obs().data(), b.n, policy_dim);
  b.critic_obs = to_tensor(ro.critic_obs().data(), b.n, critic_dim);
  b.actions = to_tensor(ro.actions().data(), b.n, kActionDim);
  b.logp_old = to_tensor(ro.logp().data(), b.n);
  b.lcf = to_tensor(ro.lcf().data(), b.n);
  const bool kl = kl_coeff > 0.0;
  if (def.decoupled || kl) {
    torch::NoGradGuard no_grad;
    // The same log-probability arithmetic as the update's (loss_grad.hpp), so both round alike.
    if (def.decoupled) b.logp_prox = torch::empty({b.n}, torch::kFloat32);
    if (kl) b.mean_ref = torch::empty({b.n, kActionDim}, torch::kFloat32);
    const torch::Tensor log_std = policy->log_std.detach().contiguous();
    if (kl) b.log_std_ref.assign(log_std.data_ptr<float>(), log_std.data_ptr<float>() + kActionDim);
    constexpr std::int64_t kChunk = 4096;
    for (std::int64_t start = 0; start < b.n; start += kChunk) {
      const std::int64_t len = std::min(kChunk, b.n - start);
      const torch::Tensor m = policy->mean(b.obs.narrow(0, start, len)).contiguous();
      const auto rows = static_cast<std::size_t>(len);
      if (kl) b.mean_ref.narrow(0, start, len).copy_(m);
      if (!def.decoupled) continue;
      gaussian_log_prob(span_of(m), span_of(b.actions).subspan(start * kActionDim, rows * kActionDim), span_of(log_std),
                        mutable_span_of(b.logp_prox).subspan(start, rows));
    }
  }
  if (def.decoupled) {
    torch::NoGradGuard no_grad;
    // Truncated at max_behaviour_weight: a sample the behaviour policy found far less likely than
    // the proximal one (a poisoned car's recorded action deep in the tail) weighs no more than it.
    b.behaviour_weight = torch::exp(torch::clamp_max(b.logp_prox - b.logp_old, std::log(def.ppo.max_behaviour_weight)));
  }
  for (int h = 0; h < heads; ++h) {
    b.values.push_back(to_tensor(ro.values(h).data(), b.n));
    b.returns.push_back(to_tensor(ro.returns(h).data(), b.n));
    b.advantages.push_back(to_tensor(ro.advantages(h).data(), b.n));
  }
  return b;
}

void gather_rows(const torch::Tensor& src, std::span<const std::int64_t> idx, std::size_t width, std::vector<float>& out) {
  const float* p = src.data_ptr<float>();
  out.resize(idx.size() * width);
  for (std::size_t r = 0; r < idx.size(); ++r) {
    for (std::size_t k = 0; k < width; ++k) out[r * width + k] = p[static_cast<std::size_t>(idx[r]) * width + k];
  }
}

PolicyTerm LearnerCore::surrogate(const Batch& b, std::span<const std::int64_t> idx, const torch::Tensor& mean,
                                  std::span<const float> advantages, double coef, torch::Tensor& d_mean,
                                  std::span<double> d_log_std) {
  gather_rows(b.actions, idx, kActionDim, gathered.actions);
  gather_rows(b.logp_prox.defined() ? b.logp_prox : b.logp_old, idx, 1, gathered.logp_ref);
  if (b.behaviour_weight.defined()) {
    gather_rows(b.behaviour_weight, idx, 1, gathered.weights);
  } else {
    gathered.weights.clear();
  }
  const torch::Tensor m = mean.contiguous();
  const torch::Tensor ls = policy->log_std.detach();
  const std::span<const float> mean_v = span_of(m), log_std = span_of(ls);
  gathered.logp.resize(idx.size());
  gathered.d_logp.resize(idx.size());
  gaussian_log_prob(mean_v, gathered.actions, log_std, gathered.logp);
  const PolicyTerm term = clipped_surrogate_grad(gathered.logp, gathered.logp_ref, advantages, gathered.weights,
                                                 def.ppo.clip, def.ppo.dual_clip, coef, gathered.d_logp);
  d_mean = torch::empty_like(m);
  gaussian_log_prob_backward(mean_v, gathered.actions, log_std, gathered.d_logp, mutable_span_of(d_mean), d_log_std);
  return term;
}

void LearnerCore::ppo_epochs(const Batch& b, const torch::Tensor& advantage, int iteration, UpdateStats& out) {
  Meter meter;
  std::vector<float> adv;
  for (int epoch = 0; epoch < def.ppo.epochs; ++epoch) {
    for (const torch::Tensor& idx : minibatch_indices(b.n, def.ppo.minibatch, gen)) {
      const std::span<const std::int64_t> rows = span_of_index(idx);
      gather_rows(advantage, rows, 1, adv);
      if (def.ppo.normalize_advantages) normalize(adv, adv);
      // The networks run taped (no autograd); the losses' gradients with respect to their
      // outputs come from loss_grad.hpp and go back through the taped passes by hand.
      const torch::Tensor mean = policy->net->forward(b.obs.index_select(0, idx), &policy_tape);
      double d_log_std[kActionDim] = {};
      torch::Tensor d_mean;
      const PolicyTerm s = surrogate(b, rows, mean, adv, -1.0, d_mean, d_log_std);
      // RLlib's KL penalty: kl_coeff x KL(pi_ref || pi) of the minibatch's rows.
      double kl = 0.0;
      if (kl_coeff > 0.0) {
        gather_rows(b.mean_ref, rows, kActionDim, gathered.mean_ref);
        kl = gaussian_kl_grad(gathered.mean_ref, b.log_std_ref, span_of(mean), span_of(policy->log_std.detach()), kl_coeff,
                              mutable_span_of(d_mean), d_log_std);
      }
      const torch::Tensor cobs = b.critic_obs.index_select(0, idx);
      double vloss = 0.0;
      value_tapes.resize(static_cast<std::size_t>(heads));
      std::vector<torch::Tensor> d_values(static_cast<std::size_t>(heads));
      for (int h = 0; h < heads; ++h) {
        const auto k = static_cast<std::size_t>(h);
        const torch::Tensor v = value_nets[k]->net->forward(cobs, &value_tapes[k]).contiguous();
        gather_rows(b.values[k], rows, 1, gathered.v_old);
        gather_rows(b.returns[k], rows, 1, gathered.returns);
        d_values[k] = torch::empty_like(v);
        vloss += clipped_value_loss_grad(span_of(v), gathered.v_old, gathered.returns, def.ppo.vf_clip, def.ppo.vf_coef,
                                         mutable_span_of(d_values[k]));
      }
      // The entropy enters the loss as -entropy_coef times it; d entropy / d log_std_j = 1.
      const double entropy = gaussian_entropy(span_of(policy->log_std.detach()));
      for (int j = 0; j < kActionDim; ++j) d_log_std[j] -= def.ppo.entropy_coef;
      const double loss = s.loss + kl_coeff * kl + def.ppo.vf_coef * vloss - def.ppo.entropy_coef * entropy;
      if (!std::isfinite(loss)) throw SimulationError("non-finite loss in training iteration " + std::to_string(iteration));
      const auto [pg, vg] = step(iteration, [&] {
        policy->backward_taped(policy_tape, d_mean, d_log_std);
        for (std::size_t k = 0; k < d_values.size(); ++k) value_nets[k]->net->backward_taped(value_tapes[k], d_values[k]);
      });
      meter.add(s, vloss, entropy, pg, vg, kl);
    }
  }
  meter.write(out);
  // RLlib's update_kl: the weight follows the update's mean KL towards kl_target.
  out.kl_coeff = kl_coeff;
  if (kl_coeff > 0.0) {
    if (out.kl > 2.0 * def.ppo.kl_target) {
      kl_coeff *= 1.5;
    } else if (out.kl < 0.5 * def.ppo.kl_target) {
      kl_coeff *= 0.5;
    }
  }
}

UpdateStats ppo_update(LearnerCore& core, const Rollout& ro, int iteration, double progress) {
  const Batch b = core.tensors(ro);
  UpdateStats out;
  out.samples = ro.size();
  out.explained_variance = explained_variance(ro.values(0), ro.returns(0));
  core.set_lr(progress);
  core.ppo_epochs(b, b.advantages[0], iteration, out);
  return out;
}

struct Learner::Impl : LearnerCore {
  using LearnerCore::LearnerCore;

  // --- checkpoints ------------------------------------------------------------------------
  void save(const std::string& path, const std::string& extra) const {
    torch::serialize::OutputArchive ar;
    ar.write("format", c10::IValue(std::string(kFormat)));
    ar.write("algorithm", c10::IValue(std::string(to_string(def.algorithm))));
    ar.write("obs_dim", c10::IValue(static_cast<std::int64_t>(def.obs_dim)));
    ar.write("hidden", c10::IValue(static_cast<std::int64_t>(def.ppo.hidden)));
    ar.write("layers", c10::IValue(static_cast<std::int64_t>(def.ppo.layers)));
    torch::serialize::OutputArchive pa;
    policy->save(pa);
    ar.write("policy", pa);
    for (int h = 0; h < heads; ++h) {
      torch::serialize::OutputArchive va;
      value_nets[static_cast<std::size_t>(h)]->save(va);
      ar.write("value" + std::to_string(h), va);
    }
    torch::serialize::OutputArchive oa;
    const_cast<Impl*>(this)->moments_to_optimizer();
    optimizer->save(oa);
    ar.write("optimizer", oa);
    ar.write("lcf_params", lcf_params.detach().clone(), /*is_buffer=*/true);
    if (lcf_optimizer) {
      torch::serialize::OutputArchive la;
      lcf_optimizer->save(la);
      ar.write("lcf_optimizer", la);
    }
    ar.write("norm_count", c10::IValue(norm.count()));
    ar.write("norm_mean", torch::tensor(norm.mean(), torch::kFloat64), true);
    ar.write("norm_var", torch::tensor(norm.var(), torch::kFloat64), true);
    ar.write("rng", gen.get_state(), true);
    ar.write("kl_coeff", c10::IValue(kl_coeff));
    ar.write("extra", c10::IValue(extra));
    const std::string tmp = path + ".tmp";
    // A failed write is a failure of the run (SimulationError: the run row ends 'failed'), never
    // bad input, and leaves no temporary file behind.
    const auto fail = [&](const std::string& why) {
      std::error_code ignored;
      std::filesystem::remove(tmp, ignored);
      throw SimulationError(why);
    };
    if (std::filesystem::is_directory(path)) fail("cannot write checkpoint " + path + ": it is a directory");
    // The archive, then the integrity trailer (checkpoint_file.hpp) that load() checks first.
    std::ostringstream archive;
    try {
      ar.save_to(archive);
    } catch (const c10::Error& e) {
      fail("cannot write checkpoint " + tmp + ": " + e.what_without_backtrace());
    }
    {
      const std::string sealed = seal_checkpoint(std::move(archive).str());
      std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
      out.write(sealed.data(), static_cast<std::streamsize>(sealed.size()));
      out.close();
      if (!out) fail("cannot write checkpoint " + tmp + " (disk full, or no permission?)");
    }
    std::error_code ec;
    std::filesystem::rename(tmp, path, ec);
    if (ec) fail("cannot rename checkpoint " + tmp + " to " + path + ": " + ec.message());
  }

  std::string load(const std::string& path) {
    if (std::filesystem::is_directory(path)) {
      throw InputError("checkpoint " + path + " is a directory; pass the checkpoint file in it (latest-<algo>.ckpt)");
    }
    if (!std::filesystem::is_regular_file(path)) throw InputError("checkpoint " + path + " does not exist");
    try {
      // Every byte is checked (trailer checksum, every record's CRC-32) before torch reads any.
      const std::string bytes = read_verified_checkpoint(path);
      torch::serialize::InputArchive ar;
      ar.load_from(bytes.data(), bytes.size());
      c10::IValue v;
      if (!ar.try_read("format", v) || !v.isString() || v.toStringRef() != kFormat) {
        throw InputError("checkpoint " + path + " is not a Starling learner checkpoint (" + kFormat + ")");
      }
      ar.read("algorithm", v);
      const std::string algo = v.toStringRef();
      ar.read("obs_dim", v);
      const std::int64_t obs = v.toInt();
      ar.read("hidden", v);
      const std::int64_t hidden = v.toInt();
      // Checkpoints written before the depth was a setting hold two hidden layers.
      const std::int64_t layers = ar.try_read("layers", v) ? v.toInt() : 2;
      if (algo != to_string(def.algorithm) || obs != def.obs_dim || hidden != def.ppo.hidden || layers != def.ppo.layers) {
        throw InputError("checkpoint " + path + " is for algorithm " + algo + ", obs size " + std::to_string(obs) +
                         ", hidden " + std::to_string(hidden) + ", layers " + std::to_string(layers) + "; this run is " +
                         std::string(to_string(def.algorithm)) + ", obs size " + std::to_string(def.obs_dim) +
                         ", hidden " + std::to_string(def.ppo.hidden) + ", layers " + std::to_string(def.ppo.layers) +
                         " (pass the checkpoint's --algo, --hidden and --layers)");
      }
      torch::serialize::InputArchive pa;
      ar.read("policy", pa);
      policy->load(pa);
      for (int h = 0; h < heads; ++h) {
        torch::serialize::InputArchive va;
        ar.read("value" + std::to_string(h), va);
        value_nets[static_cast<std::size_t>(h)]->load(va);
      }
      torch::serialize::InputArchive oa;
      ar.read("optimizer", oa);
      optimizer->load(oa);
      flatten();  // loading replaced the parameters' storage
      moments_from_optimizer();
      torch::Tensor t;
      ar.read("lcf_params", t, true);
      {
        torch::NoGradGuard no_grad;
        lcf_params.copy_(t);
      }
      if (lcf_optimizer) {
        torch::serialize::InputArchive la;
        ar.read("lcf_optimizer", la);
        lcf_optimizer->load(la);
      }
      ar.read("norm_count", v);
      const double count = v.toDouble();
      torch::Tensor mean, var;
      ar.read("norm_mean", mean, true);
      ar.read("norm_var", var, true);
      mean = mean.contiguous();
      var = var.contiguous();
      norm.set_state(count, std::vector<double>(mean.data_ptr<double>(), mean.data_ptr<double>() + mean.numel()),
                     std::vector<double>(var.data_ptr<double>(), var.data_ptr<double>() + var.numel()));
      torch::Tensor rng;
      ar.read("rng", rng, true);
      gen.set_state(rng);
      // The KL penalty's adapted weight (checkpoints before it: the configured initial one).
      kl_coeff = ar.try_read("kl_coeff", v) ? v.toDouble() : def.ppo.kl_coeff;
      ar.read("extra", v);
      return v.toStringRef();
    } catch (const c10::Error& e) {
      throw InputError("checkpoint " + path + " is corrupt or unreadable: " + e.what_without_backtrace());
    }
  }
};

Learner::Learner(const LearnerDef& def) : impl_(std::make_unique<Impl>(def)) {}
Learner::~Learner() = default;

const LearnerDef& Learner::def() const { return impl_->def; }
int Learner::obs_dim() const { return impl_->def.obs_dim; }
int Learner::policy_dim() const { return impl_->policy_dim; }
int Learner::critic_dim() const { return impl_->critic_dim; }
int Learner::heads() const { return impl_->heads; }

std::vector<double> Learner::gammas() const {
  std::vector<double> g = impl_->spec->gammas(impl_->def.ppo, impl_->def.lcf);
  return g;
}

void Learner::update_normaliser(std::span<const float> raw, int rows, std::span<const std::uint8_t> mask) {
  if (impl_->def.ppo.normalize_obs) impl_->norm.update(raw, rows, mask);
}

void Learner::normalise(std::span<const float> raw, int rows, std::span<float> out) const {
  if (impl_->def.ppo.normalize_obs) {
    impl_->norm.apply(raw, rows, out);
  } else if (out.data() != raw.data()) {
    std::copy_n(raw.data(), static_cast<std::size_t>(rows) * static_cast<std::size_t>(impl_->def.obs_dim), out.data());
  }
}

const RunningNorm& Learner::normaliser() const { return impl_->norm; }

void Learner::act(std::span<const float> obs, int rows, std::span<float> actions, std::span<float> logp,
                  bool deterministic) {
  c10::InferenceMode inference;  // cheaper than NoGradGuard: no autograd or version tracking
  const torch::Tensor x = torch::from_blob(const_cast<float*>(obs.data()), {rows, impl_->policy_dim}, torch::kFloat32);
  const torch::Tensor mean = impl_->policy->mean(x).contiguous();  // [rows, 2]
  // The sample a = mean + std z and its log-prob sum_j (-z_j^2 / 2 - log std_j - log(2 pi) / 2)
  // (nets.hpp diag_gaussian_log_prob with (a - mean) / std = z) in plain loops: at 38 rows a
  // LibTorch op costs more than its arithmetic.
  const torch::Tensor log_std = impl_->policy->log_std.detach().contiguous();
  const torch::Tensor std_dev = torch::exp(log_std);
  const float* m = mean.data_ptr<float>();
  const float* ls = log_std.data_ptr<float>();
  const float* sd = std_dev.data_ptr<float>();
  const auto n = static_cast<std::size_t>(rows);
  const auto half_log_2pi = static_cast<float>(0.5 * std::log(2.0 * std::numbers::pi));
  torch::Tensor noise;
  if (!deterministic) noise = torch::randn({rows, kActionDim}, impl_->gen, torch::kFloat32);
  const float* z = deterministic ? nullptr : noise.data_ptr<float>();
  constexpr auto dims = static_cast<std::size_t>(kActionDim);
  for (std::size_t r = 0; r < n; ++r) {
    float lp = 0.0f;
    for (std::size_t j = 0; j < dims; ++j) {
      const std::size_t k = r * dims + j;
      const float zj = z ? z[k] : 0.0f;
      actions[k] = z ? m[k] + sd[j] * zj : m[k];
      lp += -0.5f * zj * zj - ls[j] - half_log_2pi;
    }
    logp[r] = lp;
  }
}

void Learner::log_prob(std::span<const float> obs, std::span<const float> actions, int rows,
                       std::span<float> logp) const {
  c10::InferenceMode inference;  // cheaper than NoGradGuard: no autograd or version tracking
  const torch::Tensor x = torch::from_blob(const_cast<float*>(obs.data()), {rows, impl_->policy_dim}, torch::kFloat32);
  const torch::Tensor a = torch::from_blob(const_cast<float*>(actions.data()), {rows, kActionDim}, torch::kFloat32);
  const torch::Tensor lp = diag_gaussian_log_prob(impl_->policy->mean(x), impl_->policy->log_std, a).contiguous();
  std::copy_n(lp.data_ptr<float>(), lp.numel(), logp.data());
}

void Learner::policy_mean(std::span<const float> obs, int rows, std::span<float> mean) const {
  c10::InferenceMode inference;  // cheaper than NoGradGuard: no autograd or version tracking
  const torch::Tensor x = torch::from_blob(const_cast<float*>(obs.data()), {rows, impl_->policy_dim}, torch::kFloat32);
  const torch::Tensor m = impl_->policy->mean(x).contiguous();
  std::copy_n(m.data_ptr<float>(), m.numel(), mean.data());
}

std::array<float, 2> Learner::log_std() const {
  const torch::Tensor s = impl_->policy->log_std.detach();
  return {s[0].item<float>(), s[1].item<float>()};
}

void Learner::values(std::span<const float> critic_obs, int rows, std::span<float> out) const {
  c10::InferenceMode inference;
  const torch::Tensor x =
      torch::from_blob(const_cast<float*>(critic_obs.data()), {rows, impl_->critic_dim}, torch::kFloat32);
  if (impl_->heads == 1) {
    const torch::Tensor v = impl_->value_nets[0]->forward(x).contiguous();
    std::copy_n(v.data_ptr<float>(), v.numel(), out.data());
    return;
  }
  std::vector<torch::Tensor> cols;
  for (auto& v : impl_->value_nets) cols.push_back(v->forward(x));
  const torch::Tensor all = torch::stack(cols, 1).contiguous();  // [rows, heads]
  std::copy_n(all.data_ptr<float>(), all.numel(), out.data());
}

void Learner::complete(Rollout& rollout) const {
  if (rollout.values_pending()) {
    if (impl_->def.torch_threads > 0) set_compute_threads(impl_->def.torch_threads);  // the calling thread's
    const auto cd = static_cast<std::size_t>(impl_->critic_dim), h = static_cast<std::size_t>(impl_->heads);
    auto evaluate = [&](std::span<const float> obs, std::size_t rows) {
      std::vector<float> out(rows * h);
      constexpr std::size_t kChunk = 4096;
      for (std::size_t start = 0; start < rows; start += kChunk) {
        const std::size_t n = std::min(kChunk, rows - start);
        values(obs.subspan(start * cd, n * cd), static_cast<int>(n), std::span<float>(out).subspan(start * h, n * h));
      }
      return out;
    };
    const std::vector<float> v = evaluate(rollout.critic_obs(), rollout.size());
    const std::vector<float> boot = evaluate(rollout.bootstrap_critic_obs(), rollout.bootstrap_count());
    rollout.set_values(v, boot);
  }
  rollout.finish(gammas(), impl_->def.ppo.lambda);
}

void Learner::copy_weights_from(const Learner& other) {
  torch::NoGradGuard no_grad;
  auto copy = [](const torch::nn::Module& from, torch::nn::Module& to) {
    const auto src = from.parameters();
    auto dst = to.parameters();
    for (std::size_t k = 0; k < src.size(); ++k) dst[k].copy_(src[k]);
  };
  copy(*other.impl_->policy, *impl_->policy);
  for (std::size_t h = 0; h < impl_->value_nets.size(); ++h) copy(*other.impl_->value_nets[h], *impl_->value_nets[h]);
  impl_->lcf_params.copy_(other.impl_->lcf_params);
}

void Learner::set_normaliser(const RunningNorm& norm) {
  impl_->norm.set_state(norm.count(), norm.mean(), norm.var());
}

LcfDist Learner::lcf() const {
  torch::NoGradGuard no_grad;
  if (!impl_->spec->uses_lcf) return {};
  return {impl_->lcf_mean().item<double>(), impl_->lcf_std().item<double>()};
}

std::array<double, 2> Learner::lcf_parameters() const {
  const torch::Tensor p = impl_->lcf_params.detach();
  return {p[0].item<double>(), p[1].item<double>()};
}

UpdateStats Learner::update(const Rollout& rollout, int iteration, double progress) {
  if (rollout.policy_dim() != impl_->policy_dim || rollout.critic_dim() != impl_->critic_dim ||
      rollout.heads() != impl_->heads) {
    throw SimulationError("Learner::update: rollout layout does not match the learner");
  }
  // The calling thread's LibTorch / OpenBLAS thread count (OpenMP's is per thread: an update on
  // the trainer's worker thread would otherwise start one OpenMP thread per core).
  if (impl_->def.torch_threads > 0) set_compute_threads(impl_->def.torch_threads);
  if (rollout.size() == 0) {
    UpdateStats empty;
    const LcfDist d = lcf();
    empty.lcf_mean = d.mean;
    empty.lcf_std = d.std;
    return empty;
  }
  return impl_->spec->update(*impl_, rollout, iteration, progress);
}

void Learner::save(const std::string& path, const std::string& extra) const { impl_->save(path, extra); }
std::string Learner::load(const std::string& path) { return impl_->load(path); }

}  // namespace starling::learn

namespace starling {

std::string torch_version() { return TORCH_VERSION; }

}  // namespace starling
