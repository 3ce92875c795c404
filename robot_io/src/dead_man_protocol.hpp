#pragma once
// The few bytes between DeadManSwitch and its supervisor process
// (tools/deadman_main.cpp), over a socket pair: the supervisor says "ready"
// once it watches, then a heartbeat line every heartbeat period carrying its
// monotonic clock (the parent's clock too: one machine, CLOCK_MONOTONIC), so
// that the parent can tell a supervisor that died (its end closes) or was
// stopped (the beats stop) within one control tick; the parent says "disarm"
// before a clean exit. Anything else, in particular the socket closing
// without "disarm", means the parent is gone and the robot must get zeros.
// Private to robot_io.
namespace cp::robot_io::deadman {

/// The supervisor's end of the socket pair, as passed with --fd.
constexpr int kChildFd = 3;
constexpr const char* kReady = "ready\n";
constexpr const char* kDisarm = "disarm\n";
/// A heartbeat: this prefix, the supervisor's monotonic seconds (%.6f), '\n'.
constexpr const char* kBeat = "beat ";

}  // namespace cp::robot_io::deadman
