// Machine probe: the ceilings the kernels are measured against in
// docs/performance.md.
//  - Peak double-precision multiply + add rate: register-resident loops of independent
//    multiplies and adds (6 multiply chains and 6 add chains, enough to cover the latencies),
//    packed SSE2 (2 doubles per instruction) and scalar. The build targets x86-64-v2 (SSE4.2,
//    no FMA, no AVX; docs/ARCHITECTURE.md), so a fused multiply-add is not available to the
//    kernels: the rate that matters is separate mul + add.
//  - Scalar division and square root throughput (independent chains): the force kernel does
//    one sqrt and four divisions per list entry (three in the minimum image, one for f/r),
//    which caps it well below the mul + add peak.
//  - Memory bandwidth: a STREAM-like triad a = b + s c and a read-only sum on arrays of
//    2^24 doubles (128 MiB each, far beyond any cache), bytes counted the STREAM way
//    (24 B per triad element, no write-allocate; 8 B per summed element).
// Each figure is the median of repeated runs, on 1 and 2 threads (std::thread, each thread
// on its own data), as a wall-time rate and as a CPU-time rate (each thread's work over its
// own CPU time, summed over threads: what the cores deliver while they run our code, with
// the time the scheduler gives to other processes taken out). The load average is printed
// with each line, since the machine is shared.
//
//   machine_probe [--repeats 7]
#include <emmintrin.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace {

volatile double g_one = 1.0, g_zero = 0.0, g_two = 2.0;  // runtime constants the compiler cannot fold

std::string loadavg() {
  std::ifstream in("/proc/loadavg");
  std::string a, b, c;
  in >> a >> b >> c;
  return a + " " + b + " " + c;
}

double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

double thread_cpu() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// Runs work(thread_index) on `threads` threads at once. Returns the wall time and each
// thread's own CPU time: on a shared machine the wall time includes the time the scheduler
// gave to other processes, the CPU time does not.
struct Timing {
  double wall = 0;
  std::vector<double> cpu;
};
Timing timed(int threads, const std::function<void(int)>& work) {
  std::vector<std::thread> pool;
  Timing t;
  t.cpu.assign(threads, 0.0);
  const double t0 = now();
  for (int k = 0; k < threads; ++k)
    pool.emplace_back([&, k] {
      const double c0 = thread_cpu();
      work(k);
      t.cpu[k] = thread_cpu() - c0;
    });
  for (auto& th : pool) th.join();
  t.wall = now() - t0;
  return t;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double sink = 0;  // keeps results alive
void consume(double x) {
  static std::mutex m;
  std::lock_guard<std::mutex> lock(m);
  sink += x;
}

// ---- compute ----

// 6 packed multiply chains (x *= 1) and 6 packed add chains (y += 0): 24 flops per iteration.
double packed_mul_add(long iters) {
  const __m128d m = _mm_set1_pd(g_one), a = _mm_set1_pd(g_zero);
  __m128d x0 = _mm_set1_pd(1.0), x1 = _mm_set1_pd(1.1), x2 = _mm_set1_pd(1.2), x3 = _mm_set1_pd(1.3),
          x4 = _mm_set1_pd(1.4), x5 = _mm_set1_pd(1.5);
  __m128d y0 = _mm_set1_pd(2.0), y1 = _mm_set1_pd(2.1), y2 = _mm_set1_pd(2.2), y3 = _mm_set1_pd(2.3),
          y4 = _mm_set1_pd(2.4), y5 = _mm_set1_pd(2.5);
  for (long i = 0; i < iters; ++i) {
    x0 = _mm_mul_pd(x0, m); y0 = _mm_add_pd(y0, a);
    x1 = _mm_mul_pd(x1, m); y1 = _mm_add_pd(y1, a);
    x2 = _mm_mul_pd(x2, m); y2 = _mm_add_pd(y2, a);
    x3 = _mm_mul_pd(x3, m); y3 = _mm_add_pd(y3, a);
    x4 = _mm_mul_pd(x4, m); y4 = _mm_add_pd(y4, a);
    x5 = _mm_mul_pd(x5, m); y5 = _mm_add_pd(y5, a);
    __asm__ volatile("" : "+x"(x0), "+x"(x1), "+x"(x2), "+x"(x3), "+x"(x4), "+x"(x5));
    __asm__ volatile("" : "+x"(y0), "+x"(y1), "+x"(y2), "+x"(y3), "+x"(y4), "+x"(y5));
  }
  __m128d s = _mm_add_pd(_mm_add_pd(_mm_add_pd(x0, x1), _mm_add_pd(x2, x3)), _mm_add_pd(x4, x5));
  s = _mm_add_pd(s, _mm_add_pd(_mm_add_pd(_mm_add_pd(y0, y1), _mm_add_pd(y2, y3)), _mm_add_pd(y4, y5)));
  double out[2];
  _mm_storeu_pd(out, s);
  return out[0] + out[1];
}

// The same with scalar instructions (mulsd / addsd): 12 flops per iteration.
double scalar_mul_add(long iters) {
  const __m128d m = _mm_set_sd(g_one), a = _mm_set_sd(g_zero);
  __m128d x0 = _mm_set_sd(1.0), x1 = _mm_set_sd(1.1), x2 = _mm_set_sd(1.2), x3 = _mm_set_sd(1.3),
          x4 = _mm_set_sd(1.4), x5 = _mm_set_sd(1.5);
  __m128d y0 = _mm_set_sd(2.0), y1 = _mm_set_sd(2.1), y2 = _mm_set_sd(2.2), y3 = _mm_set_sd(2.3),
          y4 = _mm_set_sd(2.4), y5 = _mm_set_sd(2.5);
  for (long i = 0; i < iters; ++i) {
    x0 = _mm_mul_sd(x0, m); y0 = _mm_add_sd(y0, a);
    x1 = _mm_mul_sd(x1, m); y1 = _mm_add_sd(y1, a);
    x2 = _mm_mul_sd(x2, m); y2 = _mm_add_sd(y2, a);
    x3 = _mm_mul_sd(x3, m); y3 = _mm_add_sd(y3, a);
    x4 = _mm_mul_sd(x4, m); y4 = _mm_add_sd(y4, a);
    x5 = _mm_mul_sd(x5, m); y5 = _mm_add_sd(y5, a);
    __asm__ volatile("" : "+x"(x0), "+x"(x1), "+x"(x2), "+x"(x3), "+x"(x4), "+x"(x5));
    __asm__ volatile("" : "+x"(y0), "+x"(y1), "+x"(y2), "+x"(y3), "+x"(y4), "+x"(y5));
  }
  return _mm_cvtsd_f64(x0) + _mm_cvtsd_f64(x1) + _mm_cvtsd_f64(x2) + _mm_cvtsd_f64(x3) + _mm_cvtsd_f64(x4) +
         _mm_cvtsd_f64(x5) + _mm_cvtsd_f64(y0) + _mm_cvtsd_f64(y1) + _mm_cvtsd_f64(y2) + _mm_cvtsd_f64(y3) +
         _mm_cvtsd_f64(y4) + _mm_cvtsd_f64(y5);
}

// 8 independent scalar division chains x <- 2 / x (values stay at 1, 2 or near): 8 divsd per iteration.
double scalar_div(long iters) {
  const __m128d c = _mm_set_sd(g_two);
  __m128d x[8];
  for (int k = 0; k < 8; ++k) x[k] = _mm_set_sd(1.0 + 0.1 * k);
  for (long i = 0; i < iters; ++i) {
    for (int k = 0; k < 8; ++k) x[k] = _mm_div_sd(c, x[k]);
    __asm__ volatile("" : "+x"(x[0]), "+x"(x[1]), "+x"(x[2]), "+x"(x[3]), "+x"(x[4]), "+x"(x[5]), "+x"(x[6]), "+x"(x[7]));
  }
  double s = 0;
  for (int k = 0; k < 8; ++k) s += _mm_cvtsd_f64(x[k]);
  return s;
}

// 8 independent scalar chains x <- sqrt(x) * 1 (mulsd hides in the sqrt's shadow): 8 sqrtsd per iteration.
double scalar_sqrt(long iters) {
  const __m128d m = _mm_set_sd(g_one);
  __m128d x[8];
  for (int k = 0; k < 8; ++k) x[k] = _mm_set_sd(1.5 + 0.1 * k);
  for (long i = 0; i < iters; ++i) {
    for (int k = 0; k < 8; ++k) x[k] = _mm_mul_sd(_mm_sqrt_sd(x[k], x[k]), m);
    __asm__ volatile("" : "+x"(x[0]), "+x"(x[1]), "+x"(x[2]), "+x"(x[3]), "+x"(x[4]), "+x"(x[5]), "+x"(x[6]), "+x"(x[7]));
  }
  double s = 0;
  for (int k = 0; k < 8; ++k) s += _mm_cvtsd_f64(x[k]);
  return s;
}

// The force kernel's mix per list entry: 4 divsd and 1 sqrtsd, as 8 independent groups
// (x <- 2 / x four times, y <- sqrt(y) * 1): on AMD Zen and Intel cores division and square
// root share one unit, so this is the ceiling a list entry of compute_forces_only can reach.
double force_mix(long iters) {
  const __m128d c = _mm_set_sd(g_two), m = _mm_set_sd(g_one);
  __m128d x[4], y[4];
  for (int k = 0; k < 4; ++k) { x[k] = _mm_set_sd(1.0 + 0.1 * k); y[k] = _mm_set_sd(1.5 + 0.1 * k); }
  for (long i = 0; i < iters; ++i) {
    for (int r = 0; r < 2; ++r)
      for (int k = 0; k < 4; ++k) x[k] = _mm_div_sd(c, x[k]);
    for (int k = 0; k < 4; ++k) x[k] = _mm_div_sd(c, _mm_div_sd(c, x[k]));
    for (int k = 0; k < 4; ++k) y[k] = _mm_mul_sd(_mm_sqrt_sd(y[k], y[k]), m);
    __asm__ volatile("" : "+x"(x[0]), "+x"(x[1]), "+x"(x[2]), "+x"(x[3]), "+x"(y[0]), "+x"(y[1]), "+x"(y[2]), "+x"(y[3]));
  }
  double s = 0;
  for (int k = 0; k < 4; ++k) s += _mm_cvtsd_f64(x[k]) + _mm_cvtsd_f64(y[k]);
  return s;
}

// ---- memory ----

struct Arrays {
  std::vector<double> a, b, c;
};

}  // namespace

int main(int argc, char** argv) {
  int repeats = 7;
  for (int i = 1; i < argc; ++i)
    if (std::string(argv[i]) == "--repeats" && i + 1 < argc) repeats = std::atoi(argv[++i]);
  std::printf("# Machine probe (median of %d runs)\n\n", repeats);
  std::printf("load average at start: %s\n\n", loadavg().c_str());
  std::printf("| probe | unit | 1 thread (wall) | 1 thread (CPU) | 2 threads (wall) | 2 threads (CPU) | 2 / 1 (wall) | load after |\n"
              "|---|---|---|---|---|---|---|---|\n");

  // Rates: "wall" = work / wall time, "CPU" = sum over threads of (thread's work / its CPU time).
  auto report = [&](const char* name, const char* unit, const std::vector<double> (&wall)[2],
                    const std::vector<double> (&cpu)[2]) {
    const double w1 = median(wall[0]), w2 = median(wall[1]), c1 = median(cpu[0]), c2 = median(cpu[1]);
    std::printf("| %s | %s | %.3g | %.3g | %.3g | %.3g | %.2f | %s |\n", name, unit, w1 * 1e-9, c1 * 1e-9, w2 * 1e-9,
                c2 * 1e-9, w2 / w1, loadavg().c_str());
    std::fflush(stdout);
  };
  auto probe = [&](const char* name, const char* unit, double ops_per_iter, long iters,
                   double (*kernel)(long)) {
    std::vector<double> wall[2], cpu[2];
    for (int threads = 1; threads <= 2; ++threads)
      for (int rep = 0; rep < repeats; ++rep) {
        const Timing t = timed(threads, [&](int) { consume(kernel(iters)); });
        const double per_thread = ops_per_iter * static_cast<double>(iters);
        wall[threads - 1].push_back(per_thread * threads / t.wall);
        double c = 0;
        for (double x : t.cpu) c += per_thread / x;
        cpu[threads - 1].push_back(c);
      }
    report(name, unit, wall, cpu);
  };
  probe("packed SSE2 mul + add (mulpd, addpd; 6 + 6 chains)", "Gflop/s", 24, 100'000'000, packed_mul_add);
  probe("scalar mul + add (mulsd, addsd; 6 + 6 chains)", "Gflop/s", 12, 100'000'000, scalar_mul_add);
  probe("scalar division (divsd, 8 chains)", "G div/s", 8, 25'000'000, scalar_div);
  probe("scalar square root (sqrtsd, 8 chains)", "G sqrt/s", 8, 25'000'000, scalar_sqrt);
  probe("force-entry mix: 4 divsd + 1 sqrtsd (4 groups)", "G entries/s", 4, 10'000'000, force_mix);

  // Memory: each thread owns a contiguous slice of the arrays and first-touches it.
  const std::size_t n = std::size_t{1} << 24;
  Arrays arr;
  arr.a.resize(n);
  arr.b.resize(n);
  arr.c.resize(n);
  for (std::size_t i = 0; i < n; ++i) { arr.a[i] = 0; arr.b[i] = 1.0 + 1e-9 * i; arr.c[i] = 2.0; }
  const double s = g_one * 0.5;
  auto bandwidth = [&](const char* name, double bytes_per_elem, const std::function<void(std::size_t, std::size_t)>& body) {
    std::vector<double> wall[2], cpu[2];
    for (int threads = 1; threads <= 2; ++threads)
      for (int rep = 0; rep < repeats; ++rep) {
        const Timing t = timed(threads, [&](int k) {
          const std::size_t lo = n * k / threads, hi = n * (k + 1) / threads;
          body(lo, hi);
        });
        wall[threads - 1].push_back(bytes_per_elem * static_cast<double>(n) / t.wall);
        double c = 0;
        for (double x : t.cpu) c += bytes_per_elem * static_cast<double>(n) / threads / x;
        cpu[threads - 1].push_back(c);
      }
    report(name, "GB/s", wall, cpu);
  };
  bandwidth("triad a = b + s c, 3 x 128 MiB (24 B / element)", 24, [&](std::size_t lo, std::size_t hi) {
    double* a = arr.a.data();
    const double* b = arr.b.data();
    const double* c = arr.c.data();
    for (std::size_t i = lo; i < hi; ++i) a[i] = b[i] + s * c[i];
    __asm__ volatile("" ::: "memory");
  });
  bandwidth("read-only sum of b, 128 MiB (8 B / element)", 8, [&](std::size_t lo, std::size_t hi) {
    const double* b = arr.b.data();
    __m128d s0 = _mm_setzero_pd(), s1 = _mm_setzero_pd(), s2 = _mm_setzero_pd(), s3 = _mm_setzero_pd();
    std::size_t i = lo;
    for (; i + 8 <= hi; i += 8) {
      s0 = _mm_add_pd(s0, _mm_loadu_pd(b + i));
      s1 = _mm_add_pd(s1, _mm_loadu_pd(b + i + 2));
      s2 = _mm_add_pd(s2, _mm_loadu_pd(b + i + 4));
      s3 = _mm_add_pd(s3, _mm_loadu_pd(b + i + 6));
    }
    double out[2];
    _mm_storeu_pd(out, _mm_add_pd(_mm_add_pd(s0, s1), _mm_add_pd(s2, s3)));
    double tail = 0;
    for (; i < hi; ++i) tail += b[i];
    consume(out[0] + out[1] + tail);
  });
  std::printf("\nload average at end: %s\n", loadavg().c_str());
  std::printf("(checksum %g)\n", sink + arr.a[n / 3]);
  return 0;
}
