#pragma once
// CPT_PLUME_HOT marks the few loops that carry the model's cost (filament noise and motion,
// the wind solver). With GCC on x86-64 each gets clones for x86-64-v4 (AVX-512), x86-64-v3
// (AVX2) and the baseline, chosen once at load time by the CPU (GNU ifunc): the binary stays
// portable and a newer CPU runs the wider loops. The library is built with -ffp-contract=off
// (see CMakeLists.txt), so no clone fuses a multiply and an add: every clone computes the same
// IEEE operations in the same order and a seed gives the same bits on every x86-64 machine.
#if defined(CPT_PLUME_SIMD_CLONES) && CPT_PLUME_SIMD_CLONES && defined(__x86_64__) && \
    defined(__GNUC__) && !defined(__clang__)
#define CPT_PLUME_HOT __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#else
#define CPT_PLUME_HOT
#endif
