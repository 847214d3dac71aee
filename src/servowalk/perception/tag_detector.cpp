#include "servowalk/perception/tag_detector.hpp"

#include <apriltag/apriltag.h>
#include <apriltag/apriltag_pose.h>
#include <apriltag/tag36h11.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include "servowalk/perception/tagged_target.hpp"

namespace servowalk::perception {

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// AprilTag 3.3 places pixel centres at half-integers (the top-left pixel spans [0, 1]); ours
// are at integers (pinhole_camera.hpp).
constexpr double kAprilTagPixelOffset = 0.5;

// Bilinear interpolation between pixel centres; false outside the image.
bool sample(const GrayImage& image, double u, double v, double& value) {
  const double u0 = std::floor(u);
  const double v0 = std::floor(v);
  if (u0 < 0.0 || v0 < 0.0 || u0 + 1.0 > image.width - 1 || v0 + 1.0 > image.height - 1) {
    return false;
  }
  const double a = u - u0;
  const double b = v - v0;
  const std::size_t i = static_cast<std::size_t>(v0) * image.width + static_cast<std::size_t>(u0);
  const std::uint8_t* p = image.pixels.data();
  value = (1.0 - b) * ((1.0 - a) * p[i] + a * p[i + 1]) +
          b * ((1.0 - a) * p[i + image.width] + a * p[i + image.width + 1]);
  return true;
}

// A line through `point` along the unit `direction`.
struct Line {
  Eigen::Vector2d point;
  Eigen::Vector2d direction;
};

bool intersect(const Line& a, const Line& b, Eigen::Vector2d& x) {
  Eigen::Matrix2d A;
  A << a.direction, -b.direction;
  if (std::abs(A.determinant()) < 1e-6) {
    return false;
  }
  const Eigen::Vector2d s = A.inverse() * (b.point - a.point);
  x = a.point + s.x() * a.direction;
  return true;
}

}  // namespace

bool refineQuadCorners(const GrayImage& image, std::array<Eigen::Vector2d, 4>& corners_px) {
  constexpr int kMaxSamples = 48;
  constexpr double kStep_px = 0.25;
  constexpr double kMinContrast = 30.0;  // grey levels between the dark and light sides
  const Eigen::Vector2d centre =
      0.25 * (corners_px[0] + corners_px[1] + corners_px[2] + corners_px[3]);
  std::array<Line, 4> lines;
  for (int edge = 0; edge < 4; ++edge) {
    const Eigen::Vector2d a = corners_px[edge];
    const Eigen::Vector2d b = corners_px[(edge + 1) % 4];
    const double length = (b - a).norm();
    if (length < 8.0) {
      return false;
    }
    const Eigen::Vector2d direction = (b - a) / length;
    Eigen::Vector2d outward(direction.y(), -direction.x());
    if (outward.dot(0.5 * (a + b) - centre) < 0.0) {
      outward = -outward;
    }
    // Stay within the black ring inside and the white margin outside: both are at least one
    // cell (length / 8) wide.
    const double range = std::clamp(0.4 * length / kTag36h11CellsAcross, 1.0, 3.0);
    const int steps = static_cast<int>(std::floor(range / kStep_px));
    const int samples = std::clamp(static_cast<int>(length / 1.5), 6, kMaxSamples);
    std::array<Eigen::Vector2d, kMaxSamples> points;
    int found = 0;
    for (int k = 0; k < samples; ++k) {
      const double t = 0.12 + 0.76 * (k + 0.5) / samples;  // away from the corners
      const Eigen::Vector2d q = a + t * (b - a);
      double inside = 0.0;
      double outside = 0.0;
      if (!sample(image, q.x() - range * outward.x(), q.y() - range * outward.y(), inside) ||
          !sample(image, q.x() + range * outward.x(), q.y() + range * outward.y(), outside) ||
          outside - inside < kMinContrast) {
        continue;
      }
      // Area method: for a step from `inside` to `outside` at offset e, blurred by any
      // symmetric kernel, ∫_{-r}^{r} (outside - I(s)) / (outside - inside) ds = e + r. Less
      // sensitive than the mid-level crossing to where the edge falls between pixel centres.
      double dark_length = 0.0;
      double previous = 1.0;
      bool ok = true;
      for (int s = -steps + 1; s <= steps && ok; ++s) {
        const Eigen::Vector2d x = q + (s * kStep_px) * outward;
        double value = 0.0;
        ok = sample(image, x.x(), x.y(), value);
        const double darkness = std::clamp((outside - value) / (outside - inside), 0.0, 1.0);
        dark_length += 0.5 * kStep_px * (previous + darkness);
        previous = darkness;
      }
      if (ok) {
        points[found++] = q + (dark_length - steps * kStep_px) * outward;
      }
    }
    if (found < 4) {
      return false;
    }
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    for (int i = 0; i < found; ++i) {
      mean += points[i];
    }
    mean /= found;
    Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();
    for (int i = 0; i < found; ++i) {
      scatter += (points[i] - mean) * (points[i] - mean).transpose();
    }
    // Total least squares: the line runs along the scatter's principal direction.
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eigen(scatter);
    lines[edge] = {mean, eigen.eigenvectors().col(1)};
  }
  std::array<Eigen::Vector2d, 4> refined;
  for (int corner = 0; corner < 4; ++corner) {
    if (!intersect(lines[(corner + 3) % 4], lines[corner], refined[corner]) ||
        (refined[corner] - corners_px[corner]).norm() > 1.5) {
      return false;
    }
  }
  corners_px = refined;
  return true;
}

double refinePose(const std::array<Eigen::Vector2d, 4>& corners_px, double tag_size_m,
                  const vision::PinholeCamera& intrinsics, model::SE3& X_camera_target) {
  const std::array<Eigen::Vector3d, 4> corners_target = tagCornersInTarget(tag_size_m);
  Eigen::Matrix<double, 8, 1> residual;
  Eigen::Matrix<double, 8, 6> J;
  const auto evaluate = [&](const model::SE3& X) {
    for (int i = 0; i < 4; ++i) {
      const Eigen::Vector3d x = X.actPoint(corners_target[i]);
      const double z = std::max(x.z(), 1e-6);
      residual.segment<2>(2 * i) = Eigen::Vector2d(intrinsics.cx + intrinsics.fx * x.x() / z,
                                                   intrinsics.cy + intrinsics.fy * x.y() / z) -
                                   corners_px[i];
      Eigen::Matrix<double, 2, 3> projection;
      projection << intrinsics.fx / z, 0.0, -intrinsics.fx * x.x() / (z * z), 0.0,
          intrinsics.fy / z, -intrinsics.fy * x.y() / (z * z);
      const Eigen::Vector3d r = X.R * corners_target[i];
      Eigen::Matrix3d r_cross;
      r_cross << 0.0, -r.z(), r.y(), r.z(), 0.0, -r.x(), -r.y(), r.x(), 0.0;
      // Left perturbation X ← (exp(δω) R, p + δt): ∂x/∂δt = I, ∂x/∂δω = -[R P]×.
      J.block<2, 3>(2 * i, 0) = projection;
      J.block<2, 3>(2 * i, 3) = -projection * r_cross;
    }
    return residual.squaredNorm();
  };
  double cost = evaluate(X_camera_target);
  double damping = 1e-3;
  for (int iteration = 0; iteration < 20 && cost > 1e-16; ++iteration) {
    const Eigen::Matrix<double, 6, 6> H = J.transpose() * J;
    const Eigen::Matrix<double, 6, 1> g = J.transpose() * residual;
    Eigen::Matrix<double, 6, 6> A = H;
    A.diagonal() += damping * H.diagonal().cwiseMax(1e-9);
    const Eigen::Matrix<double, 6, 1> delta = -A.ldlt().solve(g);
    if (!delta.allFinite()) {
      break;
    }
    model::SE3 candidate = X_camera_target;
    const double angle = delta.tail<3>().norm();
    if (angle > 0.0) {
      candidate.R =
          Eigen::AngleAxisd(angle, delta.tail<3>() / angle).toRotationMatrix() * X_camera_target.R;
    }
    candidate.p += delta.head<3>();
    const Eigen::Matrix<double, 8, 1> previous_residual = residual;
    const Eigen::Matrix<double, 8, 6> previous_J = J;
    const double candidate_cost = evaluate(candidate);
    if (candidate_cost < cost) {
      X_camera_target = candidate;
      const bool converged = cost - candidate_cost < 1e-12 * (1.0 + cost);
      cost = candidate_cost;
      damping = std::max(damping * 0.3, 1e-9);
      if (converged) {
        break;
      }
    } else {
      residual = previous_residual;
      J = previous_J;
      damping *= 10.0;
    }
  }
  return std::sqrt(cost / 4.0);
}

struct TagDetector::AprilTag {
  apriltag_family_t* family = nullptr;
  apriltag_detector_t* detector = nullptr;
  AprilTag() = default;
  AprilTag(const AprilTag&) = delete;
  AprilTag& operator=(const AprilTag&) = delete;
  ~AprilTag() {
    if (detector != nullptr) {
      apriltag_detector_destroy(detector);
    }
    if (family != nullptr) {
      tag36h11_destroy(family);
    }
  }
};

TagDetector::TagDetector(int tag_id, double tag_size_m, const TagDetectorOptions& options)
    : apriltag_(std::make_unique<AprilTag>()),
      tag_id_(tag_id),
      tag_size_m_(tag_size_m),
      options_(options) {
  apriltag_->family = tag36h11_create();
  if (tag_id < 0 || tag_id >= static_cast<int>(apriltag_->family->ncodes)) {
    throw std::invalid_argument("tag detector: tag36h11 has no id " + std::to_string(tag_id));
  }
  if (!(tag_size_m > 0.0)) {
    throw std::invalid_argument("tag detector: tag_size_m must be positive");
  }
  if (!(options.quad_decimate >= 1.0f) || options.threads < 1 || options.max_hamming < 0 ||
      options.max_hamming > 2) {
    throw std::invalid_argument(
        "tag detector: quad_decimate must be >= 1, threads >= 1, max_hamming within 0..2");
  }
  apriltag_->detector = apriltag_detector_create();
  apriltag_detector_add_family_bits(apriltag_->detector, apriltag_->family, options.max_hamming);
  apriltag_->detector->quad_decimate = options.quad_decimate;
  apriltag_->detector->nthreads = options.threads;
  apriltag_->detector->decode_sharpening = options.decode_sharpening;
  apriltag_->detector->qtp.min_white_black_diff = options.min_white_black_diff;
  apriltag_->detector->refine_edges = true;
}

TagDetector::~TagDetector() = default;

const TagDetection& TagDetector::detect(const GrayImage& image,
                                        const vision::PinholeCamera& intrinsics) {
  detection_ = TagDetection{};
  const Clock::time_point start = Clock::now();
  image_u8_t view{image.width, image.height, image.width,
                  const_cast<std::uint8_t*>(image.pixels.data())};
  zarray_t* detections = apriltag_detector_detect(apriltag_->detector, &view);
  apriltag_detection_t* best = nullptr;
  for (int i = 0; i < zarray_size(detections); ++i) {
    apriltag_detection_t* candidate = nullptr;
    zarray_get(detections, i, &candidate);
    if (candidate->id == tag_id_ && candidate->hamming <= options_.max_hamming &&
        candidate->decision_margin >= options_.min_decision_margin &&
        (best == nullptr || candidate->decision_margin > best->decision_margin)) {
      best = candidate;
    }
  }
  if (best == nullptr) {
    apriltag_detections_destroy(detections);
    detection_.detect_s = secondsSince(start);
    return detection_;
  }
  detection_.hamming = best->hamming;
  detection_.decision_margin = best->decision_margin;
  for (int i = 0; i < 4; ++i) {
    detection_.corners_px[i] =
        Eigen::Vector2d(best->p[i][0] - kAprilTagPixelOffset, best->p[i][1] - kAprilTagPixelOffset);
  }
  if (options_.refine_corners) {
    detection_.corners_refined = refineQuadCorners(image, detection_.corners_px);
  }
  detection_.detect_s = secondsSince(start);

  const Clock::time_point pose_start = Clock::now();
  // AprilTag's estimate (homography, then orthogonal iteration and the better of the two
  // planar-pose minima) as the starting point, in its pixel convention and its tag frame.
  apriltag_detection_info_t info{best,
                                 tag_size_m_,
                                 intrinsics.fx,
                                 intrinsics.fy,
                                 intrinsics.cx + kAprilTagPixelOffset,
                                 intrinsics.cy + kAprilTagPixelOffset};
  apriltag_pose_t pose{nullptr, nullptr};
  estimate_tag_pose(&info, &pose);
  model::SE3 X_camera_target;
  if (pose.R != nullptr && pose.t != nullptr) {
    const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R_camera_apriltag(
        pose.R->data);
    // AprilTag's tag frame (x right, y down, z into the face) is ours turned by π about x.
    X_camera_target.R = R_camera_apriltag * Eigen::Vector3d(1.0, -1.0, -1.0).asDiagonal();
    X_camera_target.p = Eigen::Map<const Eigen::Vector3d>(pose.t->data);
  }
  std::free(pose.R);  // matd_t is one calloc'd block; Debian's library does not export matd_destroy
  std::free(pose.t);
  apriltag_detections_destroy(detections);

  detection_.reprojection_rms_px =
      refinePose(detection_.corners_px, tag_size_m_, intrinsics, X_camera_target);
  detection_.X_camera_target = X_camera_target;
  Line diagonal_a{detection_.corners_px[0],
                  (detection_.corners_px[2] - detection_.corners_px[0]).normalized()};
  Line diagonal_b{detection_.corners_px[1],
                  (detection_.corners_px[3] - detection_.corners_px[1]).normalized()};
  const bool centred = intersect(diagonal_a, diagonal_b, detection_.centre_px);
  detection_.pose_s = secondsSince(pose_start);
  detection_.found = centred && X_camera_target.p.allFinite() && X_camera_target.R.allFinite() &&
                     X_camera_target.p.z() > 0.0 && detection_.centre_px.allFinite() &&
                     std::isfinite(detection_.reprojection_rms_px);
  return detection_;
}

}  // namespace servowalk::perception
