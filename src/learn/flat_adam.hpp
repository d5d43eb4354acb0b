// learn: the optimiser's arithmetic on flat float arrays (no LibTorch here). The learner keeps every
// trained parameter of the policy and the value nets in one contiguous buffer, and their gradients
// in another (learner_core.hpp FlatParams), so that gradient clipping and the Adam step are one
// pass over a few arrays, where LibTorch's Adam makes eight small ops and a state lookup per
// parameter tensor (profiling: 0.4 ms of each 4.3 ms minibatch step of ippo).
#pragma once

#include <cstddef>
#include <cstdint>

namespace starling::learn {

// sum_i x[i] y[i], accumulated in double in 8 partial sums (by i mod 8) combined in a fixed order.
double dot(const float* x, const float* y, std::size_t n);

// sum_i x[i]^2 = dot(x, x, n).
double sum_squares(const float* x, std::size_t n);

// x[i] *= s.
void scale(float* x, std::size_t n, double s);

// One Adam step (Kingma & Ba 2015) exactly as torch::optim::Adam (1.13, no weight decay, no
// amsgrad) does it, with `step` the 1-based count after this step:
//   m = b1 m + (1 - b1) g,  v = b2 v + (1 - b2) g^2
//   p -= lr / (1 - b1^step) * m / (sqrt(v) / sqrt(1 - b2^step) + eps)
// p, g, m and v must not overlap.
void adam_step(float* p, const float* g, float* m, float* v, std::size_t n, double lr, double beta1, double beta2,
               double eps, std::int64_t step);

}  // namespace starling::learn
