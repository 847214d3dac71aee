#include "servowalk/perception/offscreen_renderer.hpp"

#include <GL/osmesa.h>
#include <dlfcn.h>
#include <mujoco/mujoco.h>

#include <cmath>
#include <cstring>
#include <numbers>
#include <stdexcept>
#include <string>

namespace servowalk::perception {

namespace {

// Debian's libosmesa6, opened by the first renderer rather than linked: loading it and the LLVM it
// pulls in is a noticeable cost at every start, which runs that never render (ground-truth
// perception without pictures) need not pay. RTLD_GLOBAL, so that MuJoCo's renderer finds OSMesa's
// GL entry points as it does when OSMesa is linked.
constexpr const char* kOsMesaLibrary = "libOSMesa.so.8";

struct OsMesa {
  decltype(&OSMesaCreateContextAttribs) create_context = nullptr;
  decltype(&OSMesaMakeCurrent) make_current = nullptr;
  decltype(&OSMesaDestroyContext) destroy_context = nullptr;
};

template <typename Function>
Function symbol(void* library, const char* name) {
  void* address = dlsym(library, name);
  if (address == nullptr) {
    throw std::runtime_error(std::string(kOsMesaLibrary) + " has no " + name);
  }
  return reinterpret_cast<Function>(address);
}

// Throws std::runtime_error naming the library when it cannot be loaded.
const OsMesa& osMesa() {
  static const OsMesa api = [] {
    void* library = dlopen(kOsMesaLibrary, RTLD_NOW | RTLD_GLOBAL);
    if (library == nullptr) {
      throw std::runtime_error(std::string("cannot load ") + kOsMesaLibrary + ": " + dlerror());
    }
    return OsMesa{
        symbol<decltype(&OSMesaCreateContextAttribs)>(library, "OSMesaCreateContextAttribs"),
        symbol<decltype(&OSMesaMakeCurrent)>(library, "OSMesaMakeCurrent"),
        symbol<decltype(&OSMesaDestroyContext)>(library, "OSMesaDestroyContext")};
  }();
  return api;
}

void checkSize(const mjModel* m, int width, int height) {
  if (width <= 0 || height <= 0 || width > m->vis.global.offwidth ||
      height > m->vis.global.offheight) {
    throw std::runtime_error(
        "offscreen render size " + std::to_string(width) + "x" + std::to_string(height) +
        " does not fit the scene's offscreen buffer " + std::to_string(m->vis.global.offwidth) +
        "x" + std::to_string(m->vis.global.offheight) +
        " (sim::SceneOptions::offscreen_width/height)");
  }
}

}  // namespace

struct OffscreenRenderer::Gl {
  OSMesaContext context = nullptr;
  std::vector<std::uint8_t> window;  // OSMesa's default framebuffer (unused: MuJoCo's FBO is)
  mjvScene scene{};
  mjvCamera camera{};
  mjvOption option{};
  mjrContext render_context{};
  bool made_scene = false;
  bool made_context = false;
  int width = 0;
  int height = 0;

  Gl() = default;
  Gl(const Gl&) = delete;
  Gl& operator=(const Gl&) = delete;
  // Here rather than in ~OffscreenRenderer, so that a constructor that throws half-way frees
  // what it made.
  ~Gl() {
    if (context == nullptr) {
      return;
    }
    osMesa().make_current(context, window.data(), GL_UNSIGNED_BYTE, width, height);
    if (made_context) {
      mjr_freeContext(&render_context);
    }
    if (made_scene) {
      mjv_freeScene(&scene);
    }
    osMesa().destroy_context(context);
  }

  void makeCurrent() {
    if (osMesa().make_current(context, window.data(), GL_UNSIGNED_BYTE, width, height) == 0) {
      throw std::runtime_error("OSMesaMakeCurrent failed");
    }
  }
};

OffscreenRenderer::OffscreenRenderer(const sim::Simulation& simulation, int width, int height)
    : gl_(std::make_unique<Gl>()), width_(width), height_(height) {
  const mjModel* m = simulation.mujocoModel();
  checkSize(m, width, height);
  // A compatibility profile: MuJoCo 2.2's renderer uses the fixed-function pipeline.
  const int attributes[] = {OSMESA_FORMAT,
                            OSMESA_RGBA,
                            OSMESA_DEPTH_BITS,
                            24,
                            OSMESA_STENCIL_BITS,
                            8,
                            OSMESA_PROFILE,
                            OSMESA_COMPAT_PROFILE,
                            0};
  gl_->context = osMesa().create_context(attributes, nullptr);
  if (gl_->context == nullptr) {
    throw std::runtime_error("OSMesa could not create a compatibility-profile context");
  }
  gl_->width = width;
  gl_->height = height;
  gl_->window.resize(static_cast<std::size_t>(width) * height * 4);
  gl_->makeCurrent();

  mjv_defaultScene(&gl_->scene);
  mjv_defaultCamera(&gl_->camera);
  mjv_defaultOption(&gl_->option);
  mjr_defaultContext(&gl_->render_context);
  mjv_makeScene(m, &gl_->scene, 2000);
  gl_->made_scene = true;
  mjr_makeContext(m, &gl_->render_context, mjFONTSCALE_100);
  gl_->made_context = true;
  mjr_setBuffer(mjFB_OFFSCREEN, &gl_->render_context);
  if (gl_->render_context.currentBuffer != mjFB_OFFSCREEN) {
    throw std::runtime_error("MuJoCo's offscreen buffer is not available in the OSMesa context");
  }
  // llvmpipe renders shadows and reflections on the CPU, at many times the cost of the frame.
  gl_->scene.flags[mjRND_SHADOW] = 0;
  gl_->scene.flags[mjRND_REFLECTION] = 0;
  gl_->scene.flags[mjRND_SKYBOX] = 0;
  gl_->camera.type = mjCAMERA_FIXED;
  allocateImages();
}

void OffscreenRenderer::setSky(bool on) {
  gl_->scene.flags[mjRND_SKYBOX] = on ? 1 : 0;
}

void OffscreenRenderer::resize(const sim::Simulation& simulation, int width, int height) {
  checkSize(simulation.mujocoModel(), width, height);
  width_ = width;
  height_ = height;
  allocateImages();
}

void OffscreenRenderer::allocateImages() {
  const auto pixels = static_cast<std::size_t>(width_) * height_;
  bottom_up_.resize(pixels * 3);
  rgb_.resize(pixels * 3);
  gray_.width = width_;
  gray_.height = height_;
  gray_.pixels.resize(pixels);
}

OffscreenRenderer::~OffscreenRenderer() = default;

void OffscreenRenderer::render(sim::Simulation& simulation, int camera_id) {
  updateScene(simulation, camera_id);
  draw();
}

void OffscreenRenderer::updateScene(sim::Simulation& simulation, int camera_id) {
  gl_->camera.fixedcamid = camera_id;
  mjv_updateScene(simulation.mujocoModel(), simulation.mujocoData(), &gl_->option, nullptr,
                  &gl_->camera, mjCAT_ALL, &gl_->scene);
}

void OffscreenRenderer::draw() {
  gl_->makeCurrent();
  const mjrRect viewport = {0, 0, width_, height_};
  mjr_render(viewport, &gl_->scene, &gl_->render_context);
  mjr_readPixels(bottom_up_.data(), nullptr, viewport, &gl_->render_context);
  const std::size_t row_bytes = static_cast<std::size_t>(width_) * 3;
  for (int row = 0; row < height_; ++row) {
    std::memcpy(rgb_.data() + row * row_bytes,
                bottom_up_.data() + static_cast<std::size_t>(height_ - 1 - row) * row_bytes,
                row_bytes);
  }
  const std::size_t n = static_cast<std::size_t>(width_) * height_;
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint8_t* p = rgb_.data() + 3 * i;
    gray_.pixels[i] =
        static_cast<std::uint8_t>((299 * p[0] + 587 * p[1] + 114 * p[2] + 500) / 1000);
  }
}

vision::PinholeCamera OffscreenRenderer::intrinsics(const sim::Simulation& simulation,
                                                    int camera_id) const {
  const double fovy_rad = simulation.mujocoModel()->cam_fovy[camera_id] * std::numbers::pi / 180.0;
  return vision::PinholeCamera::fromVerticalFieldOfView(width_, height_, fovy_rad);
}

}  // namespace servowalk::perception
