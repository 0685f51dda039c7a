#pragma once
// The node's threads ask the kernel for a short time slice (docs/ros.md, "Measurements"): on
// Linux >= 6.12 (EEVDF scheduler) a SCHED_OTHER thread with a shorter requested slice gets an
// earlier virtual deadline, so that when it wakes (a request has arrived) it preempts a batch
// job rather than waiting for that job's slice to end; its share of the CPU is unchanged. Older
// kernels accept the request and ignore it. No privilege is needed. C++17, no ROS.
#include <string>

namespace airet::ros {

// Every SCHED_OTHER thread of this process (and the threads they start later) asks for
// `microseconds` (the kernel clamps it to 100 us .. 100 ms); a thread with another policy (made
// real-time with chrt, say) is left as it is. Returns "" or what failed (the node goes on).
std::string request_time_slice(double microseconds);

}  // namespace airet::ros
