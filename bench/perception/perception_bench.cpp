// Frame time of the image backend: render (OSMesa, llvmpipe), AprilTag detection with corner
// refinement, pose estimation, and the whole capture, at 320 x 240 and 640 x 480, for the
// hrp4like head camera looking at the tagged target 1.5 m away (turned by 0.3 rad).
#include <benchmark/benchmark.h>

#include <memory>

#include "perception_scene.hpp"
#include "servowalk/perception/image_perception.hpp"

namespace servowalk::perception {
namespace {

struct Fixture {
  testing::PerceptionScene scene;
  std::unique_ptr<ImagePerception> perception;
  Fixture(int width, int height) {
    ImagePerceptionOptions options;
    options.width = width;
    options.height = height;
    perception = std::make_unique<ImagePerception>(scene.simulation(), scene.spec(),
                                                   scene.nominalCamera(), options);
    scene.placeInCamera(testing::PerceptionScene::facing({0.1, -0.05, 1.5}, 0.3));
  }
};

// The whole capture, with its parts as counters (ms a frame).
void BM_ImageCapture(benchmark::State& state) {
  Fixture fixture(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  double render_s = 0.0;
  double detect_s = 0.0;
  double pose_s = 0.0;
  double total_s = 0.0;
  std::int64_t detected = 0;
  for (auto _ : state) {
    const vision::TargetObservation o = fixture.perception->capture(fixture.scene.simulation());
    benchmark::DoNotOptimize(o);
    const ImageFrameRecord& r = fixture.perception->lastFrame();
    render_s += r.render_s;
    detect_s += r.detect_s;
    pose_s += r.pose_s;
    total_s += r.total_s;
    detected += r.detected ? 1 : 0;
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["render_ms"] = 1e3 * render_s / n;
  state.counters["detect_ms"] = 1e3 * detect_s / n;
  state.counters["pose_ms"] = 1e3 * pose_s / n;
  state.counters["total_ms"] = 1e3 * total_s / n;
  state.counters["detected"] = static_cast<double>(detected) / n;
}
BENCHMARK(BM_ImageCapture)->Args({320, 240})->Args({640, 480})->Unit(benchmark::kMillisecond);

// Rendering and read-back alone.
void BM_Render(benchmark::State& state) {
  Fixture fixture(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  OffscreenRenderer renderer(fixture.scene.simulation(), static_cast<int>(state.range(0)),
                             static_cast<int>(state.range(1)));
  for (auto _ : state) {
    renderer.render(fixture.scene.simulation(), fixture.scene.cameraId());
    benchmark::DoNotOptimize(renderer.gray().pixels.data());
  }
}
BENCHMARK(BM_Render)->Args({320, 240})->Args({640, 480})->Unit(benchmark::kMillisecond);

// Detection and pose on one rendered frame, with and without the corner refinement, with
// AprilTag's quad search on the full image or a half-size one (quad_decimate 2).
void BM_DetectAndPose(benchmark::State& state) {
  Fixture fixture(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  (void)fixture.perception->capture(fixture.scene.simulation());
  TagDetectorOptions options;
  options.refine_corners = state.range(2) != 0;
  options.quad_decimate = static_cast<float>(state.range(3));
  TagDetector detector(fixture.scene.spec().tag_id, fixture.scene.spec().tag_size_m, options);
  const GrayImage& image = fixture.perception->renderer().gray();
  for (auto _ : state) {
    benchmark::DoNotOptimize(detector.detect(image, fixture.perception->imageIntrinsics()).found);
  }
}
BENCHMARK(BM_DetectAndPose)
    ->Args({320, 240, 1, 1})
    ->Args({320, 240, 1, 2})
    ->Args({640, 480, 1, 1})
    ->Args({640, 480, 1, 2})
    ->Args({640, 480, 0, 1})
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace servowalk::perception

BENCHMARK_MAIN();
