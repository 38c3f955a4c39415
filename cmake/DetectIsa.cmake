# greenpack_detect_isa(<var>): x86-64-v3 (AVX2) if this machine runs it, else x86-64-v2, by
# compiling and running a probe. The build runs where it was built (scripts/build.sh builds
# from source), so this is safe; pass -DGREENPACK_ISA=x86-64-v2 for a binary to copy to older
# machines. The level changes speed only: -ffp-contract=off keeps the bits (kernels/core/lanes.hpp).
# x86-64-v4 (AVX-512) is not picked automatically: it works, but GCC 12's AVX-512 headers
# raise false -Wmaybe-uninitialized warnings wherever Eigen or std::experimental::simd inline
# them (docs/performance.md has its timings).
include(CheckCXXSourceRuns)

function(greenpack_detect_isa out)
  set(CMAKE_REQUIRED_FLAGS "-march=x86-64-v3")
  check_cxx_source_runs([=[
    int main() {
      __builtin_cpu_init();
      return (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") &&
              __builtin_cpu_supports("bmi2") && __builtin_cpu_supports("f16c")) ? 0 : 1;
    }]=] GREENPACK_RUNS_X86_64_V3)
  if(GREENPACK_RUNS_X86_64_V3)
    set(${out} x86-64-v3 PARENT_SCOPE)
  else()
    set(${out} x86-64-v2 PARENT_SCOPE)
  endif()
endfunction()
