#include "servowalk/app/visual_grader.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>

#include "servowalk/model/frames.hpp"

namespace servowalk::app {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::optional<double> larger(const std::optional<double>& a, double b) {
  return a ? std::max(*a, b) : b;
}

}  // namespace

VisualGrader::VisualGrader(const Visual& visual, const model::RobotModule& module,
                           const control::VisualServo& servo, double control_period)
    : visual_(visual),
      module_(module),
      servo_(servo),
      settings_(servo.settings()),
      px_desired_(servo.desiredPixel()),
      period_(control_period) {}

VisualGrader::Truth VisualGrader::truth(double t, const VisualWorld& world,
                                        const sim::Simulation& simulation,
                                        const model::Data& measured) const {
  Truth out;
  const model::SE3 X_world_target = world.targetPose(t);
  const vision::TargetObservation seen =
      world.project(world.cameraPose(simulation), X_world_target, t);
  if (seen.visible) {
    out.gaze_pixel = seen.pixel;
  }
  if (settings_.hand) {
    const model::SE3 X_world_hand =
        model::framePlacement(module_.model, measured, servo_.hand().frame());
    const model::SE3 X_world_desired = X_world_target * settings_.hand->X_target_desired;
    out.hand_position_error = (X_world_hand.p - X_world_desired.p).norm();
    out.hand_orientation_error =
        Eigen::AngleAxisd(X_world_desired.R.transpose() * X_world_hand.R).angle();
  }
  return out;
}

bool VisualGrader::withinCriteria(const Truth& truth) const {
  const VisualCriteria& criteria = visual_.criteria;
  const bool gaze_ok =
      !settings_.gaze ||
      (truth.gaze_pixel && (*truth.gaze_pixel - px_desired_).norm() <= criteria.max_gaze_error_px);
  const bool hand_ok =
      !settings_.hand || (truth.hand_position_error <= criteria.max_hand_position_error &&
                          truth.hand_orientation_error <= criteria.max_hand_orientation_error);
  return gaze_ok && hand_ok;
}

void VisualGrader::measure(double t, const VisualWorld& world, const sim::Simulation& simulation,
                           const model::Data& measured,
                           const vision::TargetObservation& observation) {
  const vision::TargetTracker& tracker = servo_.tracker();
  if (!visible_at_start_ && world.hasDelivered()) {
    visible_at_start_ = observation.visible;  // the first capture's result
  }
  ++ticks_;
  visible_ticks_ += observation.visible ? 1 : 0;
  if (tracker.hasEstimate()) {
    const bool lost = tracker.lost(t);
    lost_ticks_ += lost ? 1 : 0;
    lost_events_ += lost && !was_lost_ ? 1 : 0;
    was_lost_ = lost;
  }
  t_ = t;
  observation_visible_ = observation.visible;
  now_ = truth(t, world, simulation, measured);
  measured_ = true;
  const double start = settings_.start();
  if (t >= start) {
    const bool within = withinCriteria(now_);
    if (!within) {
      last_violation_ = t;
    } else if (!first_within_) {
      first_within_ = t - start;
    }
    violated_at_end_ = !within;
  }
  if (t >= start + visual_.criteria.max_settling_time) {
    if (settings_.hand) {
      max_position_error_ = larger(max_position_error_, now_.hand_position_error);
      max_orientation_error_ = larger(max_orientation_error_, now_.hand_orientation_error);
    }
    if (settings_.gaze && now_.gaze_pixel) {
      max_gaze_error_ = larger(max_gaze_error_, (*now_.gaze_pixel - px_desired_).norm());
    }
  }
}

void VisualGrader::addColumns(LogColumns& columns) const {
  columns.add({"gaze_u", "gaze_v", "gaze_desired_u", "gaze_desired_v", "gaze_error_px"},
              [this](std::span<double> out) {
                out[0] = now_.gaze_pixel ? now_.gaze_pixel->x() : kNaN;
                out[1] = now_.gaze_pixel ? now_.gaze_pixel->y() : kNaN;
                out[2] = px_desired_.x();
                out[3] = px_desired_.y();
                out[4] = now_.gaze_pixel ? (*now_.gaze_pixel - px_desired_).norm() : kNaN;
              });
  columns.add({"hand_error_pos", "hand_error_rot"}, [this](std::span<double> out) {
    out[0] = settings_.hand ? now_.hand_position_error : kNaN;
    out[1] = settings_.hand ? now_.hand_orientation_error : kNaN;
  });
  columns.add("target_visible", [this] { return observation_visible_ ? 1.0 : 0.0; });
  columns.add("target_lost", [this] {
    return servo_.tracker().hasEstimate() && servo_.tracker().lost(t_) ? 1.0 : 0.0;
  });
  columns.addXyz("target_est", [this] {
    const vision::TargetTracker& tracker = servo_.tracker();
    return tracker.hasEstimate() ? tracker.pose(t_).p : Eigen::Vector3d::Constant(kNaN);
  });
  columns.addXyz("target_true", [this] { return visual_.target.poseAt(t_).p; });
  columns.add({"gaze_s_x", "gaze_s_y", "gaze_sd_x", "gaze_sd_y"}, [this](std::span<double> out) {
    out[0] = servo_.gaze().feature().x();
    out[1] = servo_.gaze().feature().y();
    out[2] = servo_.desiredFeature().x();
    out[3] = servo_.desiredFeature().y();
  });
  columns.add({"pbvs_t_x", "pbvs_t_y", "pbvs_t_z", "pbvs_tu_x", "pbvs_tu_y", "pbvs_tu_z"},
              [this](std::span<double> out) {
                Eigen::Map<Eigen::Matrix<double, 6, 1>>(out.data()) = servo_.hand().error();
              });
}

VisualResult VisualGrader::result(const VisualWorld& world) const {
  VisualResult out;
  out.backend = world.imageBackend() ? "image" : "ground_truth";
  out.camera_width = module_.camera.width;
  out.camera_height = module_.camera.height;
  if (measured_) {
    if (settings_.hand) {
      out.hand_position_error_m = now_.hand_position_error;
      out.hand_orientation_error_rad = now_.hand_orientation_error;
    }
    if (settings_.gaze && now_.gaze_pixel) {
      out.gaze_error_px = (*now_.gaze_pixel - px_desired_).norm();
    }
  }
  if (!violated_at_end_) {
    out.settling_time_s = last_violation_ ? *last_violation_ + period_ - settings_.start() : 0.0;
  }
  out.max_hand_position_error_m = max_position_error_;
  out.max_hand_orientation_error_rad = max_orientation_error_;
  out.max_gaze_error_px = max_gaze_error_;
  out.time_to_reach_s = first_within_;
  out.seen = servo_.tracker().hasEstimate();
  out.visible_at_start = visible_at_start_.value_or(false);
  out.visible_fraction = ticks_ > 0 ? static_cast<double>(visible_ticks_) / ticks_ : 0.0;
  out.lost_time_s = lost_ticks_ * period_;
  out.lost_events = lost_events_;
  out.captures = world.captures();
  out.image = world.imageStats();
  return out;
}

void VisualGrader::failures(const VisualResult& result, std::vector<std::string>& out) const {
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
