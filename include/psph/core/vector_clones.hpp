#pragma once
// PSPH_VECTOR_CLONES marks a hot vectorised loop to be compiled twice: for the x86-64 baseline
// (SSE2, two double lanes) and for x86-64-v3 (AVX2 and FMA, four lanes). The dynamic loader picks
// the copy once, by the CPU it runs on (GCC's function multi-versioning), so the portable
// binary runs the wide loops where the CPU has them and still runs everywhere. On one machine
// every call and every rank uses the same copy, so a run is as reproducible as before; between a
// CPU with and one without AVX2 results differ by roundoff (lane order of the sums, FMA).
// docs/performance.md ("Vector clones") has the measurement. Other CPUs and compilers (Clang 14
// does not clone templates; it builds the sanitizer test binaries): one copy.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define PSPH_VECTOR_CLONES __attribute__((target_clones("arch=x86-64-v3", "default")))
#else
#define PSPH_VECTOR_CLONES
#endif
