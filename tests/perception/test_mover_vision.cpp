// Seeing movers without tags in the simulator's overhead camera
// (sim::OverheadRenderer: a person as shoulders and a head, no tag): the
// detector's disc on the floor for people around the camera, nothing for the
// robot and the object, and the tracker's velocity of a person walking
// across the view, frame by frame on the simulated clock.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>

#include "core/camera_info.hpp"
#include "core/errors.hpp"
#include "perception/mover_detector.hpp"
#include "perception/mover_params.hpp"
#include "perception/mover_tracker.hpp"
#include "sim/object_set.hpp"
#include "sim/overhead_renderer.hpp"
#include "sim/world.hpp"

namespace cp::perception {
namespace {

/// eval's vision camera: data/camera_overhead.yaml (1280x720, ~100 deg), 2.2 m
/// straight above the origin; the robot and a box beside the nadir.
struct Rig {
  CameraIntrinsics intr = loadCameraIntrinsics(std::string(CP_SOURCE_DIR) + "/data/camera_overhead.yaml");
  Eigen::Isometry3d T_wc = sim::OverheadRenderer::lookDownFrom(0.0, 0.0, 2.2);
  sim::ObjectSpec box = sim::loadObjectSet(std::string(CP_SOURCE_DIR) + "/data/objects.yaml").at(1);  // large_box
  sim::OverheadRenderer renderer{intr, T_wc, sim::RenderScene{}, sim::RenderParams{}};
  CameraModel camera{intr};
  MoverVisionParams params;
  Pose2 robot{-0.9, 0.25, 0.0};
  Pose2 object{-0.45, 0.25, 0.0};

  sim::World world() const { return sim::World(sim::WorldParams{}, box, nullptr, robot, object, 1); }
  std::vector<KnownBody> known(const sim::World& w) const {
    return {{w.robotPose().position(), 0.23, 0.30}, {w.objectCentre(), w.objectRadius(), box.height}};
  }
};

sim::MoverSpec person(const Vec2& at, double radius, const Vec2& towards, double speed) {
  sim::MoverSpec m;
  m.radius = radius;
  m.start = at;
  sim::MoverWaypoint w;
  w.position = towards;
  w.speed = speed;
  m.route = {w};
  return m;
}

TEST(MoverDetector, APersonIsOneDiscAtTheirPlaceAndTheRobotAndTheObjectAreNone) {
  Rig rig;
  MoverDetector detector(rig.camera, rig.T_wc, rig.params);
  detector.setBackground(rig.renderer.renderBackground());
  {
    // The robot and the object alone: no mover (their masks hold them).
    sim::World w = rig.world();
    EXPECT_TRUE(detector.detect(rig.renderer.render(w), rig.known(w)).empty());
    // Without their masks they are foreground: the masks are what removes them.
    EXPECT_GE(detector.detect(rig.renderer.render(w), {}).size(), 1u);
  }
  // People at several places and headings (walking across the bearing from
  // the nadir, along it, diagonally), 0.2-0.3 m, near and far from the nadir.
  struct Case {
    Vec2 at;
    double radius;
    Vec2 heading;
  };
  const Case cases[] = {{{1.0, -0.5}, 0.25, {0, 1}},  {{1.2, 0.4}, 0.22, {1, 0}},   {{0.4, -0.9}, 0.28, {1, 1}},
                        {{-1.5, -0.6}, 0.25, {0, -1}}, {{1.8, -0.2}, 0.20, {-1, 0}}, {{0.1, 0.9}, 0.30, {1, 0}}};
  double worst_with = 0.0, worst_r_with = 0.0, worst_without = 0.0, detect_ms = 0.0;
  for (const Case& c : cases) {
    sim::World w = rig.world();
    w.addMover(person(c.at, c.radius, c.at + 3.0 * c.heading.normalized(), 1.0));
    const cv::Mat frame = rig.renderer.render(w);
    const auto t0 = std::chrono::steady_clock::now();
    const std::vector<MoverBlob> blobs = detector.detect(frame, rig.known(w));
    detect_ms += 1e3 * std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / 6.0;
    ASSERT_EQ(blobs.size(), 1u) << "person at " << c.at.transpose();
    const sim::MoverState truth = w.movers().at(0);
    const Vec2 heading(std::cos(truth.heading), std::sin(truth.heading));
    const auto disc = moverDisc(blobs[0], detector.cameraCentre(), heading, rig.params);
    ASSERT_TRUE(disc.has_value());
    const double e_with = (disc->first - truth.position).norm(), r_with = std::abs(disc->second - truth.radius);
    const double e_without = (blobs[0].position - truth.position).norm();
    std::printf("person at (%+.2f, %+.2f) r %.2f: with heading %.3f m (r %.3f), as a disc %.3f m (r %.3f)\n",
                c.at.x(), c.at.y(), c.radius, e_with, disc->second, e_without, blobs[0].radius);
    worst_with = std::max(worst_with, e_with);
    worst_r_with = std::max(worst_r_with, r_with);
    worst_without = std::max(worst_without, e_without);
    EXPECT_LT(e_with, 0.05) << c.at.transpose();
    EXPECT_LT(r_with, 0.05) << c.at.transpose();
    // Heading unknown (a person standing since the start): the shape's
    // orientation is a guess, the centre off by at most its depth difference.
    EXPECT_LT(e_without, 0.45 * c.radius + 0.05) << c.at.transpose();
  }
  std::printf("worst: %.3f m, radius %.3f m with the heading; %.3f m as a disc; detect %.2f ms per frame\n",
              worst_with, worst_r_with, worst_without, detect_ms);
}

TEST(MoverTracker, AWalkingPersonsVelocityOverFramesAndNoTrackForNoise) {
  Rig rig;
  MoverDetector detector(rig.camera, rig.T_wc, rig.params);
  detector.setBackground(rig.renderer.renderBackground());
  MoverTracker tracker(rig.params);
  sim::World w = rig.world();
  // Across the view, 1.1 m/s, 1.0 m from the nadir.
  w.addMover(person({1.0, -1.2}, 0.25, {1.0, 1.5}, 1.1));
  const double dt = 0.1;  // a 10 Hz camera
  int frames_seen = 0;
  double worst_speed_error = 0.0, worst_position_error = 0.0;
  for (int k = 0; k < 22; ++k) {
    tracker.update(detector.detect(rig.renderer.render(w), rig.known(w)), w.time(), detector.cameraCentre());
    const std::vector<MovingObstacle> movers = tracker.movers();
    const sim::MoverState truth = w.movers().at(0);
    if (k < static_cast<int>(rig.params.confirm_frames) - 1) {
      EXPECT_TRUE(movers.empty()) << "confirmed after " << k + 1 << " frames";
    } else {
      ASSERT_EQ(movers.size(), 1u) << "frame " << k;
      ++frames_seen;
      EXPECT_DOUBLE_EQ(movers[0].stamp, w.time());
      const double e = (movers[0].position - truth.position).norm();
      worst_position_error = std::max(worst_position_error, e);
      EXPECT_LT(e, 0.10) << "frame " << k;
      if (k >= 8) {  // after 0.8 s of frames
        const double ev = (movers[0].velocity - truth.velocity).norm();
        worst_speed_error = std::max(worst_speed_error, ev);
        EXPECT_LT(ev, 0.25) << "frame " << k << ": " << movers[0].velocity.transpose() << " vs "
                            << truth.velocity.transpose();
      }
    }
    w.step(dt);
  }
  std::printf("tracked %d frames: worst position error %.3f m, worst velocity error %.3f m/s (after 0.8 s)\n",
              frames_seen, worst_position_error, worst_speed_error);
  EXPECT_EQ(tracker.trackCount(), 1u);
}

TEST(MoverDetector, ALearnedBackgroundShowsNoGhostOfTheRobotOrTheObjectWhereTheyStarted) {
  // `run` has no background image: the detector learns one from the frames,
  // never from the cells the robot and the object cover.
  Rig rig;
  MoverDetector detector(rig.camera, rig.T_wc, rig.params);
  const sim::World start = rig.world();
  const cv::Mat first = rig.renderer.render(start);
  const std::vector<KnownBody> known_first = rig.known(start);
  detector.learn(first, 0.0, known_first);
  EXPECT_TRUE(detector.detect(rig.renderer.render(start), rig.known(start)).empty());
  // Both have moved on 0.8 m: where they stood is floor the detector has not
  // seen yet (no blob), and the next frame learns it.
  rig.robot = Pose2{-0.1, 0.25, 0.0};
  rig.object = Pose2{0.35, 0.25, 0.0};
  const sim::World moved = rig.world();
  EXPECT_TRUE(detector.detect(rig.renderer.render(moved), rig.known(moved)).empty());
  detector.learn(rig.renderer.render(moved), 0.1, rig.known(moved));
  // A person walking in is seen against the learned floor.
  sim::World with_person = rig.world();
  with_person.addMover(person({1.2, -0.6}, 0.25, {1.2, 2.0}, 1.0));
  const std::vector<MoverBlob> blobs = detector.detect(rig.renderer.render(with_person), rig.known(with_person));
  ASSERT_EQ(blobs.size(), 1u);
  EXPECT_LT((blobs[0].position - with_person.movers()[0].position).norm(), 0.15);
  // Learned without the known bodies' masks, their start would stay a ghost.
  MoverDetector naive(rig.camera, rig.T_wc, rig.params);
  naive.learn(first, 0.0, {});
  EXPECT_GE(naive.detect(rig.renderer.render(moved), rig.known(moved)).size(), 1u);
}

TEST(MoverParams, DeclaredRangesAreEnforcedAndTheFormatsTableIsTheDeclarations) {
  for (const MoverParamDecl& d : moverParamDecls()) {
    if (!std::holds_alternative<double MoverVisionParams::*>(d.member)) continue;
    YAML::Node n;
    n[d.key] = d.hi + 1.0;
    try {
      loadMoverVisionParams(YamlReader(n, "scene.yaml", "perception.movers"));
      ADD_FAILURE() << d.key << " accepted " << d.hi + 1.0;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(std::string("perception.movers.") + d.key), std::string::npos) << e.what();
    }
  }
  const std::string path = std::string(CP_SOURCE_DIR) + "/docs/formats.md";
  std::ifstream in(path);
  const std::string formats((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string begin = "<!-- mover vision parameters: generated by moverParamsMarkdownTable -->\n";
  const std::size_t b = formats.find(begin);
  const std::size_t e = formats.find("<!-- end of mover vision parameters -->", b);
  if (b == std::string::npos || e == std::string::npos) std::ofstream(std::string(CP_BINARY_DIR) + "/mover_params_table.md") << moverParamsMarkdownTable();
  ASSERT_NE(b, std::string::npos) << path << " has no line " << begin;
  ASSERT_NE(e, std::string::npos);
  if (formats.substr(b + begin.size(), e - b - begin.size()) != moverParamsMarkdownTable()) {
    const std::string out = std::string(CP_BINARY_DIR) + "/mover_params_table.md";
    std::ofstream(out) << moverParamsMarkdownTable();
    ADD_FAILURE() << path << ": the mover vision table differs from the declarations; the generated table is in " << out;
  }
}

}  // namespace
}  // namespace cp::perception
