#include "airet/testkit/timer.hpp"

#include <time.h>

namespace airet::testkit {
namespace {

double seconds(clockid_t clock) {
  timespec ts{};
  clock_gettime(clock, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

}  // namespace

// The CPU clocks are system calls, the wall clock is not: it is read last, so that a short
// interval timed on the wall clock does not include them.
void Timer::restart() {
  process0_ = seconds(CLOCK_PROCESS_CPUTIME_ID);
  thread0_ = seconds(CLOCK_THREAD_CPUTIME_ID);
  wall0_ = seconds(CLOCK_MONOTONIC);
}

double Timer::wall_s() const {
  return seconds(CLOCK_MONOTONIC) - wall0_;
}
double Timer::thread_cpu_s() const {
  return seconds(CLOCK_THREAD_CPUTIME_ID) - thread0_;
}
double Timer::process_cpu_s() const {
  return seconds(CLOCK_PROCESS_CPUTIME_ID) - process0_;
}

}  // namespace airet::testkit
