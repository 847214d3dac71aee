#include "servowalk/app/visual_world.hpp"

namespace servowalk::app {

perception::TaggedTargetSpec VisualWorld::targetSpec(const Target& target) {
  perception::TaggedTargetSpec spec;
  spec.tag_id = target.tag_id;
  spec.tag_size_m = target.tag_size;
  spec.border_m = target.border;
  spec.X_world_target = target.X_world_target;
  return spec;
}

VisualWorld::VisualWorld(const Visual& visual, const model::RobotModule& module,
                         sim::Simulation& simulation, const std::string& out_dir)
    : visual_(visual),
      camera_(vision::PinholeCamera::fromSpec(module.camera)),
      camera_id_(perception::findCamera(simulation, sim::kHeadCameraName)),
      body_(simulation, targetSpec(visual.target).name) {
  const perception::TaggedTargetSpec spec = targetSpec(visual.target);
  if (visual.perception.backend == PerceptionBackend::kImage) {
    perception::ImagePerceptionOptions options = visual.perception.image;
    if (!out_dir.empty()) {
      options.frame_dir = out_dir + "/frames";
      options.log_path = out_dir + "/perception.csv";
    }
    image_ = std::make_unique<perception::ImagePerception>(simulation, spec, camera_, options);
  } else {
    ground_truth_ = std::make_unique<perception::GroundTruthPerception>(
        simulation, spec.name, camera_, visual.perception.ground_truth);
  }
}

VisualWorld::~VisualWorld() = default;

const vision::TargetObservation& VisualWorld::observe(sim::Simulation& simulation) {
  return ground_truth_ ? ground_truth_->update(simulation) : image_->update(simulation);
}

void VisualWorld::moveTarget(double t, sim::Simulation& simulation) const {
  model::SE3 X = visual_.target.poseAt(t);
  if (visual_.target.hidden && visual_.target.hidden->contains(t)) {
    X.p = Eigen::Vector3d(Target::kHiddenX, 0.0, X.p.z());
  }
  body_.setPose(simulation, X);
}

model::SE3 VisualWorld::cameraPose(const sim::Simulation& simulation) const {
  return perception::opticalCameraPose(simulation, camera_id_);
}

vision::TargetObservation VisualWorld::project(const model::SE3& X_world_camera,
                                               const model::SE3& X_world_target, double t) const {
  return perception::projectTarget(X_world_camera.inverse() * X_world_target, camera_, t);
}

bool VisualWorld::hasDelivered() const {
  return ground_truth_ ? ground_truth_->schedule().hasDelivered()
                       : image_->schedule().hasDelivered();
}

std::int64_t VisualWorld::captures() const {
  return ground_truth_ ? ground_truth_->schedule().captures() : image_->stats().frames;
}

std::optional<perception::ImagePerceptionStats> VisualWorld::imageStats() const {
  if (!image_) {
    return std::nullopt;
  }
  return image_->stats();
}

}  // namespace servowalk::app
