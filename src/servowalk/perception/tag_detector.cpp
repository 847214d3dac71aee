#include "servowalk/perception/tag_detector.hpp"

#include <apriltag/apriltag.h>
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

// The strongest detection of `tag_id` within the options' hamming and margin, or null.
apriltag_detection_t* strongest(zarray_t* detections, int tag_id,
                                const TagDetectorOptions& options) {
  apriltag_detection_t* best = nullptr;
  for (int i = 0; i < zarray_size(detections); ++i) {
    apriltag_detection_t* candidate = nullptr;
    zarray_get(detections, i, &candidate);
    if (candidate->id == tag_id && candidate->hamming <= options.max_hamming &&
        candidate->decision_margin >= options.min_decision_margin &&
        (best == nullptr || candidate->decision_margin > best->decision_margin)) {
      best = candidate;
    }
  }
  return best;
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
      const Eigen::Index row = 2 * static_cast<Eigen::Index>(i);
      const Eigen::Vector3d x = X.actPoint(corners_target[i]);
      const double z = std::max(x.z(), 1e-6);
      residual.segment<2>(row) = Eigen::Vector2d(intrinsics.cx + intrinsics.fx * x.x() / z,
                                                 intrinsics.cy + intrinsics.fy * x.y() / z) -
                                 corners_px[i];
      Eigen::Matrix<double, 2, 3> projection;
      projection << intrinsics.fx / z, 0.0, -intrinsics.fx * x.x() / (z * z), 0.0,
          intrinsics.fy / z, -intrinsics.fy * x.y() / (z * z);
      const Eigen::Vector3d r = X.R * corners_target[i];
      Eigen::Matrix3d r_cross;
      r_cross << 0.0, -r.z(), r.y(), r.z(), 0.0, -r.x(), -r.y(), r.x(), 0.0;
      // Left perturbation X ← (exp(δω) R, p + δt): ∂x/∂δt = I, ∂x/∂δω = -[R P]×.
      J.block<2, 3>(row, 0) = projection;
      J.block<2, 3>(row, 3) = -projection * r_cross;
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

// The target's pose from the homography between the tag's corners and their normalised image
// points (direct linear transform, then H = [r1 r2 t] up to scale, R made orthonormal; Zhang,
// "A flexible new technique for camera calibration", PAMI 2000, §2.3 and App. C).
model::SE3 poseFromHomography(const std::array<Eigen::Vector2d, 4>& corners_px, double tag_size_m,
                              const vision::PinholeCamera& intrinsics) {
  const std::array<Eigen::Vector3d, 4> corners_target = tagCornersInTarget(tag_size_m);
  Eigen::Matrix<double, 8, 8> A;
  Eigen::Matrix<double, 8, 1> b;
  for (int i = 0; i < 4; ++i) {
    const Eigen::Index row = 2 * static_cast<Eigen::Index>(i);
    const double X = corners_target[i].x();
    const double Y = corners_target[i].y();
    const double u = (corners_px[i].x() - intrinsics.cx) / intrinsics.fx;
    const double v = (corners_px[i].y() - intrinsics.cy) / intrinsics.fy;
    A.row(row) << X, Y, 1.0, 0.0, 0.0, 0.0, -u * X, -u * Y;
    A.row(row + 1) << 0.0, 0.0, 0.0, X, Y, 1.0, -v * X, -v * Y;
    b.segment<2>(row) << u, v;
  }
  const Eigen::Matrix<double, 8, 1> h = A.partialPivLu().solve(b);
  Eigen::Matrix3d H;
  H << h[0], h[1], h[2], h[3], h[4], h[5], h[6], h[7], 1.0;
  double scale = 2.0 / (H.col(0).norm() + H.col(1).norm());
  if (H(2, 2) * scale < 0.0) {  // the tag in front of the camera
    scale = -scale;
  }
  Eigen::Matrix3d R;
  R.col(0) = scale * H.col(0);
  R.col(1) = scale * H.col(1);
  R.col(2) = R.col(0).cross(R.col(1));
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(R, Eigen::ComputeFullU | Eigen::ComputeFullV);
  model::SE3 X_camera_target;
  X_camera_target.R = svd.matrixU() * svd.matrixV().transpose();
  X_camera_target.p = scale * H.col(2);
  return X_camera_target;
}

// The other planar-pose minimum near `X_camera_target`: a small tag far away looks almost the
// same with its normal mirrored about the line of sight (Schweighofer & Pinz, "Robust pose
// estimation from a planar target", PAMI 2006). The tag turned so, about its centre.
model::SE3 mirroredAboutLineOfSight(const model::SE3& X_camera_target) {
  const Eigen::Vector3d ray = X_camera_target.p.normalized();
  const Eigen::Vector3d normal = X_camera_target.R.col(2);
  const Eigen::Vector3d mirrored = 2.0 * normal.dot(ray) * ray - normal;
  model::SE3 out = X_camera_target;
  out.R =
      Eigen::Quaterniond::FromTwoVectors(normal, mirrored).toRotationMatrix() * X_camera_target.R;
  return out;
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
  apriltag_detection_t* best = strongest(detections, tag_id_, options_);
  if (best == nullptr && options_.retry_full_resolution && options_.quad_decimate > 1.0f) {
    // The decimated quad search misses some tags of a few tens of pixels that the full image
    // finds (their white border a few decimated pixels wide).
    apriltag_detections_destroy(detections);
    apriltag_->detector->quad_decimate = 1.0f;
    detections = apriltag_detector_detect(apriltag_->detector, &view);
    apriltag_->detector->quad_decimate = options_.quad_decimate;
    best = strongest(detections, tag_id_, options_);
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

  apriltag_detections_destroy(detections);

  // Both planar-pose minima, each refined on the corners; the one that reprojects better. (Not
  // AprilTag's estimate_tag_pose: it keeps the minimum its orthogonal iteration finds on its
  // own corners, which for a far tag is the mirrored one in some frames, and prints to stdout.)
  const Clock::time_point pose_start = Clock::now();
  model::SE3 X_camera_target = poseFromHomography(detection_.corners_px, tag_size_m_, intrinsics);
  model::SE3 X_mirrored = mirroredAboutLineOfSight(X_camera_target);
  detection_.reprojection_rms_px =
      refinePose(detection_.corners_px, tag_size_m_, intrinsics, X_camera_target);
  const double mirrored_rms_px =
      refinePose(detection_.corners_px, tag_size_m_, intrinsics, X_mirrored);
  if (mirrored_rms_px < detection_.reprojection_rms_px) {
    X_camera_target = X_mirrored;
    detection_.reprojection_rms_px = mirrored_rms_px;
  }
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
