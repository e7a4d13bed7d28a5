#pragma once
/// \file portable_math.hpp
/// Deterministic log and sin/cos built only from IEEE-754 +, -, *, / and exact bit operations
/// (frexp, floor), so that their results are the same bits on every platform. glibc (native) and
/// musl (emscripten) may round std::log / std::sin / std::cos differently in the last ulp; the
/// random weights of the synthetic diffeomorphisms (3.36) and the Box-Muller normals behind them
/// are computed with these functions so they are bit-for-bit identical in native and wasm builds.
///
/// Accuracy (tested against std:: in tests/cpp/test_synthetic_random.cpp): portable_log within
/// 2 ulp for positive normal numbers; sin_cos_turns within 4e-16 absolute (measured 3.0e-16).
/// Requires floating-point contraction to be off (no FMA fusion), which holds for the project's
/// -std=c++17 builds (ISO mode: GCC/Clang use -ffp-contract=off resp. on-within-statement only for
/// explicit fma; x86-64 baseline and wasm have no fused multiply-add instruction anyway).
namespace lieshape {

/// Natural logarithm of a finite x > 0. Throws InvalidArgument otherwise.
/// x = m 2^e with m in [sqrt(1/2), sqrt(2)); log m = 2 atanh(z), z = (m-1)/(m+1), by its series
/// to z^25 (|z| <= 0.1716, truncation < 1e-20); e ln 2 with a two-part ln 2 (fdlibm's split).
double portable_log(double x);

struct SinCos {
  double sin;
  double cos;
};

/// sin(2 pi u) and cos(2 pi u) for finite u ("turns"). Reduces u exactly to its quadrant
/// (frac(u), then 4 frac(u) = q + f), evaluates the Taylor series of sin/cos at f pi/2 to degree
/// 23/22, and maps the quadrant by symmetry. Exactly 0 at multiples of 1/4 turn where it should be.
/// Throws InvalidArgument for non-finite u or |u| >= 2^52.
SinCos sin_cos_turns(double u);

}  // namespace lieshape
