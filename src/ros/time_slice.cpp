#include "time_slice.hpp"

#include <sched.h>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <filesystem>

namespace airet::ros {

namespace {

// struct sched_attr of the kernel's uapi (linux/sched/types.h), up to sched_period.
struct SchedAttr {
  std::uint32_t size;
  std::uint32_t sched_policy;
  std::uint64_t sched_flags;
  std::int32_t sched_nice;
  std::uint32_t sched_priority;
  std::uint64_t sched_runtime;  // SCHED_OTHER on EEVDF: the requested slice, ns
  std::uint64_t sched_deadline;
  std::uint64_t sched_period;
};

}  // namespace

std::string request_time_slice(double microseconds) {
#ifdef SYS_sched_setattr
  SchedAttr attr{};
  attr.size = sizeof attr;
  attr.sched_policy = 0;  // SCHED_OTHER
  attr.sched_runtime = static_cast<std::uint64_t>(microseconds * 1000.0);
  std::error_code ec;
  std::string failed;
  for (const auto& task : std::filesystem::directory_iterator("/proc/self/task", ec)) {
    const auto tid = std::stoi(task.path().filename().string());
    // A thread someone made real-time (chrt) or idle/batch keeps its policy.
    if (::sched_getscheduler(tid) != SCHED_OTHER) continue;
    errno = 0;
    const int nice = ::getpriority(PRIO_PROCESS, static_cast<id_t>(tid));  // kept as it is
    attr.sched_nice = errno == 0 ? nice : 0;
    if (::syscall(SYS_sched_setattr, tid, &attr, 0U) != 0 && failed.empty())
      failed = std::string("sched_setattr: ") + std::strerror(errno);
  }
  if (ec) return "/proc/self/task: " + ec.message();
  return failed;
#else
  (void)microseconds;
  return "sched_setattr is not available";
#endif
}

}  // namespace airet::ros
