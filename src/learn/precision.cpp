// learn: --precision resolution and the CPU's bf16 units (cpuid / xgetbv).
#include "learn/precision.hpp"

#include "core/errors.hpp"

#if defined(__x86_64__) || defined(__i386__)
#include <cpuid.h>
#endif

#include <cstdint>

namespace starling::learn {

std::string_view to_string(Precision p) { return p == Precision::Bf16 ? "bf16" : "fp32"; }

CpuBf16 detect_cpu_bf16() {
  CpuBf16 out;
#if defined(__x86_64__) || defined(__i386__)
  unsigned a = 0, b = 0, c = 0, d = 0;
  if (__get_cpuid_max(0, nullptr) < 7) return out;
  __cpuid(1, a, b, c, d);
  if (!(c & (1u << 27))) return out;  // OSXSAVE: xgetbv is available
  std::uint32_t lo = 0, hi = 0;
  __asm__ volatile("xgetbv" : "=a"(lo), "=d"(hi) : "c"(0));
  const std::uint64_t xcr0 = (static_cast<std::uint64_t>(hi) << 32) | lo;
  const bool avx512_state = (xcr0 & 0xe6) == 0xe6;            // SSE, AVX, opmask, ZMM_Hi256, Hi16_ZMM
  const bool amx_state = (xcr0 & (3ull << 17)) == (3ull << 17);  // XTILECFG, XTILEDATA
  __cpuid_count(7, 0, a, b, c, d);
  const unsigned max_sub = a;
  out.amx_bf16 = amx_state && (d & (1u << 22));
  if (max_sub >= 1) {
    __cpuid_count(7, 1, a, b, c, d);
    out.avx512_bf16 = avx512_state && (a & (1u << 5));
  }
#endif
  return out;
}

ResolvedPrecision resolve_precision(std::string_view requested, const CpuBf16& cpu) {
  std::string units;
  if (cpu.amx_bf16) units = "AMX-BF16";
  if (cpu.avx512_bf16) units += units.empty() ? "AVX512-BF16" : ", AVX512-BF16";
  if (requested == "fp32") return {Precision::Fp32, "fp32 (asked for)"};
  if (requested == "bf16") {
    if (units.empty()) {
      throw InputError("--precision bf16: this CPU has neither AMX-BF16 nor AVX512-BF16, so bf16 would be emulated "
                       "(slower than fp32); use --precision fp32 or auto");
    }
    return {Precision::Bf16, "bf16 (asked for; the CPU has " + units + ")"};
  }
  if (requested == "auto") {
    if (units.empty()) return {Precision::Fp32, "fp32 (auto: the CPU has neither AMX-BF16 nor AVX512-BF16)"};
    return {Precision::Bf16, "bf16 (auto: the CPU has " + units + ")"};
  }
  throw InputError("--precision must be fp32, bf16 or auto, got '" + std::string(requested) + "'");
}

}  // namespace starling::learn
