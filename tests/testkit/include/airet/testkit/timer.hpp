#pragma once
// The one timer of Airet's benchmarks and measurements: wall time, this thread's CPU time and the
// process's CPU time since it was started. On a shared machine the CPU times are the robust ones
// (wall time mostly measures the other processes).
namespace airet::testkit {

class Timer {
 public:
  Timer() { restart(); }
  void restart();

  [[nodiscard]] double wall_s() const;
  [[nodiscard]] double thread_cpu_s() const;
  [[nodiscard]] double process_cpu_s() const;
  [[nodiscard]] double wall_ms() const { return 1e3 * wall_s(); }
  [[nodiscard]] double wall_us() const { return 1e6 * wall_s(); }
  [[nodiscard]] double process_cpu_ms() const { return 1e3 * process_cpu_s(); }

 private:
  double wall0_ = 0, thread0_ = 0, process0_ = 0;
};

}  // namespace airet::testkit
