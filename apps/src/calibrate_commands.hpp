#pragma once
// `corridor_push calibrate intrinsics|floor|on-robot`: the options of each
// (registered in cmd_calibrate.cpp) and the function that runs it (one file
// each, cmd_calibrate_*.cpp). The calibration itself, the frame loop and the
// live views' odometry loop live in calib/.
#include <string>
#include <vector>

#include "calib/floor_calibration.hpp"
#include "calib/frame_feed.hpp"
#include "calib/intrinsics.hpp"
#include "calib/on_robot_calibration.hpp"
#include "common_options.hpp"

namespace cp::app {

struct IntrinsicsOptions {
  CommonOptions common;
  calib::FrameFeed source;
  std::string board = "9x6";
  std::string board_type = "chessboard";
  double square = 0.025;
  double marker = 0.0;
  std::string dictionary = "DICT_5X5_100";
  std::string name = "camera";
  int views = 25;  // video / camera: stop once this many informative views are taken
  calib::IntrinsicsParams params;
};

struct FloorOptions {
  CommonOptions common;
  calib::FrameFeed source;
  std::string intrinsics;
  calib::FloorCalibParams params;
};

struct OnRobotOptions {
  CommonOptions common;
  std::string intrinsics;
  std::vector<std::string> views;  // IMAGE:x,y,yaw
  // Live: frames from a camera, robot poses from the robot's odometry.
  std::string camera;
  std::string robot_url;
  std::string odometry_origin = "0,0,0";  // x,y,yaw: the world pose of the odometry frame
  int live_views = 3;
  double settle = 1.0;    // s the odometry must stand still before a view is taken
  double timeout = 600.0; // s for all live views
  calib::OnRobotParams params;
};

int runCalibrateIntrinsics(const IntrinsicsOptions& o);
int runCalibrateFloor(FloorOptions o);
int runCalibrateOnRobot(const OnRobotOptions& o);

}  // namespace cp::app
