#include "servowalk/app/visual_servo.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>

#include "servowalk/model/frames.hpp"

namespace servowalk::app {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

const char* const kColumns[] = {
    "gaze_u",         "gaze_v",         "gaze_desired_u", "gaze_desired_v", "gaze_error_px",
    "hand_error_pos", "hand_error_rot", "target_visible", "target_lost",    "target_est_x",
    "target_est_y",   "target_est_z",   "target_true_x",  "target_true_y",  "target_true_z",
    "gaze_s_x",       "gaze_s_y",       "gaze_sd_x",      "gaze_sd_y",      "pbvs_t_x",
    "pbvs_t_y",       "pbvs_t_z",       "pbvs_tu_x",      "pbvs_tu_y",      "pbvs_tu_z"};
constexpr int kColumnCount = static_cast<int>(std::size(kColumns));

std::optional<double> larger(const std::optional<double>& a, double b) {
  return a ? std::max(*a, b) : b;
}

}  // namespace

std::vector<std::string> VisualServo::logColumns() {
  return {std::begin(kColumns), std::end(kColumns)};
}

perception::TaggedTargetSpec VisualServo::targetSpec(const Target& target) {
  perception::TaggedTargetSpec spec;
  spec.tag_id = target.tag_id;
  spec.tag_size_m = target.tag_size;
  spec.border_m = target.border;
  spec.X_world_target = target.X_world_target;
  return spec;
}

VisualServo::VisualServo(const Visual& visual, const model::RobotModule& module,
                         sim::Simulation& simulation, wbc::WholeBodyController& controller,
                         const std::string& out_dir)
    : visual_(visual),
      module_(module),
      controller_(controller),
      camera_(vision::PinholeCamera::fromSpec(module.camera)),
      camera_id_(perception::findCamera(simulation, sim::kHeadCameraName)),
      body_(simulation, targetSpec(visual.target).name),
      s_desired_(visual.gaze && visual.gaze->desired ? camera_.toNormalised(*visual.gaze->desired)
                                                     : Eigen::Vector2d::Zero()),
      px_desired_(camera_.toPixel(s_desired_)),
      tracker_(visual.perception.tracker),
      gaze_(module.model, module.camera.frame),
      pbvs_(module.model, visual.hand_pbvs && visual.hand_pbvs->hand == wbc::Foot::kLeft
                              ? module.left_hand
                              : module.right_hand),
      hand_frame_(pbvs_.frame()),
      row_(Eigen::VectorXd::Constant(kColumnCount, kNaN)),
      period_(controller.settings().dt) {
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
  gaze_.setDesired(s_desired_);
  if (visual.gaze) {
    controller.qp().addTask(gaze_, wbc::TaskGains::uniform(2, visual.gaze->gains.stiffness, 0.0));
  }
  if (visual.hand_pbvs) {
    pbvs_.setGraspOffset(visual.hand_pbvs->X_target_desired);
    controller.qp().addTask(pbvs_,
                            wbc::TaskGains::uniform(6, visual.hand_pbvs->gains.stiffness, 0.0));
  }
}

VisualServo::~VisualServo() = default;

void VisualServo::moveTarget(double t, sim::Simulation& simulation) const {
  model::SE3 X = visual_.target.poseAt(t);
  if (visual_.target.hidden && visual_.target.hidden->contains(t)) {
    X.p = Eigen::Vector3d(Target::kHiddenX, 0.0, X.p.z());
  }
  body_.setPose(simulation, X);
}

void VisualServo::update(double t, sim::Simulation& simulation, const model::Data& solved) {
  observation_ = ground_truth_ ? &ground_truth_->update(simulation) : &image_->update(simulation);
  X_world_camera_ = model::framePlacement(controller_.model(), solved, module_.camera.frame);
  tracker_.recordCameraPose(t, X_world_camera_);
  tracker_.observe(*observation_);
  if (tracker_.hasEstimate()) {
    const model::SE3 X_world_target = tracker_.pose(t);
    const model::Vector6d v_world_target = tracker_.velocity(t);
    gaze_.setTarget(X_world_target.p, v_world_target.head<3>());
    pbvs_.setTarget(X_world_target, v_world_target);
  }
  setWeights(t);
  const perception::ObservationSchedule& schedule =
      ground_truth_ ? ground_truth_->schedule() : image_->schedule();
  if (!visible_at_start_ && schedule.hasDelivered()) {
    visible_at_start_ = observation_->visible;  // the first capture's result
  }
  ++ticks_;
  visible_ticks_ += observation_->visible ? 1 : 0;
  if (tracker_.hasEstimate()) {
    const bool lost = tracker_.lost(t);
    lost_ticks_ += lost ? 1 : 0;
    lost_events_ += lost && !was_lost_ ? 1 : 0;
    was_lost_ = lost;
  }
}

void VisualServo::setWeights(double t) {
  const bool seen = tracker_.hasEstimate();
  if (visual_.gaze) {
    const bool on = seen && t >= visual_.gaze->start;
    controller_.gains(gaze_).weights.setConstant(on ? visual_.gaze->gains.weight : 0.0);
  }
  if (visual_.hand_pbvs) {
    const bool on = seen && hand_enabled_ && t >= visual_.hand_pbvs->start;
    controller_.gains(pbvs_).weights.setConstant(on ? visual_.hand_pbvs->gains.weight : 0.0);
  }
}

std::optional<model::SE3> VisualServo::desiredHandPose(double t) const {
  if (!tracker_.hasEstimate() || !visual_.hand_pbvs) {
    return std::nullopt;
  }
  return tracker_.pose(t) * visual_.hand_pbvs->X_target_desired;
}

VisualServo::Truth VisualServo::truth(double t, const sim::Simulation& simulation,
                                      const model::Data& measured) const {
  Truth out;
  const model::SE3 X_world_target = visual_.target.poseAt(t);
  const model::SE3 X_world_camera = perception::opticalCameraPose(simulation, camera_id_);
  const vision::TargetObservation seen =
      perception::projectTarget(X_world_camera.inverse() * X_world_target, camera_, t);
  if (seen.visible) {
    out.gaze_pixel = seen.pixel;
  }
  if (visual_.hand_pbvs) {
    const model::SE3 X_world_hand = model::framePlacement(module_.model, measured, hand_frame_);
    const model::SE3 X_world_desired = X_world_target * visual_.hand_pbvs->X_target_desired;
    out.hand_position_error = (X_world_hand.p - X_world_desired.p).norm();
    out.hand_orientation_error =
        Eigen::AngleAxisd(X_world_desired.R.transpose() * X_world_hand.R).angle();
  }
  return out;
}

bool VisualServo::withinCriteria(const Truth& truth) const {
  const VisualCriteria& criteria = visual_.criteria;
  const bool gaze_ok =
      !visual_.gaze ||
      (truth.gaze_pixel && (*truth.gaze_pixel - px_desired_).norm() <= criteria.max_gaze_error_px);
  const bool hand_ok =
      !visual_.hand_pbvs || (truth.hand_position_error <= criteria.max_hand_position_error &&
                             truth.hand_orientation_error <= criteria.max_hand_orientation_error);
  return gaze_ok && hand_ok;
}

void VisualServo::measure(double t, const sim::Simulation& simulation,
                          const model::Data& measured) {
  const Truth now = truth(t, simulation, measured);
  const double start = visual_.servoStart();
  if (t >= start) {
    const bool within = withinCriteria(now);
    if (!within) {
      last_violation_ = t;
    } else if (!first_within_) {
      first_within_ = t - start;
    }
    violated_at_end_ = !within;
  }
  if (t >= start + visual_.criteria.max_settling_time) {
    if (visual_.hand_pbvs) {
      max_position_error_ = larger(max_position_error_, now.hand_position_error);
      max_orientation_error_ = larger(max_orientation_error_, now.hand_orientation_error);
    }
    if (visual_.gaze && now.gaze_pixel) {
      max_gaze_error_ = larger(max_gaze_error_, (*now.gaze_pixel - px_desired_).norm());
    }
  }
  last_truth_ = now;
  fillRow(t, now);
}

void VisualServo::fillRow(double t, const Truth& truth) {
  row_.setConstant(kNaN);
  if (truth.gaze_pixel) {
    row_.segment<2>(0) = *truth.gaze_pixel;
    row_[4] = (*truth.gaze_pixel - px_desired_).norm();
  }
  row_.segment<2>(2) = px_desired_;
  if (visual_.hand_pbvs) {
    row_[5] = truth.hand_position_error;
    row_[6] = truth.hand_orientation_error;
  }
  row_[7] = observation_ != nullptr && observation_->visible ? 1.0 : 0.0;
  row_[8] = tracker_.hasEstimate() && tracker_.lost(t) ? 1.0 : 0.0;
  if (tracker_.hasEstimate()) {
    row_.segment<3>(9) = tracker_.pose(t).p;
  }
  row_.segment<3>(12) = visual_.target.poseAt(t).p;
  row_.segment<2>(15) = gaze_.feature();
  row_.segment<2>(17) = s_desired_;
  row_.segment<6>(19) = pbvs_.error();
}

VisualResult VisualServo::result() const {
  VisualResult out;
  out.backend = image_ ? "image" : "ground_truth";
  out.camera_width = module_.camera.width;
  out.camera_height = module_.camera.height;
  if (last_truth_) {
    if (visual_.hand_pbvs) {
      out.hand_position_error_m = last_truth_->hand_position_error;
      out.hand_orientation_error_rad = last_truth_->hand_orientation_error;
    }
    if (visual_.gaze && last_truth_->gaze_pixel) {
      out.gaze_error_px = (*last_truth_->gaze_pixel - px_desired_).norm();
    }
  }
  if (!violated_at_end_) {
    out.settling_time_s = last_violation_ ? *last_violation_ + period_ - visual_.servoStart() : 0.0;
  }
  out.max_hand_position_error_m = max_position_error_;
  out.max_hand_orientation_error_rad = max_orientation_error_;
  out.max_gaze_error_px = max_gaze_error_;
  out.time_to_reach_s = first_within_;
  out.seen = tracker_.hasEstimate();
  out.visible_at_start = visible_at_start_.value_or(false);
  out.visible_fraction = ticks_ > 0 ? static_cast<double>(visible_ticks_) / ticks_ : 0.0;
  out.lost_time_s = lost_ticks_ * period_;
  out.lost_events = lost_events_;
  if (image_) {
    out.captures = image_->stats().frames;
    out.image = image_->stats();
  } else {
    out.captures = ground_truth_->schedule().captures();
  }
  return out;
}

void VisualServo::failures(const VisualResult& result, std::vector<std::string>& out) const {
  if (!result.seen) {
    out.emplace_back("perception never saw the target");
    return;
  }
  const VisualCriteria& criteria = visual_.criteria;
  std::ostringstream what;
  what.precision(3);
  if (!result.settling_time_s) {
    what << "visual errors not within bounds at the end (hand "
         << result.hand_position_error_m.value_or(0.0) * 1e3 << " mm, "
         << result.hand_orientation_error_rad.value_or(0.0) * 180.0 / std::numbers::pi
         << " deg, gaze "
         << (result.gaze_error_px ? std::to_string(*result.gaze_error_px) + " px"
                                  : std::string("target outside the image"))
         << ")";
    out.push_back(what.str());
  } else if (*result.settling_time_s > criteria.max_settling_time) {
    what << "visual errors settled after " << *result.settling_time_s << " s > "
         << criteria.max_settling_time << " s";
    out.push_back(what.str());
  }
}

}  // namespace servowalk::app
