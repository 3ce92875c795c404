// core's camera_info reader (ROS camera_info and OpenCV FileStorage YAML).
#include "core/camera_info.hpp"
#include "fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = cp::fuzz::writeScratch("camera.yaml", {reinterpret_cast<const char*>(data), size});
  cp::fuzz::expectOnlyInputErrors("loadCameraIntrinsics", [&] {
    const cp::CameraIntrinsics cam = cp::loadCameraIntrinsics(file);
    // An accepted camera must be usable: a positive size (frames are checked against it).
    if (cam.width <= 0 || cam.height <= 0) {
      std::fprintf(stderr, "FINDING: accepted a %dx%d camera\n", cam.width, cam.height);
      std::abort();
    }
  });
  return 0;
}
