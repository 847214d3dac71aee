#pragma once

#include <Eigen/Core>
#include <array>
#include <memory>

#include "servowalk/model/se3.hpp"
#include "servowalk/perception/tag_image.hpp"
#include "servowalk/vision/pinhole_camera.hpp"

namespace servowalk::perception {

// Options of the AprilTag detection and pose estimation (YAML: perception.image's quad_decimate,
// threads and min_white_black_diff).
struct TagDetectorOptions {
  float quad_decimate = 1.0f;  // AprilTag's quad search on a 1/decimate image (faster, coarser)
  int threads = 1;             // AprilTag's worker threads
  double decode_sharpening = 0.25;  // AprilTag's default
  // Grey levels a region's extremes must differ by for AprilTag's threshold to look for edges
  // in it (its default 5); a higher value skips low-contrast texture (a floor's checker)
  // around a black-on-white tag, which is most of the quad search's time.
  int min_white_black_diff = 5;
  int max_hamming = 1;                // accept a code with at most this many corrected bits
  double min_decision_margin = 20.0;  // reject weaker decodes (AprilTag's margin, grey levels)
  // Re-fit the four edges with sub-pixel step-edge location on the image (refineQuadCorners)
  // before the pose is refined (refinePose, always). AprilTag 3.3's own edge refinement is
  // biased by 0.1-0.3 px on rendered images, which tilts the pose of a 50 px tag by ≈ 2°.
  bool refine_corners = true;
  // With quad_decimate > 1, search the full image when the decimated one finds no tag.
  bool retry_full_resolution = true;
};

// One detection of the configured tag in an image, in our pixel convention (pixel centres at
// integers, the top-left pixel's centre at (0, 0)); the corners are in the order of
// tagCornersInTarget (bottom-left, bottom-right, top-right, top-left of the printed tag).
struct TagDetection {
  bool found = false;
  int hamming = 0;               // corrected bits
  double decision_margin = 0.0;  // AprilTag's confidence
  std::array<Eigen::Vector2d, 4> corners_px = {Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero(),
                                               Eigen::Vector2d::Zero(),
                                               Eigen::Vector2d::Zero()};  // px
  Eigen::Vector2d centre_px = Eigen::Vector2d::Zero();  // image of the tag centre (diagonals)
  model::SE3 X_camera_target;        // the target frame (tagged_target.hpp) in the optical frame
  double reprojection_rms_px = 0.0;  // of the four corners under X_camera_target
  bool corners_refined = false;      // the sub-pixel re-fit succeeded and was used
  double detect_s = 0.0;             // wall time of detection and corner refinement, s
  double pose_s = 0.0;               // wall time of pose estimation, s
};

// AprilTag 3 (libapriltag) detection of one tag36h11 id of known size, and its pose from the
// image intrinsics. detect() allocates inside libapriltag (it is not for the control tick).
class TagDetector {
 public:
  // Throws std::invalid_argument for a tag id outside tag36h11 or a non-positive size.
  TagDetector(int tag_id, double tag_size_m, const TagDetectorOptions& options);
  ~TagDetector();
  TagDetector(const TagDetector&) = delete;
  TagDetector& operator=(const TagDetector&) = delete;

  // Detects the tag in `image`, whose pinhole model is `intrinsics` (same size). The result is
  // found = false when the tag is absent, too weak, or its pose is not finite.
  const TagDetection& detect(const GrayImage& image, const vision::PinholeCamera& intrinsics);
  [[nodiscard]] const TagDetection& last() const { return detection_; }

 private:
  struct AprilTag;  // libapriltag's detector and family
  std::unique_ptr<AprilTag> apriltag_;
  int tag_id_;
  double tag_size_m_;
  TagDetectorOptions options_;
  TagDetection detection_;
};

// Sub-pixel re-fit of a detected quad's four corners (our pixel convention, corners in
// tagCornersInTarget order, dark square inside a light border): along each edge, the step
// edge located on intensity profiles across it by the area method (exact for any symmetric
// blur of a step), a total-least-squares line through those points, and the corners as
// intersections of adjacent lines. Returns false (and leaves `corners_px` alone) if an edge
// has too few clean profiles or a corner would move by more than 1.5 px.
bool refineQuadCorners(const GrayImage& image, std::array<Eigen::Vector2d, 4>& corners_px);

// Levenberg-Marquardt refinement of X_camera_target minimising the pixel reprojection error of
// the tag's corners (tagCornersInTarget) against `corners_px`; returns the final RMS error (px).
double refinePose(const std::array<Eigen::Vector2d, 4>& corners_px, double tag_size_m,
                  const vision::PinholeCamera& intrinsics, model::SE3& X_camera_target);

}  // namespace servowalk::perception
