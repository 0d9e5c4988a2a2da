// The EGL surfaceless context (EGL_MESA_platform_surfaceless, Debian's libegl-mesa0 through
// glvnd's libEGL): no display, no window, no pbuffer; the camera draws into its own framebuffer
// object. libEGL is loaded at run time (dlopen) and every GL entry point comes from
// eglGetProcAddress, so nothing links libEGL or libGL and no EGL header is needed: the few EGL
// types and constants used are declared here (values from the Khronos registry's egl.h/eglext.h).

#include <dlfcn.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <string>
#include <type_traits>

#include "render/factory.h"
#include "render/gl_camera.h"

namespace evoball::render {
namespace {

using EGLDisplay = void*;
using EGLConfig = void*;
using EGLContext = void*;
using EGLSurface = void*;
using EGLint = std::int32_t;
using EGLBoolean = unsigned int;
using EGLenum = unsigned int;
using EGLAttrib = std::intptr_t;

constexpr EGLenum kPlatformSurfacelessMesa = 0x31DD;  // EGL_PLATFORM_SURFACELESS_MESA
constexpr EGLenum kOpenGlApi = 0x30A2;                // EGL_OPENGL_API
constexpr EGLint kNone = 0x3038;                      // EGL_NONE
constexpr EGLint kSurfaceType = 0x3033;               // EGL_SURFACE_TYPE
constexpr EGLint kPbufferBit = 0x0001;                // EGL_PBUFFER_BIT
constexpr EGLint kRenderableType = 0x3040;            // EGL_RENDERABLE_TYPE
constexpr EGLint kOpenGlBit = 0x0008;                 // EGL_OPENGL_BIT
constexpr EGLint kContextMajorVersion = 0x3098;       // EGL_CONTEXT_MAJOR_VERSION
constexpr EGLint kContextMinorVersion = 0x30FB;       // EGL_CONTEXT_MINOR_VERSION
constexpr EGLint kContextProfileMask = 0x30FD;        // EGL_CONTEXT_OPENGL_PROFILE_MASK
constexpr EGLint kCompatibilityProfileBit = 0x0002;   // EGL_CONTEXT_OPENGL_COMPATIBILITY_...
constexpr EGLint kExtensions = 0x3055;                // EGL_EXTENSIONS

constexpr const char* kEglHint =
    "install Debian's libegl1 and libegl-mesa0 (apt-get install libegl1 libegl-mesa0), or set "
    "EVOBALL_EGL_LIBRARY to the path of libEGL";

struct EglApi {
  void* (*GetProcAddress)(const char*) = nullptr;
  EGLDisplay (*GetPlatformDisplay)(EGLenum, void*, const EGLAttrib*) = nullptr;
  EGLBoolean (*Initialize)(EGLDisplay, EGLint*, EGLint*) = nullptr;
  EGLBoolean (*BindApi)(EGLenum) = nullptr;
  EGLBoolean (*ChooseConfig)(EGLDisplay, const EGLint*, EGLConfig*, EGLint, EGLint*) = nullptr;
  EGLContext (*CreateContext)(EGLDisplay, EGLConfig, EGLContext, const EGLint*) = nullptr;
  EGLBoolean (*DestroyContext)(EGLDisplay, EGLContext) = nullptr;
  EGLBoolean (*MakeCurrent)(EGLDisplay, EGLSurface, EGLSurface, EGLContext) = nullptr;
  const char* (*QueryString)(EGLDisplay, EGLint) = nullptr;
  EGLint (*GetError)() = nullptr;
  EGLDisplay display = nullptr;
  EGLConfig config = nullptr;
  GlApi gl;
};

void* LookUpGl(const char* name, void* user) {
  return static_cast<const EglApi*>(user)->GetProcAddress(name);
}

std::string Hex(EGLint v) {
  char buffer[16];
  std::snprintf(buffer, sizeof buffer, "0x%04X", static_cast<unsigned>(v));
  return buffer;
}

// Loads libEGL and initialises the surfaceless display once per process; returns null and sets
// *why when it cannot.
const EglApi* LoadEgl(std::string* why) {
  static std::mutex mutex;
  static bool tried = false;
  static EglApi api;
  static std::string error;
  std::lock_guard<std::mutex> lock(mutex);
  if (!tried) {
    tried = true;
    const char* env = std::getenv("EVOBALL_EGL_LIBRARY");
    const std::string name = env != nullptr && *env != '\0' ? env : "libEGL.so.1";
    void* lib = dlopen(name.c_str(), RTLD_NOW | RTLD_LOCAL);
    auto fail = [&](const std::string& what) {
      error = "no off-screen GL: EGL " + what + "; " + kEglHint;
    };
    if (lib == nullptr) {
      const char* e = dlerror();
      fail("cannot load " + name + " (" + (e ? e : "unknown error") + ")");
    } else {
      auto sym = [&](const char* n, auto* f) {
        *f = reinterpret_cast<std::remove_pointer_t<decltype(f)>>(dlsym(lib, n));
        return *f != nullptr;
      };
      bool ok = sym("eglGetProcAddress", &api.GetProcAddress);
      ok = sym("eglInitialize", &api.Initialize) && ok;
      ok = sym("eglBindAPI", &api.BindApi) && ok;
      ok = sym("eglChooseConfig", &api.ChooseConfig) && ok;
      ok = sym("eglCreateContext", &api.CreateContext) && ok;
      ok = sym("eglDestroyContext", &api.DestroyContext) && ok;
      ok = sym("eglMakeCurrent", &api.MakeCurrent) && ok;
      ok = sym("eglQueryString", &api.QueryString) && ok;
      ok = sym("eglGetError", &api.GetError) && ok;
      if (ok && !sym("eglGetPlatformDisplay", &api.GetPlatformDisplay))
        api.GetPlatformDisplay = reinterpret_cast<decltype(api.GetPlatformDisplay)>(
            api.GetProcAddress("eglGetPlatformDisplayEXT"));
      const char* client = ok ? api.QueryString(nullptr, kExtensions) : nullptr;
      std::string missing;
      EGLint configs = 0;
      if (!ok || api.GetPlatformDisplay == nullptr) {
        fail(name + " lacks EGL 1.4/1.5 entry points");
      } else if (client == nullptr ||
                 std::string(client).find("EGL_MESA_platform_surfaceless") == std::string::npos) {
        fail("has no EGL_MESA_platform_surfaceless (client extensions: " +
             std::string(client ? client : "none") + ")");
      } else if ((api.display = api.GetPlatformDisplay(kPlatformSurfacelessMesa, nullptr,
                                                       nullptr)) == nullptr) {
        fail("surfaceless display unavailable (error " + Hex(api.GetError()) + ")");
      } else if (!api.Initialize(api.display, nullptr, nullptr)) {
        fail("eglInitialize failed on the surfaceless display (error " + Hex(api.GetError()) + ")");
      } else if (!api.BindApi(kOpenGlApi)) {
        fail("cannot bind desktop OpenGL (error " + Hex(api.GetError()) + ")");
      } else {
        const EGLint attributes[] = {kSurfaceType, kPbufferBit, kRenderableType, kOpenGlBit, kNone};
        if (!api.ChooseConfig(api.display, attributes, &api.config, 1, &configs) || configs < 1) {
          fail("no desktop-OpenGL config on the surfaceless display");
        } else if (!ResolveGlApi(LookUpGl, &api, &api.gl, &missing)) {
          fail("eglGetProcAddress has no " + missing);
        }
      }
    }
  }
  if (!error.empty()) {
    if (why != nullptr) *why = error;
    return nullptr;
  }
  return &api;
}

class EglGlContext final : public GlContext {
 public:
  explicit EglGlContext(const EglApi& api) : api_(api) {
    const GlExclusive exclusive;
    api_.BindApi(kOpenGlApi);  // the bound API is per thread
    const EGLint attributes[] = {
        kContextMajorVersion,     3,    kContextMinorVersion, 0, kContextProfileMask,
        kCompatibilityProfileBit, kNone};
    context_ = api_.CreateContext(api_.display, api_.config, nullptr, attributes);
    if (context_ == nullptr)
      throw RenderUnavailable(
          "no off-screen GL: eglCreateContext (OpenGL 3.0 compatibility) "
          "failed (error " +
          Hex(api_.GetError()) + "); " + kEglHint);
  }
  ~EglGlContext() override {
    const GlExclusive exclusive;
    api_.DestroyContext(api_.display, context_);
  }
  const char* name() const noexcept override { return "egl"; }
  const char* install_hint() const noexcept override { return kEglHint; }

 protected:
  // The current context is per thread and per bound API: bind desktop GL first (the default on
  // a new thread is GLES).
  void MakeCurrent() noexcept override {
    api_.BindApi(kOpenGlApi);
    api_.MakeCurrent(api_.display, nullptr, nullptr, context_);
  }
  void ReleaseCurrent() noexcept override {
    api_.BindApi(kOpenGlApi);
    api_.MakeCurrent(api_.display, nullptr, nullptr, nullptr);
  }

 private:
  const EglApi& api_;
  EGLContext context_ = nullptr;
};

}  // namespace

bool EglAvailable(std::string* why) { return LoadEgl(why) != nullptr; }

std::unique_ptr<LineCamera> MakeEglCamera(const CameraParams& camera,
                                          const world::WorldParams& world,
                                          const SceneAppearance& appearance) {
  std::string why;
  const EglApi* api = LoadEgl(&why);
  if (api == nullptr) throw RenderUnavailable(why);
  const GlExclusive exclusive;  // from the context's creation to the camera's warm-up
  return MakeGlCamera(std::make_unique<EglGlContext>(*api), api->gl, camera, world, appearance);
}

}  // namespace evoball::render
