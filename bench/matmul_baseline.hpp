// bench: the learning benchmarks' dense-compute baseline, measured in the same run as what they
// time (a LibTorch matrix product; not part of the production library).
#pragma once

namespace starling::bench {

// Wall seconds of `reps` torch::mm products [rows x inner] x [inner x cols] on `threads` intra-op
// threads (0 = LibTorch's default), in float32 or (bf16) bfloat16.
double matmul_seconds(int rows, int inner, int cols, int reps, int threads, bool bf16 = false);

}  // namespace starling::bench
