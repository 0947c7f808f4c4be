// The two figures behind the threshold above which the threads of the
// tree-parallel factorisation share a supernode (kSharedFlops in
// lsq/detail/cholmod/supernodal_numeric.cpp; bench/README.md, "Factorisation
// settings"): what an OpenMP barrier of the team costs, and how fast one
// thread's dgemm runs on update blocks of the sizes the reduced system's
// supernodes have (C -= A B^T, n x k times k x n, single-threaded BLAS as
// in the factorisation). Sharing a supernode costs four barriers; its work
// divided by the rate is what sharing can save.
//
// Usage: shared_supernode_cost [--threads N]     (default 2)
// Prints `barrier on N threads: T us` and one `dgemm n x k: R GFlop/s` line
// per size, medians of 7 and 5 repetitions. It measures the BLAS the
// program links and OpenMP, not lsq: the one BLAS routine it calls is
// declared here (the reference interface, as lsq/detail/blas.hpp declares
// it for the engine), and BLAS runs on one thread as base::set_blas_threads
// sets it for the factorisation.
#include "alidade/base/thread_policy.hpp"

#include <fmt/core.h>
#include <omp.h>

#include <algorithm>
#include <cstring>
#include <string>
#include <vector>

extern "C" void dgemm_(const char* transa, const char* transb, const int* m, const int* n,
                       const int* k, const double* alpha, const double* a, const int* lda,
                       const double* b, const int* ldb, const double* beta, double* c,
                       const int* ldc);

namespace {

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  return values[values.size() / 2];
}

double barrier_seconds(int threads) {
  constexpr int kBarriers = 100000;
  std::vector<double> per_barrier;
  for (int repeat = 0; repeat < 7; ++repeat) {
    const double start = omp_get_wtime();
#pragma omp parallel num_threads(threads)
    for (int i = 0; i < kBarriers; ++i) {
#pragma omp barrier
    }
    per_barrier.push_back((omp_get_wtime() - start) / kBarriers);
  }
  return median(per_barrier);
}

double dgemm_flops_per_second(int n, int k) {
  std::vector<double> a(static_cast<size_t>(n) * k, 0.5), b(a), c(static_cast<size_t>(n) * n, 0.0);
  const double alpha = -1, beta = 1, flops = 2.0 * n * n * k;
  const int calls = std::max(10, static_cast<int>(2e9 / flops));
  std::vector<double> rates;
  for (int repeat = 0; repeat < 5; ++repeat) {
    const double start = omp_get_wtime();
    for (int i = 0; i < calls; ++i)
      dgemm_("N", "T", &n, &n, &k, &alpha, a.data(), &n, b.data(), &n, &beta, c.data(), &n);
    rates.push_back(flops * calls / (omp_get_wtime() - start));
  }
  return median(rates);
}

}  // namespace

int main(int argc, char** argv) {
  int threads = 2;
  if (argc == 3 && !std::strcmp(argv[1], "--threads")) {
    threads = std::stoi(argv[2]);
  } else if (argc != 1) {
    fmt::print(stderr, "usage: {} [--threads N]\n", argv[0]);
    return 1;
  }
  alidade::base::set_blas_threads(1);
  fmt::print("barrier on {} threads: {:.2f} us\n", threads, 1e6 * barrier_seconds(threads));
  for (const auto& [n, k] : {std::pair{48, 24}, {96, 48}, {192, 96}, {384, 192}})
    fmt::print("dgemm {} x {}: {:.1f} GFlop/s\n", n, k, 1e-9 * dgemm_flops_per_second(n, k));
  return 0;
}
