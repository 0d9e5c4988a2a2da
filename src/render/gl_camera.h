#pragma once
/// @file Internal to render/: the GL entry points the camera uses, the off-screen context
/// interface (OSMesa or EGL surfaceless) and the context-independent GL camera. Includes GL
/// headers, so nothing outside src/render includes it.

#include <GL/gl.h>

#include <memory>
#include <shared_mutex>
#include <string>

#include "render/line_camera.h"
#include "world/params.h"

namespace evoball::render {

/// The GL 1.x/3.0 functions the camera calls, all resolved from the loaded GL library.
struct GlApi {
  const GLubyte* (*GetString)(GLenum) = nullptr;                           ///< glGetString
  GLenum (*GetError)() = nullptr;                                          ///< glGetError
  void (*Viewport)(GLint, GLint, GLsizei, GLsizei) = nullptr;              ///< glViewport
  void (*ClearColor)(GLfloat, GLfloat, GLfloat, GLfloat) = nullptr;        ///< glClearColor
  void (*Clear)(GLbitfield) = nullptr;                                     ///< glClear
  void (*Enable)(GLenum) = nullptr;                                        ///< glEnable
  void (*Disable)(GLenum) = nullptr;                                       ///< glDisable
  void (*DepthFunc)(GLenum) = nullptr;                                     ///< glDepthFunc
  void (*ShadeModel)(GLenum) = nullptr;                                    ///< glShadeModel
  void (*MatrixMode)(GLenum) = nullptr;                                    ///< glMatrixMode
  void (*LoadIdentity)() = nullptr;                                        ///< glLoadIdentity
  void (*EnableClientState)(GLenum) = nullptr;                             ///< glEnableClientState
  void (*DisableClientState)(GLenum) = nullptr;                            ///< glDisableClientState
  void (*VertexPointer)(GLint, GLenum, GLsizei, const void*) = nullptr;    ///< glVertexPointer
  void (*ColorPointer)(GLint, GLenum, GLsizei, const void*) = nullptr;     ///< glColorPointer
  void (*TexCoordPointer)(GLint, GLenum, GLsizei, const void*) = nullptr;  ///< glTexCoordPointer
  void (*ActiveTexture)(GLenum) = nullptr;                                 ///< glActiveTexture
  void (*ClientActiveTexture)(GLenum) = nullptr;  ///< glClientActiveTexture
  void (*AlphaFunc)(GLenum, GLclampf) = nullptr;  ///< glAlphaFunc
  /// glTexImage2D
  void (*TexImage2D)(GLenum, GLint, GLint, GLsizei, GLsizei, GLint, GLenum, GLenum,
                     const void*) = nullptr;
  void (*DrawArrays)(GLenum, GLint, GLsizei) = nullptr;  ///< glDrawArrays
  /// glReadPixels
  void (*ReadPixels)(GLint, GLint, GLsizei, GLsizei, GLenum, GLenum, void*) = nullptr;
  void (*PixelStorei)(GLenum, GLint) = nullptr;              ///< glPixelStorei
  void (*GenTextures)(GLsizei, GLuint*) = nullptr;           ///< glGenTextures
  void (*DeleteTextures)(GLsizei, const GLuint*) = nullptr;  ///< glDeleteTextures
  void (*BindTexture)(GLenum, GLuint) = nullptr;             ///< glBindTexture
  /// glTexImage1D
  void (*TexImage1D)(GLenum, GLint, GLint, GLsizei, GLint, GLenum, GLenum, const void*) = nullptr;
  void (*TexParameteri)(GLenum, GLenum, GLint) = nullptr;         ///< glTexParameteri
  void (*TexEnvi)(GLenum, GLenum, GLint) = nullptr;               ///< glTexEnvi
  void (*GenFramebuffers)(GLsizei, GLuint*) = nullptr;            ///< glGenFramebuffers
  void (*DeleteFramebuffers)(GLsizei, const GLuint*) = nullptr;   ///< glDeleteFramebuffers
  void (*BindFramebuffer)(GLenum, GLuint) = nullptr;              ///< glBindFramebuffer
  GLenum (*CheckFramebufferStatus)(GLenum) = nullptr;             ///< glCheckFramebufferStatus
  void (*GenRenderbuffers)(GLsizei, GLuint*) = nullptr;           ///< glGenRenderbuffers
  void (*DeleteRenderbuffers)(GLsizei, const GLuint*) = nullptr;  ///< glDeleteRenderbuffers
  void (*BindRenderbuffer)(GLenum, GLuint) = nullptr;             ///< glBindRenderbuffer
  /// glRenderbufferStorage
  void (*RenderbufferStorage)(GLenum, GLenum, GLsizei, GLsizei) = nullptr;
  /// glFramebufferRenderbuffer
  void (*FramebufferRenderbuffer)(GLenum, GLenum, GLenum, GLuint) = nullptr;
};

/// Looks up one GL entry point by name (null when missing); user is the loader's state.
using GlLookup = void* (*)(const char* name, void* user);

/// Resolves every GlApi member through lookup; false (and *missing names the first absent
/// function) when one is missing.
bool ResolveGlApi(GlLookup lookup, void* user, GlApi* api, std::string* missing);

/// An off-screen GL context owned by one camera. A context is current only while a camera draws
/// with it (GlDrawing), so a camera may be made on one thread, draw on another and be destroyed on
/// a third: Mesa keeps each thread's current context, and a context left current on a thread that
/// did not destroy it would be flushed after it was freed when that thread binds another.
class GlContext {
 public:
  virtual ~GlContext() = default;
  /// The implementation's name ("osmesa", "egl").
  virtual const char* name() const noexcept = 0;
  /// What to install when something fails after the context was made.
  virtual const char* install_hint() const noexcept = 0;

 protected:
  friend class GlDrawing;
  /// Makes the context current on the calling thread.
  virtual void MakeCurrent() noexcept = 0;
  /// Makes no context current on the calling thread (this one is).
  virtual void ReleaseCurrent() noexcept = 0;
};

/// Every context of a process draws through the one llvmpipe screen of Mesa, which is not safe
/// against a context being created or destroyed on one thread while another draws (Mesa 22.3.6:
/// ThreadSanitizer reports one context's destruction locking a fence mutex that a draw on
/// another thread destroys, and such draws crash now and then), and whose first frames compile
/// shaders through LLVM's lazily made globals. Making a camera (its context, set-up and warm-up
/// frames, which compile the shaders) and destroying a context hold this mutex exclusively
/// (GlExclusive); drawing holds it shared (GlDrawing).
std::shared_mutex& GlContextsMutex() noexcept;

/// Holds GlContextsMutex exclusively for its scope, unless the calling thread already does.
class GlExclusive {
 public:
  /// Takes the exclusive hold (or counts one more on this thread).
  GlExclusive();
  /// Gives it back when this was the thread's outermost one.
  ~GlExclusive();
  GlExclusive(const GlExclusive&) = delete;
  GlExclusive& operator=(const GlExclusive&) = delete;
};

/// While it lives, the calling thread draws with context: a shared hold on GlContextsMutex (none
/// when the thread holds it exclusively) and the context current, both released at the end.
class GlDrawing {
 public:
  /// Takes the hold, then makes context current.
  explicit GlDrawing(GlContext& context) noexcept;
  /// Releases the context, then the hold.
  ~GlDrawing();
  GlDrawing(const GlDrawing&) = delete;
  GlDrawing& operator=(const GlDrawing&) = delete;

 private:
  GlContext& context_;
  bool shared_ = false;  // whether this holds GlContextsMutex shared
};

/// A line camera drawing through an already made context and its GL functions (the context must
/// offer GL 3.0 framebuffer objects and fixed-function vertex arrays). Throws RenderUnavailable
/// when the GL set-up fails. refine (odd, >= 1) draws into a framebuffer refine times finer
/// along each axis and reads each sample from the centre of its middle fine pixel: the same
/// sample points, with the rasteriser's vertex grid (1/256 of a framebuffer pixel in llvmpipe)
/// refine times finer; 1 for the camera itself, larger for a more exact reference in tests.
std::unique_ptr<LineCamera> MakeGlCamera(std::unique_ptr<GlContext> context, const GlApi& gl,
                                         const CameraParams& camera,
                                         const world::WorldParams& world,
                                         const SceneAppearance& appearance, int refine = 1);

/// OSMesa: a camera with its own context ($EVOBALL_OSMESA_LIBRARY or libOSMesa.so.8); throws
/// RenderUnavailable with what to install. refine as for MakeGlCamera.
std::unique_ptr<LineCamera> MakeOsMesaCamera(const CameraParams& camera,
                                             const world::WorldParams& world,
                                             const SceneAppearance& appearance, int refine = 1);
/// True when libOSMesa loads with every entry point; otherwise *why says what to install.
bool OsMesaAvailable(std::string* why);

/// EGL surfaceless (EGL_MESA_platform_surfaceless): a camera with its own context
/// ($EVOBALL_EGL_LIBRARY or libEGL.so.1); throws RenderUnavailable with what to install.
std::unique_ptr<LineCamera> MakeEglCamera(const CameraParams& camera,
                                          const world::WorldParams& world,
                                          const SceneAppearance& appearance);
/// True when a surfaceless EGL display initialises; otherwise *why says what to install.
bool EglAvailable(std::string* why);

}  // namespace evoball::render
