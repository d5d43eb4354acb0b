// learn: CoPO's meta-step inner products (copo_meta.hpp states the arithmetic).
#include "learn/copo_meta.hpp"

#include "core/errors.hpp"
#include "learn/flat_adam.hpp"
#include "learn/loss_grad.hpp"

namespace starling::learn {
namespace {

// <a, b> of two tensors of one shape in float32, accumulated in double (flat_adam.hpp dot).
double frobenius(const torch::Tensor& a, const torch::Tensor& b) {
  const torch::Tensor x = a.to(torch::kFloat32).contiguous(), y = b.to(torch::kFloat32).contiguous();
  return dot(x.data_ptr<float>(), y.data_ptr<float>(), static_cast<std::size_t>(x.numel()));
}

}  // namespace

LcfInnerProducts::Pass LcfInnerProducts::run(GaussianPolicyImpl& policy, const Batch& b) {
  torch::NoGradGuard no_grad;
  Pass p;
  p.policy = &policy;
  p.mean = policy.net->forward(b.obs, &p.tape).contiguous();
  // q_r = d logp_r / d mean_r: the backward of log-probs with d logp = 1 on every row.
  torch::Tensor q = torch::empty_like(p.mean);
  const std::vector<float> ones(static_cast<std::size_t>(p.mean.size(0)), 1.0f);
  double unused[kActionDim] = {};
  gaussian_log_prob_backward(span_of(p.mean), span_of(b.actions), span_of(policy.log_std.detach()), ones,
                             mutable_span_of(q), unused);
  p.u = policy.net->backward_data(p.tape, q);
  return p;
}

LcfInnerProducts::LcfInnerProducts(LearnerCore& core, GaussianPolicyImpl& old_policy, const Batch& b)
    : core_(core), b_(b) {
  if (core.policy->net->fc.size() != old_policy.net->fc.size()) {
    throw SimulationError("copo: the collecting policy's layers do not match the policy's");
  }
  new_ = run(*core.policy, b);
  old_ = run(old_policy, b);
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
  // The new policy: J_global's d logp per row, the PPO step's clipped surrogate with coef +1
  // (it leaves the rows' d logp and actions in core_.gathered).
  torch::Tensor d_mean_new;
  double d_ls_new[kActionDim] = {}, d_ls_old[kActionDim] = {};
  core_.surrogate(b_, rows, new_.mean.index_select(0, idx), advantages, 1.0, d_mean_new, d_ls_new);
  // The collecting policy: mean_B log pi_old, d logp = 1 / |B| per row.
  const torch::Tensor mean_old = old_.mean.index_select(0, idx);
  d_logp_old_.assign(rows.size(), 1.0f / static_cast<float>(m));
  torch::Tensor d_mean_old = torch::empty_like(mean_old);
  gaussian_log_prob_backward(span_of(mean_old), core_.gathered.actions, span_of(old_.policy->log_std.detach()), d_logp_old_,
                             mutable_span_of(d_mean_old), d_ls_old);
  const torch::Tensor s_new = torch::from_blob(core_.gathered.d_logp.data(), {m}, torch::kFloat32);
  const torch::Tensor s_old = torch::from_blob(d_logp_old_.data(), {m}, torch::kFloat32);
  const std::vector<torch::Tensor> g_new = gradients(new_, idx, s_new, d_mean_new);
  const std::vector<torch::Tensor> g_old = gradients(old_, idx, s_old, d_mean_old);
  double c = 0.0;
  for (std::size_t k = 0; k < g_new.size(); ++k) c += frobenius(g_new[k], g_old[k]);
  for (int j = 0; j < kActionDim; ++j) c += d_ls_new[j] * d_ls_old[j];
  return c;
}

}  // namespace starling::learn
