// The CPU state that other code (software rendering above all) leaves behind on a thread.
#pragma once

namespace agewalk {

// Under the software rasteriser (llvmpipe), rendering runs JIT-compiled AVX code on the calling thread and
// may leave the upper halves of the vector registers dirty. Code built for the x86-64 baseline (SSE2: the
// walker, the analysis, VTK's and Qt's own code) then pays a transition penalty on its vector instructions
// until the thread is next switched out: measured in the desktop app, a subject's re-run right after a
// panel's render took 5.9 ms instead of 2.5. VZEROUPPER clears that state; every VTK render of viz ends
// with it, and a subject's run starts with it.
inline void clear_upper_vector_state() {
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
  static const bool avx = __builtin_cpu_supports("avx");
  // The vector registers are declared clobbered: code built with AVX must not keep values across it.
  if (avx)
    __asm__ volatile("vzeroupper" ::: "memory", "xmm0", "xmm1", "xmm2", "xmm3", "xmm4", "xmm5", "xmm6", "xmm7", "xmm8",
                     "xmm9", "xmm10", "xmm11", "xmm12", "xmm13", "xmm14", "xmm15");
#endif
}

}  // namespace agewalk
