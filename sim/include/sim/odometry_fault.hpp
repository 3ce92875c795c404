#pragma once
// Fault injection for the simulated Robotino's odometry (sim-server
// --odometry-fault): a RobotBackend that passes everything through to the
// real one, except that from `after` seconds after the first motion command
// its odometry is wrong in one way:
//
//  - jump: the pose reads 10 m further along x, and stays so (an odometry
//    reset or relocated; 200 m/s implied between two 20 Hz polls);
//  - freeze: every read returns the sample of the moment the fault began
//    (pose, velocities and seq), however the robot moves;
//  - backwards: the seq counts down by one per read, the pose is true.
//
// Counted from the first motion command, the fault lands mid-push whenever
// the client starts, on a loaded machine as on an idle one.
#include <array>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "sim/robotino_server.hpp"

namespace cp::sim {

enum class OdometryFault { None, Jump, Freeze, Backwards };

/// "none", "jump", "freeze", "backwards"; cp::InputError naming `option` otherwise.
OdometryFault parseOdometryFault(const std::string& text, const std::string& option);
const char* toString(OdometryFault f);

class OdometryFaultBackend : public RobotBackend {
 public:
  /// `inner` must outlive this. `after`: s from the first non-zero command.
  OdometryFaultBackend(RobotBackend& inner, OdometryFault fault, double after);

  void setVelocity(const cp::Twist2& robot_frame) override;
  std::array<double, 7> odometry() override;
  bool bumper() override { return inner_.bumper(); }
  std::vector<double> distances() override { return inner_.distances(); }
  std::vector<unsigned char> cameraJpeg() override { return inner_.cameraJpeg(); }
  std::vector<unsigned char> overheadJpeg() override { return inner_.overheadJpeg(); }
  std::optional<double> simTime() override { return inner_.simTime(); }
  std::optional<MoverTruth> moverTruth() override { return inner_.moverTruth(); }
  std::optional<std::vector<ObjectTruth>> objectTruth() override { return inner_.objectTruth(); }
  bool hasOnboardCamera() override { return inner_.hasOnboardCamera(); }
  bool hasOverheadCamera() override { return inner_.hasOverheadCamera(); }

  /// True once the fault is in force (after the first read past its start).
  bool active() const;

  static constexpr double kJump = 10.0;  ///< m added to x by the jump fault

 private:
  RobotBackend& inner_;
  const OdometryFault fault_;
  const double after_;
  mutable std::mutex mutex_;
  double first_motion_ = -1.0;  // monotonic s of the first non-zero command; < 0: none yet
  std::optional<std::array<double, 7>> frozen_;  // the sample at the fault's start
  double seq_ = 0.0;                             // the next seq the backwards fault reports
  bool active_ = false;
};

}  // namespace cp::sim
