#include "pipeline/tidy_sim_world.hpp"

#include "pipeline/sim_scene.hpp"

namespace cp::pipeline {

SimTidyWorld::SimTidyWorld(const TidyRoom& room, const sim::WorldParams& params, std::uint64_t seed)
    : world_(makeTidyWorld(room, params, seed)) {}

double SimTidyWorld::time() const { return world_->time(); }
int SimTidyWorld::objectCount() const { return world_->objectCount(); }
double SimTidyWorld::objectRadius(int i) const { return world_->objectRadius(i); }
Vec2 SimTidyWorld::objectCentre(int i) const { return world_->objectCentre(i); }
double SimTidyWorld::objectPath(int i) const { return world_->objectPath(i); }
bool SimTidyWorld::objectRemoved(int i) const { return world_->objectRemoved(i); }
void SimTidyWorld::removeObject(int i) { world_->removeObject(i); }
void SimTidyWorld::setPushedObject(int i) { world_->setPushedObject(i); }
Pose2 SimTidyWorld::robotPose() const { return world_->robotPose(); }
double SimTidyWorld::robotPath() const { return world_->robotPath(); }
std::unique_ptr<robot_io::Driver> SimTidyWorld::driver() { return worldDriver(*world_); }

}  // namespace cp::pipeline
