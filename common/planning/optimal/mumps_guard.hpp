#pragma once
// Thread safety of Ipopt's linear solver. Debian 12's MUMPS 5.5 (sequential) keeps factorisation state in
// Fortran module variables (DMUMPS_LOAD): two factorisations running at once in one process crash (measured
// here: SIGSEGV in dmumps_load_update with two parallel OPM starts). Ipopt ≥ 3.14 serialises its MUMPS calls
// with a mutex; 3.11 does not. This library therefore defines `dmumps_c` itself — the executable's definition
// interposes the one libipopt would bind to — and forwards every call, under one process-wide mutex, to the
// real MUMPS (dlsym RTLD_NEXT). Function, Jacobian and Hessian evaluations of parallel starts still overlap.
namespace gnc::planning::optimal {

// True when the real dmumps_c was found behind the guard (call once before solving; cheap afterwards).
bool mumps_guard_active();

// Process-wide totals since start (profiling): calls, seconds inside MUMPS, seconds spent waiting for the guard.
struct MumpsStats {
  long long calls = 0;
  double busy_s = 0.0, wait_s = 0.0;
};
MumpsStats mumps_stats();

}  // namespace gnc::planning::optimal
