// learn: CoPO's meta-step inner products (copo_meta.hpp states the arithmetic).
#include "learn/copo_meta.hpp"

#include "core/errors.hpp"
#include "learn/flat_adam.hpp"
#include "learn/loss_grad.hpp"

#include <utility>

namespace starling::learn {
namespace {

std::span<const float> floats(const torch::Tensor& t) { return {t.data_ptr<float>(), static_cast<std::size_t>(t.numel())}; }
std::span<float> mutable_floats(torch::Tensor& t) { return {t.data_ptr<float>(), static_cast<std::size_t>(t.numel())}; }

void gather(const torch::Tensor& src, std::span<const std::int64_t> idx, std::size_t width, std::vector<float>& out) {
  const float* p = src.data_ptr<float>();
  out.resize(idx.size() * width);
  for (std::size_t r = 0; r < idx.size(); ++r) {
    for (std::size_t k = 0; k < width; ++k) out[r * width + k] = p[static_cast<std::size_t>(idx[r]) * width + k];
  }
}

// <a, b> of two float32 tensors of one shape, accumulated in double (flat_adam.hpp dot).
double frobenius(const torch::Tensor& a, const torch::Tensor& b) {
  const torch::Tensor x = a.to(torch::kFloat32).contiguous(), y = b.to(torch::kFloat32).contiguous();
  return dot(x.data_ptr<float>(), y.data_ptr<float>(), static_cast<std::size_t>(x.numel()));
}

}  // namespace

LcfInnerProducts::Pass LcfInnerProducts::run(GaussianPolicyImpl& policy, const MetaRows& rows) {
  torch::NoGradGuard no_grad;
  Pass p;
  p.policy = &policy;
  p.log_std = policy.log_std.detach().contiguous();
  p.mean = policy.net->forward(rows.obs, &p.tape).contiguous();
  // q_r = d logp_r / d mean_r: the backward of log-probs with d logp = 1 on every row.
  torch::Tensor q = torch::empty_like(p.mean);
  const std::vector<float> ones(static_cast<std::size_t>(p.mean.size(0)), 1.0f);
  std::vector<double> unused(static_cast<std::size_t>(p.mean.size(1)), 0.0);
  gaussian_log_prob_backward(floats(p.mean), floats(rows.actions), floats(p.log_std), ones, mutable_floats(q), unused);
  p.u = policy.net->backward_data(p.tape, q);
  return p;
}

LcfInnerProducts::LcfInnerProducts(GaussianPolicyImpl& policy, GaussianPolicyImpl& old_policy, MetaRows rows,
                                   double clip, double dual_clip)
    : rows_(std::move(rows)), clip_(clip), dual_clip_(dual_clip) {
  if (policy.net->fc.size() != old_policy.net->fc.size()) {
    throw SimulationError("copo: the collecting policy's layers do not match the policy's");
  }
  new_ = run(policy, rows_);
  old_ = run(old_policy, rows_);
}

std::vector<torch::Tensor> LcfInnerProducts::gradients(const Pass& p, const torch::Tensor& idx, const torch::Tensor& d_logp,
                                                       const torch::Tensor& d_mean) const {
  torch::NoGradGuard no_grad;
  std::vector<torch::Tensor> g;
  const auto& fc = p.policy->net->fc;
  const torch::Tensor s = d_logp.to(p.u.front().scalar_type()).unsqueeze(1);  // [rows, 1]
  for (std::size_t l = 0; l < fc.size(); ++l) {
    const torch::Tensor dz = p.u[l].index_select(0, idx) * s;  // the rows' d loss / d pre-activation
    g.push_back(torch::mm(dz.t(), p.tape.acts[l].index_select(0, idx)));
    g.push_back(dz.sum(0));
  }
  g.push_back(torch::mm(d_mean.t(), p.tape.head_in.index_select(0, idx)));
  g.push_back(d_mean.sum(0));
  return g;
}

double LcfInnerProducts::operator()(std::span<const std::int64_t> rows, std::span<const float> advantages) {
  torch::NoGradGuard no_grad;
  const auto m = static_cast<std::int64_t>(rows.size());
  if (m == 0 || advantages.size() != rows.size()) throw SimulationError("copo: a meta minibatch without rows or advantages");
  const torch::Tensor idx = torch::from_blob(const_cast<std::int64_t*>(rows.data()), {m}, torch::kLong);
  const auto dim = static_cast<std::size_t>(new_.mean.size(1));
  gather(rows_.actions, rows, dim, actions_);
  gather(rows_.logp_ref, rows, 1, logp_ref_);
  if (rows_.weights.defined()) {
    gather(rows_.weights, rows, 1, weights_);
  } else {
    weights_.clear();
  }
  // The new policy: J_global's d logp per row (the clipped surrogate with coef +1, as the PPO step's).
  const torch::Tensor mean_new = new_.mean.index_select(0, idx);
  logp_.resize(rows.size());
  d_logp_.resize(rows.size());
  gaussian_log_prob(floats(mean_new), actions_, floats(new_.log_std), logp_);
  clipped_surrogate_grad(logp_, logp_ref_, advantages, weights_, clip_, dual_clip_, 1.0, d_logp_);
  torch::Tensor d_mean_new = torch::empty_like(mean_new);
  std::vector<double> d_ls_new(dim, 0.0), d_ls_old(dim, 0.0);
  gaussian_log_prob_backward(floats(mean_new), actions_, floats(new_.log_std), d_logp_, mutable_floats(d_mean_new), d_ls_new);
  // The collecting policy: mean_B log pi_old, d logp = 1 / |B| per row.
  const torch::Tensor mean_old = old_.mean.index_select(0, idx);
  d_logp_old_.assign(rows.size(), 1.0f / static_cast<float>(m));
  torch::Tensor d_mean_old = torch::empty_like(mean_old);
  gaussian_log_prob_backward(floats(mean_old), actions_, floats(old_.log_std), d_logp_old_, mutable_floats(d_mean_old),
                             d_ls_old);
  const torch::Tensor s_new = torch::from_blob(d_logp_.data(), {m}, torch::kFloat32);
  const torch::Tensor s_old = torch::from_blob(d_logp_old_.data(), {m}, torch::kFloat32);
  const std::vector<torch::Tensor> g_new = gradients(new_, idx, s_new, d_mean_new);
  const std::vector<torch::Tensor> g_old = gradients(old_, idx, s_old, d_mean_old);
  double c = 0.0;
  for (std::size_t k = 0; k < g_new.size(); ++k) c += frobenius(g_new[k], g_old[k]);
  for (std::size_t j = 0; j < dim; ++j) c += d_ls_new[j] * d_ls_old[j];
  return c;
}

}  // namespace starling::learn
