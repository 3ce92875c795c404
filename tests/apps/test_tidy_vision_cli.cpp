// corridor_push tidy --sensing vision as a process: the embedded room's
// three objects delivered with the rendered camera and the real perception
// in the loop (simulated time, lockstep), the log giving every object's
// sighting error at every look; a sensing tidy does not know, or a room the
// camera does not see whole, exits 2.
#include <gtest/gtest.h>

#include <regex>

#include "../pipeline/tidy_scene.hpp"
#include "process.hpp"

using namespace cp::test;

TEST(TidyVisionCli, ThreeObjectsAreDeliveredOnTheCameraAndEachSightingIsLogged) {
  const std::string dir = tempDir("tidy_vision");
  const std::string scene_file = writeTidyScene(dir, kVisionObjects);
  const auto r = run({"tidy", "--config", scene_file, "--sensing", "vision", "--no-push-outputs", "--out", dir + "/out"},
                     dir + "/log.txt");
  ASSERT_EQ(r.code, 0) << r.output;
  const nlohmann::json j = readJson(dir + "/out/summary.json");
  EXPECT_EQ(j["objects_total"], 3);
  EXPECT_EQ(j["objects_delivered"], 3);
  // One look before each plan: "the room seen at t=..., off the truth by:
  // box 0.000 m cushion 0.001 m crate 0.001 m".
  const std::regex look("the room seen at t=[0-9.]+ s, off the truth by:(.*)");
  const std::regex entry(" ([a-z]+) ([0-9.]+) m");
  int looks = 0;
  double worst = 0.0;
  for (std::sregex_iterator l(r.output.begin(), r.output.end(), look), end; l != end; ++l) {
    ++looks;
    const std::string objects = (*l)[1];
    EXPECT_EQ(objects.find("unseen"), std::string::npos) << objects;
    int n = 0;
    for (std::sregex_iterator e(objects.begin(), objects.end(), entry); e != end; ++e, ++n)
      worst = std::max(worst, std::stod((*e)[2]));
    EXPECT_EQ(n, 3) << objects;
  }
  std::printf("[measured] %d looks at the room, worst sighting error %.3f m\n", looks, worst);
  EXPECT_GE(looks, 3);
  EXPECT_LT(worst, 0.005);  // measured: 0.001 m
}

TEST(TidyVisionCli, BadSensingExitsTwoNamingIt) {
  const std::string dir = tempDir("tidy_sensing_bad");
  const std::string scene_file = writeTidyScene(dir, kVisionObjects);
  auto r = run({"tidy", "--config", scene_file, "--sensing", "telepathy", "--out", dir + "/o1"}, dir + "/log1.txt");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("--sensing: tidy senses noisy, perfect or vision (got 'telepathy')"), std::string::npos)
      << r.output;
  // The benchmark's 10 m room under the embedded scene's camera (about
  // 9 x 5 m of it in view): refused before any push.
  r = run({"tidy", "--benchmark", "box-delivery", "--sensing", "vision", "--out", dir + "/o2"}, dir + "/log2.txt");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("--sensing: vision: object 'box3' starts at (7.51, 4.16) outside the view of"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(r.output.find("tidy: push 0"), std::string::npos) << r.output;
}
