// The update's taped MLP passes (learn/nets.hpp MlpImpl::forward with a tape and MlpImpl::backward_taped, the
// hand-written backward ppo_epochs trains with, including the head kernels of
// learn/head_kernels.hpp) against autograd through MlpImpl::forward: outputs and every
// parameter's gradient, for 1-3 hidden layers and 1-2 outputs, in float32 and bfloat16.
#include "support/learn_probe.hpp"

#include <gtest/gtest.h>

namespace starling::learn {
namespace {

TEST(TapedMlp, Float32EqualsAutograd) {
  for (int layers : {1, 2, 3}) {
    for (int out : {1, 2}) {
      const probe::TapeComparison r = probe::compare_taped_mlp(13, 24, layers, out, 40, false, 10 + layers);
      ASSERT_GT(r.output_scale, 0.1);
      ASSERT_GT(r.grad_scale, 0.1);
      EXPECT_LT(r.output_diff, 1e-5 * r.output_scale) << layers << " layers, " << out << " outputs";
      EXPECT_LT(r.grad_diff, 1e-5 * r.grad_scale) << layers << " layers, " << out << " outputs";
    }
  }
}

TEST(TapedMlp, Bfloat16EqualsAutogradToItsRounding) {
  // Widths 64 (whole 16-lane blocks in the head kernels) and 40 (a scalar tail too).
  for (int hidden : {64, 40}) {
    for (int out : {1, 2}) {
      const probe::TapeComparison r = probe::compare_taped_mlp(91, hidden, 2, out, 64, true, 21 + out);
      ASSERT_GT(r.output_scale, 0.1);
      ASSERT_GT(r.grad_scale, 0.1);
      // The same bf16 GEMMs in another grouping, and the last tanh kept in float32 rather than
      // rounded: within bf16's 8-bit mantissa.
      EXPECT_LT(r.output_diff, 1e-2 * r.output_scale) << hidden << " wide, " << out << " outputs";
      EXPECT_LT(r.grad_diff, 2e-2 * r.grad_scale) << hidden << " wide, " << out << " outputs";
    }
  }
}

}  // namespace
}  // namespace starling::learn
