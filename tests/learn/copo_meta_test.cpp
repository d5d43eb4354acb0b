// CoPO's meta-step inner products from one pass over the rollout (src/learn/copo_meta.hpp) against
// autograd's gradients of the two objectives (tests/support/learn_probe.cpp).
#include "support/learn_probe.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace starling::learn {
namespace {

TEST(CopoMeta, InnerProductEqualsAutogradsInFloat32) {
  int clipped_cases = 0;
  for (int layers : {1, 2, 3}) {
    for (bool weighted : {false, true}) {
      for (double dual_clip : {0.0, 3.0}) {
        const std::uint64_t seed = 40 + static_cast<std::uint64_t>(layers) * 4 + (weighted ? 2 : 0) + (dual_clip > 0 ? 1 : 0);
        const probe::LcfInnerComparison r = probe::compare_lcf_inner_products(200, 64, layers, false, weighted, 0.2, dual_clip, seed);
        ASSERT_GT(std::abs(r.autograd), 0.01 * r.scale) << "a case whose inner product cancels to ~0 checks little";
        // float32 rounding of every product, relative to the sum of their magnitudes.
        EXPECT_NEAR(r.fast, r.autograd, 1e-5 * r.scale)
            << "layers " << layers << " weighted " << weighted << " dual clip " << dual_clip;
        if (r.clip_fraction > 0.0 && r.clip_fraction < 1.0) ++clipped_cases;
      }
    }
  }
  EXPECT_GE(clipped_cases, 6) << "the clip must cut some rows and leave others in most cases";
}

// In bfloat16 the policies' means move by its rounding, which flips the clip of the rows near its
// edge (a jump in J_global's gradient): compared where the clip cuts no row (clip 10), the
// difference is bfloat16's rounding alone.
TEST(CopoMeta, InnerProductInBfloat16IsAutogradsToItsRounding) {
  for (int layers : {1, 2}) {
    const probe::LcfInnerComparison r =
        probe::compare_lcf_inner_products(300, 96, layers, true, false, 10.0, 0.0, 70 + static_cast<std::uint64_t>(layers));
    ASSERT_EQ(r.clip_fraction, 0.0);
    ASSERT_GT(std::abs(r.autograd), 0.01 * r.scale);
    // bfloat16 keeps 8 bits of mantissa (2^-8 = 0.4%) through the hidden layers' products.
    EXPECT_NEAR(r.fast, r.autograd, 2e-2 * r.scale) << "layers " << layers << " c " << r.autograd << " scale " << r.scale;
    std::printf("bf16 layers %d: c %.6f autograd (float32) %.6f scale %.6f\n", layers, r.fast, r.autograd, r.scale);
  }
}

}  // namespace
}  // namespace starling::learn
