// learn: the compute precision of the networks (--precision fp32|bf16|auto) and what the CPU
// offers (cpuid: AMX-BF16, AVX512-BF16), without LibTorch. bf16 runs every hidden layer's GEMM
// and tanh in bfloat16 on the matrix units; weights, gradients, optimiser state, the output
// heads, losses, GAE and every statistic stay float32 (docs/learning.md section 8).
#pragma once

#include <string>
#include <string_view>

namespace starling::learn {

enum class Precision { Fp32, Bf16 };
std::string_view to_string(Precision p);  // "fp32", "bf16"

struct CpuBf16 {
  bool amx_bf16 = false;     // CPUID.(7,0):EDX[22], with the OS saving the AMX tile state (XCR0[17:18])
  bool avx512_bf16 = false;  // CPUID.(7,1):EAX[5], with the OS saving the AVX-512 state (XCR0[5:7])
};
CpuBf16 detect_cpu_bf16();

// What --precision resolved to and why, for the run row (runs.precision): e.g.
// "bf16 (auto: the CPU has AMX-BF16, AVX512-BF16)", "fp32 (auto: the CPU has neither AMX-BF16 nor
// AVX512-BF16)", "bf16 (asked for)".
struct ResolvedPrecision {
  Precision precision = Precision::Fp32;
  std::string record;
};
// requested: fp32, bf16 or auto (InputError otherwise). bf16 asked for on a CPU with neither unit
// is an InputError too (it would run, emulated, several times slower than fp32).
ResolvedPrecision resolve_precision(std::string_view requested, const CpuBf16& cpu = detect_cpu_bf16());

}  // namespace starling::learn
