// The OSMesa context: libOSMesa is loaded at run time (dlopen) and every GL entry point is taken
// from it (dlsym, then OSMesaGetProcAddress), so nothing links -lGL (with -lGL before -lOSMesa
// every GL call silently does nothing) and a machine without OSMesa gets a clear message.

#include <GL/osmesa.h>
#include <dlfcn.h>

#include <array>
#include <cstdlib>
#include <mutex>
#include <string>

#include "render/factory.h"
#include "render/gl_camera.h"

namespace evoball::render {
namespace {

constexpr const char* kOsMesaHint =
    "install Debian's libosmesa6 (apt-get install libosmesa6; libosmesa6-dev to build), or set "
    "EVOBALL_OSMESA_LIBRARY to the path of libOSMesa";

struct OsMesaApi {
  OSMesaContext (*CreateContextAttribs)(const int*, OSMesaContext) = nullptr;
  GLboolean (*MakeCurrent)(OSMesaContext, void*, GLenum, GLsizei, GLsizei) = nullptr;
  void (*DestroyContext)(OSMesaContext) = nullptr;
  OSMESAproc (*GetProcAddress)(const char*) = nullptr;
  void* library = nullptr;
  GlApi gl;
};

void* LookUp(const char* name, void* user) {
  const OsMesaApi* api = static_cast<const OsMesaApi*>(user);
  void* p = dlsym(api->library, name);
  if (p == nullptr && api->GetProcAddress != nullptr)
    p = reinterpret_cast<void*>(api->GetProcAddress(name));
  return p;
}

// Loads libOSMesa once per process; returns null and sets *why when it cannot.
const OsMesaApi* LoadOsMesa(std::string* why) {
  static std::mutex mutex;
  static bool tried = false;
  static OsMesaApi api;
  static std::string error;
  std::lock_guard<std::mutex> lock(mutex);
  if (!tried) {
    tried = true;
    const char* env = std::getenv("EVOBALL_OSMESA_LIBRARY");
    const std::string name = env != nullptr && *env != '\0' ? env : "libOSMesa.so.8";
    void* lib = dlopen(name.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (lib == nullptr && env == nullptr) lib = dlopen("libOSMesa.so", RTLD_NOW | RTLD_LOCAL);
    if (lib == nullptr) {
      const char* e = dlerror();
      error = "no off-screen GL: cannot load " + name + " (" + (e ? e : "unknown error") + "); " +
              kOsMesaHint;
    } else {
      api.library = lib;
      api.GetProcAddress =
          reinterpret_cast<OSMESAproc (*)(const char*)>(dlsym(lib, "OSMesaGetProcAddress"));
      api.CreateContextAttribs = reinterpret_cast<OSMesaContext (*)(const int*, OSMesaContext)>(
          LookUp("OSMesaCreateContextAttribs", &api));
      api.MakeCurrent =
          reinterpret_cast<GLboolean (*)(OSMesaContext, void*, GLenum, GLsizei, GLsizei)>(
              LookUp("OSMesaMakeCurrent", &api));
      api.DestroyContext =
          reinterpret_cast<void (*)(OSMesaContext)>(LookUp("OSMesaDestroyContext", &api));
      std::string missing;
      const bool ok = api.GetProcAddress != nullptr && api.CreateContextAttribs != nullptr &&
                      api.MakeCurrent != nullptr && api.DestroyContext != nullptr &&
                      ResolveGlApi(LookUp, &api, &api.gl, &missing);
      if (!ok) {
        error = "no off-screen GL: " + name + " lacks OSMesa or GL 3.0 entry points (" +
                (missing.empty() ? std::string("OSMesa*") : missing) + "); " + kOsMesaHint;
      }
    }
  }
  if (!error.empty()) {
    if (why != nullptr) *why = error;
    return nullptr;
  }
  return &api;
}

class OsMesaGlContext final : public GlContext {
 public:
  explicit OsMesaGlContext(const OsMesaApi& api) : api_(api) {
    const GlExclusive exclusive;
    const int attributes[] = {OSMESA_FORMAT,
                              OSMESA_RGBA,
                              OSMESA_DEPTH_BITS,
                              24,
                              OSMESA_PROFILE,
                              OSMESA_COMPAT_PROFILE,
                              0};
    context_ = api_.CreateContextAttribs(attributes, nullptr);
    if (context_ == nullptr)
      throw RenderUnavailable(std::string("no off-screen GL: OSMesaCreateContextAttribs failed; ") +
                              kOsMesaHint);
  }
  ~OsMesaGlContext() override {
    const GlExclusive exclusive;
    api_.DestroyContext(context_);
  }
  const char* name() const noexcept override { return "osmesa"; }
  const char* install_hint() const noexcept override { return kOsMesaHint; }

 protected:
  void MakeCurrent() noexcept override {
    // The camera draws into its own framebuffer object: the context's buffer is a token 4 x 4.
    api_.MakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, 4, 4);
  }
  void ReleaseCurrent() noexcept override {
    api_.MakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
  }

 private:
  const OsMesaApi& api_;
  OSMesaContext context_ = nullptr;
  std::array<unsigned char, 64> buffer_{};
};

}  // namespace

bool OsMesaAvailable(std::string* why) { return LoadOsMesa(why) != nullptr; }

std::unique_ptr<LineCamera> MakeOsMesaCamera(const CameraParams& camera,
                                             const world::WorldParams& world,
                                             const SceneAppearance& appearance, int refine) {
  std::string why;
  const OsMesaApi* api = LoadOsMesa(&why);
  if (api == nullptr) throw RenderUnavailable(why);
  const GlExclusive exclusive;  // from the context's creation to the camera's warm-up
  return MakeGlCamera(std::make_unique<OsMesaGlContext>(*api), api->gl, camera, world, appearance,
                      refine);
}

}  // namespace evoball::render
