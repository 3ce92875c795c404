// corridor_push tidy as a process: exit 1 naming the undelivered object,
// the room's summary.json and tidy.csv, bad options and keys (exit 2), and
// the Box-Delivery benchmark's generated room.
#include <gtest/gtest.h>

#include "../pipeline/tidy_scene.hpp"
#include "process.hpp"

using namespace cp::test;

TEST(TidyCli, AWalledInObjectExitsOneNamingIt) {
  const std::string dir = tempDir("tidy_pocket");
  const std::string scene_file = writeTidyScene(dir, kPocketObjects, writePocketMap(dir));
  const auto r = run({"tidy", "--config", scene_file, "--out", dir + "/out"}, dir + "/log.txt");
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("not delivered: walled_in_tin"), std::string::npos) << r.output;
  const nlohmann::json j = readJson(dir + "/out/summary.json");
  EXPECT_EQ(j["objects_total"], 2);
  EXPECT_EQ(j["objects_delivered"], 1);
  ASSERT_EQ(j["delivery_times_s"].size(), 2u);
  EXPECT_TRUE(j["delivery_times_s"][0].is_number());
  EXPECT_TRUE(j["delivery_times_s"][1].is_null());
  EXPECT_GT(j["robot_path_m"].get<double>(), 0.5);
  EXPECT_GT(j["effort"].get<double>(), 0.0);
  EXPECT_LT(j["effort"].get<double>(), 1.0);
  const std::string csv = readFile(dir + "/out/tidy.csv");
  EXPECT_NE(csv.find("\nbox,1,1,0,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\nwalled_in_tin,2,0,-1,"), std::string::npos) << csv;
  // The delivered box's own push outputs.
  EXPECT_TRUE(std::filesystem::exists(dir + "/out/push_0_box/telemetry.csv"));
}

TEST(TidyCli, BadOptionsAndKeysExitTwoNamingThem) {
  const std::string dir = tempDir("tidy_bad");
  const std::string scene_file = writeTidyScene(dir, "objects:\n  - {tag: 2, goal: [1.0, 1.0], stat: [1, 1]}\n");
  auto r = run({"tidy", "--config", scene_file, "--out", dir + "/o1"}, dir + "/log1.txt");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("objects[0].stat"), std::string::npos) << r.output;
  r = run({"tidy", "--config", scene_file, "--layout", "divider", "--out", dir + "/o2"}, dir + "/log2.txt");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("--layout: only with --benchmark"), std::string::npos) << r.output;
  r = run({"tidy", "--benchmark", "box-delivery", "--layout", "pillars", "--out", dir + "/o3"}, dir + "/log3.txt");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("--layout: must be empty, small_columns, large_columns or divider (got 'pillars')"),
            std::string::npos)
      << r.output;
  r = run({"tidy", "--benchmark", "box-pushing", "--out", dir + "/o4"}, dir + "/log4.txt");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("--benchmark: must be box-delivery (got 'box-pushing')"), std::string::npos) << r.output;
}

// Seed 2: under 1 s of CPU (some rooms hold a push whose relocation costs
// the skill 14 ms a tick: seed 3 takes 24 s).
TEST(TidyCli, TheBenchmarkRunsItsGeneratedRoom) {
  const std::string dir = tempDir("tidy_bench");
  const auto r = run({"tidy", "--benchmark", "box-delivery", "--layout", "empty", "--seed", "2", "--no-push-outputs",
                      "--out", dir + "/out"},
                     dir + "/log.txt");
  EXPECT_TRUE(r.code == 0 || r.code == 1) << r.output;
  const nlohmann::json j = readJson(dir + "/out/summary.json");
  EXPECT_EQ(j["objects_total"], 10);
  EXPECT_EQ(j["objects"].size(), 10u);
  EXPECT_EQ(r.code == 0, j["objects_delivered"] == 10);
  // Delivered boxes are taken away: the receptacle (8.5..10 x 3.5..5 m) holds them.
  for (const auto& o : j["objects"]) {
    if (!o["delivered"].get<bool>()) continue;
    EXPECT_GT(o["final_position"][0].get<double>(), 8.5) << o.dump();
    EXPECT_GT(o["final_position"][1].get<double>(), 3.5) << o.dump();
  }
  EXPECT_FALSE(std::filesystem::exists(dir + "/out/push_0_box0"));
}
