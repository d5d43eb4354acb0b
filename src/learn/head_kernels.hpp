// learn: the MLPs' output layer ("head": 1 or 2 float32 outputs) as plain vectorised loops (no
// LibTorch here). A [rows x 256] x [256 x outs] product is too skinny for a BLAS GEMM: OpenBLAS
// packed the whole 512 x 256 input for each one, and profiling copo's update put the heads'
// sgemm calls at 4% of a training run. The backward is fused with the tanh that produced the
// head's input, so the last hidden layer's pre-activation gradient comes out in one pass, in the
// compute dtype (no separate product, cast and tanh_backward).
// Row-major arrays throughout; built for AVX-512, AVX2 and baseline x86-64 (target_clones).
#pragma once

#include <cstddef>
#include <cstdint>

namespace starling::learn {

// out[r][o] = b[o] + sum_k x[r][k] w[o][k]   (x [rows x width], w [outs x width], out [rows x outs])
void head_forward(const float* x, const float* w, const float* b, std::size_t rows, std::size_t width,
                  std::size_t outs, float* out);

// The backward of head_forward when x = tanh(z), given d = d loss / d out [rows x outs]:
//   dw[o][k] += sum_r d[r][o] x[r][k],   db[o] += sum_r d[r][o]
//   dz[r][k]  = (1 - x[r][k]^2) sum_o d[r][o] w[o][k]
// dz in float32, or (head_tanh_backward_bf16) rounded to the nearest bfloat16, ties to even.
void head_tanh_backward(const float* x, const float* d, const float* w, std::size_t rows, std::size_t width,
                        std::size_t outs, float* dw, float* db, float* dz);
void head_tanh_backward_bf16(const float* x, const float* d, const float* w, std::size_t rows, std::size_t width,
                             std::size_t outs, float* dw, float* db, std::uint16_t* dz);

}  // namespace starling::learn
