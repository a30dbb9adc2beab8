#pragma once
// FFTW's buffers and plans for a real transform and its inverse, freed together (RAII).
#include <fftw3.h>

namespace bics::util {

struct FftwPair {
  double* real = nullptr;
  fftw_complex* half = nullptr;
  fftw_plan r2c = nullptr, c2r = nullptr;
  FftwPair() = default;
  FftwPair(const FftwPair&) = delete;
  FftwPair& operator=(const FftwPair&) = delete;
  ~FftwPair() {
    if (r2c) fftw_destroy_plan(r2c);
    if (c2r) fftw_destroy_plan(c2r);
    fftw_free(real);
    fftw_free(half);
  }
};

}  // namespace bics::util
