// Offscreen MuJoCo rendering through EGL (surfaceless Mesa), written as PNG by OpenCV.
#include "bioaware/physics/render.hpp"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <mujoco/mujoco.h>

#include <mutex>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "bioaware/kinematics/mjcf.hpp"
#include "bioaware/physics/mujoco_model.hpp"

namespace bioaware::physics {
namespace {

/// One EGL context for the process, made on first use: the default display, else Mesa's
/// surfaceless platform (no X server, no GPU needed).
struct Egl {
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLContext context = EGL_NO_CONTEXT;
  std::string error;
};

Egl& egl() {
  static Egl e;
  static std::once_flag once;
  std::call_once(once, [] {
    EGLint major = 0, minor = 0;
    e.display = eglGetDisplay(EGL_DEFAULT_DISPLAY);
    if (e.display == EGL_NO_DISPLAY || !eglInitialize(e.display, &major, &minor)) {
      const auto platform = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
      e.display = platform ? platform(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr) : EGL_NO_DISPLAY;
      if (e.display == EGL_NO_DISPLAY || !eglInitialize(e.display, &major, &minor)) {
        e.error = "no EGL display (neither the default nor Mesa's surfaceless one)";
        return;
      }
    }
    const EGLint attributes[] = {EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_ALPHA_SIZE, 8, EGL_DEPTH_SIZE, 24,
                                 EGL_STENCIL_SIZE, 8, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
                                 EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_NONE};
    EGLConfig config;
    EGLint count = 0;
    if (!eglChooseConfig(e.display, attributes, &config, 1, &count) || count < 1 || !eglBindAPI(EGL_OPENGL_API)) {
      e.error = "EGL has no desktop-OpenGL configuration";
      return;
    }
    e.context = eglCreateContext(e.display, config, EGL_NO_CONTEXT, nullptr);
    if (e.context == EGL_NO_CONTEXT) e.error = "EGL could not create an OpenGL context";
  });
  return e;
}

}  // namespace

bool renderPng(const std::string& xml, const std::vector<double>& qpos, const RenderCamera& cam, const std::string& png_path,
               std::string& why) {
  static std::mutex mutex;  // one context: one render at a time
  const std::lock_guard<std::mutex> lock(mutex);
  Egl& e = egl();
  if (e.context == EGL_NO_CONTEXT) {
    why = e.error;
    return false;
  }
  if (!eglMakeCurrent(e.display, EGL_NO_SURFACE, EGL_NO_SURFACE, e.context)) {
    why = "eglMakeCurrent failed (surfaceless contexts unsupported)";
    return false;
  }
  try {
    const MujocoModel mm(xml, "render scene");
    mjModel* m = mm.model();
    mjData* d = mm.data();
    for (std::size_t i = 0; i < qpos.size() && static_cast<int>(i) < m->nq; ++i) d->qpos[i] = qpos[i];
    mj_forward(m, d);
    m->vis.global.offwidth = std::max(m->vis.global.offwidth, cam.width);
    m->vis.global.offheight = std::max(m->vis.global.offheight, cam.height);
    mjvScene scene;
    mjvCamera camera;
    mjvOption option;
    mjrContext context;
    mjv_defaultScene(&scene);
    mjv_defaultCamera(&camera);
    mjv_defaultOption(&option);
    mjr_defaultContext(&context);
    mjv_makeScene(m, &scene, 4000);
    mjr_makeContext(m, &context, mjFONTSCALE_100);
    mjr_setBuffer(mjFB_OFFSCREEN, &context);
    for (int k = 0; k < 3; ++k) camera.lookat[k] = cam.lookat_m[k];
    camera.distance = cam.distance_m;
    camera.azimuth = cam.azimuth_deg;
    camera.elevation = cam.elevation_deg;
    const mjrRect viewport = {0, 0, cam.width, cam.height};
    mjv_updateScene(m, d, &option, nullptr, &camera, mjCAT_ALL, &scene);
    mjr_render(viewport, &scene, &context);
    cv::Mat rgb(cam.height, cam.width, CV_8UC3);
    mjr_readPixels(rgb.data, nullptr, viewport, &context);
    mjr_freeContext(&context);
    mjv_freeScene(&scene);
    eglMakeCurrent(e.display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    cv::Mat bgr;
    cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
    cv::flip(bgr, bgr, 0);  // OpenGL's rows run bottom-up
    if (!cv::imwrite(png_path, bgr)) {
      why = "cannot write " + png_path;
      return false;
    }
  } catch (const std::exception& ex) {
    eglMakeCurrent(e.display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    why = ex.what();
    return false;
  }
  return true;
}

}  // namespace bioaware::physics
