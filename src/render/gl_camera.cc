// The context-independent GL line camera. Every view (a still frame, or each sub-frame of a
// motion-blurred one) is transformed to clip space on the CPU and clipped to the vertical field,
// then mapped into its own band of rows of one float framebuffer, so a whole blurred frame is
// three draw calls (untextured walls and floor, the striped goal, the ball impostors) and one
// read-back however many sub-frames it has (llvmpipe's work per draw call and its drawn,
// scissored clears were what made blurred frames slow; docs/camera.md, Speed). The GL pipeline
// itself runs with identity matrices.

#include "render/gl_camera.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <string>
#include <type_traits>
#include <vector>

#include "core/error.h"
#include "render/camera_model.h"
#include "render/factory.h"
#include "render/view_camera.h"

#ifndef GL_R32F
#define GL_R32F 0x822E
#endif
#ifndef GL_CLAMP_TO_EDGE
#define GL_CLAMP_TO_EDGE 0x812F
#endif
#ifndef GL_DEPTH_COMPONENT24
#define GL_DEPTH_COMPONENT24 0x81A6
#endif
#ifndef GL_TEXTURE0
#define GL_TEXTURE0 0x84C0
#define GL_TEXTURE1 0x84C1
#endif
#ifndef GL_FRAMEBUFFER
#define GL_FRAMEBUFFER 0x8D40
#define GL_RENDERBUFFER 0x8D41
#define GL_COLOR_ATTACHMENT0 0x8CE0
#define GL_DEPTH_ATTACHMENT 0x8D00
#define GL_FRAMEBUFFER_COMPLETE 0x8CD5
#endif

namespace evoball::render {

std::shared_mutex& GlContextsMutex() noexcept {
  static std::shared_mutex mutex;
  return mutex;
}

namespace {

thread_local int exclusive_depth = 0;  // GlExclusive scopes open on this thread

}  // namespace

GlExclusive::GlExclusive() {
  if (exclusive_depth++ == 0) GlContextsMutex().lock();
}

GlExclusive::~GlExclusive() {
  if (--exclusive_depth == 0) GlContextsMutex().unlock();
}

GlDrawing::GlDrawing(GlContext& context) noexcept : context_(context) {
  if (exclusive_depth == 0) {
    GlContextsMutex().lock_shared();
    shared_ = true;
  }
  context_.MakeCurrent();
}

GlDrawing::~GlDrawing() {
  context_.ReleaseCurrent();
  if (shared_) GlContextsMutex().unlock_shared();
}

bool ResolveGlApi(GlLookup lookup, void* user, GlApi* api, std::string* missing) {
  bool ok = true;
  auto get = [&](const char* name, auto* f) {
    void* p = lookup(name, user);
    *f = reinterpret_cast<std::remove_pointer_t<decltype(f)>>(p);
    if (p == nullptr && ok) {
      ok = false;
      if (missing != nullptr) *missing = name;
    }
  };
  get("glGetString", &api->GetString);
  get("glGetError", &api->GetError);
  get("glViewport", &api->Viewport);
  get("glClearColor", &api->ClearColor);
  get("glClear", &api->Clear);
  get("glEnable", &api->Enable);
  get("glDisable", &api->Disable);
  get("glDepthFunc", &api->DepthFunc);
  get("glShadeModel", &api->ShadeModel);
  get("glMatrixMode", &api->MatrixMode);
  get("glLoadIdentity", &api->LoadIdentity);
  get("glEnableClientState", &api->EnableClientState);
  get("glDisableClientState", &api->DisableClientState);
  get("glVertexPointer", &api->VertexPointer);
  get("glColorPointer", &api->ColorPointer);
  get("glTexCoordPointer", &api->TexCoordPointer);
  get("glActiveTexture", &api->ActiveTexture);
  get("glClientActiveTexture", &api->ClientActiveTexture);
  get("glAlphaFunc", &api->AlphaFunc);
  get("glTexImage2D", &api->TexImage2D);
  get("glDrawArrays", &api->DrawArrays);
  get("glReadPixels", &api->ReadPixels);
  get("glPixelStorei", &api->PixelStorei);
  get("glGenTextures", &api->GenTextures);
  get("glDeleteTextures", &api->DeleteTextures);
  get("glBindTexture", &api->BindTexture);
  get("glTexImage1D", &api->TexImage1D);
  get("glTexParameteri", &api->TexParameteri);
  get("glTexEnvi", &api->TexEnvi);
  get("glGenFramebuffers", &api->GenFramebuffers);
  get("glDeleteFramebuffers", &api->DeleteFramebuffers);
  get("glBindFramebuffer", &api->BindFramebuffer);
  get("glCheckFramebufferStatus", &api->CheckFramebufferStatus);
  get("glGenRenderbuffers", &api->GenRenderbuffers);
  get("glDeleteRenderbuffers", &api->DeleteRenderbuffers);
  get("glBindRenderbuffer", &api->BindRenderbuffer);
  get("glRenderbufferStorage", &api->RenderbufferStorage);
  get("glFramebufferRenderbuffer", &api->FramebufferRenderbuffer);
  return ok;
}

namespace {

constexpr double kNear = 0.004;  // m
constexpr double kFar = 4.0;     // m
// The ball is an impostor: a square on the plane of its tangent circle (whose projection is
// exactly the sphere's silhouette), cut to the disc by an alpha-tested texture and shaded per
// vertex of a kBallGrid x kBallGrid mesh from the sphere's normals.
constexpr int kBallGrid = 3;
constexpr int kBallVertices = kBallGrid * kBallGrid * 4;  // quads
constexpr int kDiscTexels = 512;
constexpr int kCoverageRows = 64;
// Clipped by the two planes of the vertical field, a quad has at most 6 corners (4 triangles)
// and a triangle 5 (3 triangles): a quad clipped as two triangles gives at most 18 vertices.
constexpr int kClippedPerQuad = 18;

// A scene vertex in world coordinates with its attributes.
struct SceneVertex {
  Vec3 p{0.0, 0.0, 0.0};    // m
  double grey = 0.0;        // unit-light irradiance factor (reflectance x light)
  double s = 0.0;           // stripe texture coordinate
  double u = 0.5, v = 0.5;  // disc texture coordinates
};

// A vertex as GL receives it: clip coordinates and attributes.
struct GlVertex {
  float clip[4];
  float grey[3];
  float s;
  float uv[2];
};

// A vertex during clipping: clip coordinates and attributes in double.
struct ClipVertex {
  double c[4];
  double grey, s, u, v;
};

ClipVertex Lerp(const ClipVertex& a, const ClipVertex& b, double t) noexcept {
  ClipVertex r;
  for (int i = 0; i < 4; ++i) r.c[i] = a.c[i] + t * (b.c[i] - a.c[i]);
  r.grey = a.grey + t * (b.grey - a.grey);
  r.s = a.s + t * (b.s - a.s);
  r.u = a.u + t * (b.u - a.u);
  r.v = a.v + t * (b.v - a.v);
  return r;
}

// Clips polygon in[0..n) to sign * y <= w (Sutherland-Hodgman in homogeneous coordinates).
int ClipPlane(const ClipVertex* in, int n, double sign, ClipVertex* out) noexcept {
  int m = 0;
  for (int i = 0; i < n; ++i) {
    const ClipVertex& a = in[i];
    const ClipVertex& b = in[(i + 1) % n];
    const double da = a.c[3] - sign * a.c[1], db = b.c[3] - sign * b.c[1];
    if (da >= 0.0) out[m++] = a;
    if ((da >= 0.0) != (db >= 0.0)) out[m++] = Lerp(a, b, da / (da - db));
  }
  return m;
}

class GlCamera final : public ViewCamera {
 public:
  GlCamera(std::unique_ptr<GlContext> context, const GlApi& gl, const CameraParams& camera,
           const world::WorldParams& world, const SceneAppearance& appearance, int refine)
      : ViewCamera(camera, world, appearance),
        context_(std::move(context)),
        gl_(gl),
        refine_(refine) {
    EVOBALL_CHECK(refine_ >= 1 && refine_ % 2 == 1 && optics_.rows * max_views_ * refine_ <= 16384,
                  "refine must be odd, >= 1, and keep the framebuffer within 16384 rows");
    fb_columns_ = optics_.columns * refine_;
    fbo_height_ = std::max(optics_.rows * max_views_ * refine_, kCoverageRows);
    {
      const GlDrawing drawing(*context_);
      const char* version = reinterpret_cast<const char*>(gl_.GetString(GL_VERSION));
      if (version == nullptr || std::atof(version) < 3.0)
        throw RenderUnavailable(std::string("no off-screen GL 3.0 (") + context_->name() +
                                " reports " + (version ? version : "nothing") + "); " +
                                context_->install_hint());
      SetUpGl();
      BuildScene();
    }
    colour_.resize(static_cast<std::size_t>(fb_columns_) * fbo_height_);
    depth_.resize(colour_.size());
    column_sum_.resize(optics_.columns);
    // warm-up: the first frame compiles llvmpipe's shaders (~35 ms); later frames are fast.
    Frame frame;
    Rng rng(0);
    const Pose2 pose{0.5 * world_.pitch.length_m, 0.5 * world_.pitch.width_m, 0.0};
    const Vec2 ball = pose.Position() + Vec2(0.2, 0.0);
    Render(pose, &ball, Lighting{}, rng, &frame);
    Lighting shaded;
    shaded.patches.push_back({ball, 0.05, 0.5, 0.01});
    Render(pose, &ball, shaded, rng, &frame);
    std::vector<double> coverage;
    Coverage(pose, &ball, SceneObject::kBall, 30.0, &coverage);
    Coverage(pose, &ball, SceneObject::kGoal, 30.0, &coverage);
  }

  // No GL calls here: destroying the context frees its framebuffers and textures, and the
  // camera may be destroyed on a thread other than the one that used it (dataset workers).
  ~GlCamera() override = default;

  void Coverage(const Pose2& robot, const Vec2* ball, SceneObject object, double half_height_deg,
                std::vector<double>* out) noexcept override {
    const GlDrawing drawing(*context_);
    out->assign(static_cast<std::size_t>(optics_.pixels), 0.0);
    if (object == SceneObject::kBall && ball == nullptr) return;
    const int rows = kCoverageRows;
    const double tan_v = std::tan(DegToRad(std::clamp(half_height_deg, 0.1, 80.0)));
    gl_.ClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    UseFramebuffer(rows);
    gl_.Disable(GL_DEPTH_TEST);
    gl_.Clear(GL_COLOR_BUFFER_BIT);
    gl_.Viewport(0, 0, optics_.columns, rows);
    const CameraPlacement cam = PlaceCamera(world_.robot, robot);
    const Eigen::Matrix4d m = ViewProjection(cam, tan_v);
    int counts[3] = {0, 0, 0};
    if (object == SceneObject::kGoal) {
      counts[0] = EmitQuads(goal_, m, 0, 1, true, Region(0));
    } else {
      const int n = BuildBall(cam, *ball, -1.0);
      counts[2] = EmitQuads(std::span(ball_.data(), n), m, 0, 1, true, Region(2));
    }
    DrawRegions(counts);
    gl_.ReadPixels(0, 0, optics_.columns, rows, GL_RED, GL_FLOAT, colour_.data());
    const int s = camera_.oversample;
    for (int c = 0; c < optics_.columns; ++c) {
      bool hit = false;
      for (int r = 0; r < rows && !hit; ++r) hit = colour_[r * optics_.columns + c] > 0.5f;
      if (hit) (*out)[optics_.column_pixel[c]] += 1.0 / s;
    }
  }

  const char* name() const noexcept override { return context_->name(); }

 private:
  void SetUpGl() {
    const std::string hint = context_->install_hint();
    // Framebuffers of 1, 2, 4, ... bands up to every view (the smallest that holds a frame is
    // used): clearing a whole framebuffer is llvmpipe's fast clear, a scissored clear is drawn.
    // The coverage query's framebuffer (kCoverageRows) slots in by height.
    for (int bands = 1;; bands *= 2) {
      heights_.push_back(optics_.rows * std::min(bands, max_views_) * refine_);
      if (bands >= max_views_) break;
    }
    heights_.push_back(kCoverageRows);
    std::sort(heights_.begin(), heights_.end());
    heights_.erase(std::unique(heights_.begin(), heights_.end()), heights_.end());
    const int count = static_cast<int>(heights_.size());
    fbos_.resize(count);
    renderbuffers_.resize(2 * count);
    gl_.GenFramebuffers(count, fbos_.data());
    gl_.GenRenderbuffers(2 * count, renderbuffers_.data());
    for (int i = 0; i < count; ++i) {
      gl_.BindFramebuffer(GL_FRAMEBUFFER, fbos_[i]);
      gl_.BindRenderbuffer(GL_RENDERBUFFER, renderbuffers_[2 * i]);
      gl_.RenderbufferStorage(GL_RENDERBUFFER, GL_R32F, fb_columns_, heights_[i]);
      gl_.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                                  renderbuffers_[2 * i]);
      gl_.BindRenderbuffer(GL_RENDERBUFFER, renderbuffers_[2 * i + 1]);
      gl_.RenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, fb_columns_, heights_[i]);
      gl_.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER,
                                  renderbuffers_[2 * i + 1]);
      if (gl_.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
        throw RenderUnavailable(std::string(context_->name()) +
                                " cannot make a float framebuffer; " + hint);
    }
    bound_fbo_ = count - 1;
    gl_.PixelStorei(GL_PACK_ALIGNMENT, 1);
    gl_.Disable(GL_DITHER);
    gl_.Disable(GL_LIGHTING);
    gl_.Disable(GL_CULL_FACE);
    gl_.Disable(GL_SCISSOR_TEST);
    gl_.DepthFunc(GL_LESS);
    gl_.ShadeModel(GL_SMOOTH);
    gl_.MatrixMode(GL_PROJECTION);
    gl_.LoadIdentity();
    gl_.MatrixMode(GL_MODELVIEW);
    gl_.LoadIdentity();
    if (gl_.GetError() != GL_NO_ERROR)
      throw RenderUnavailable(std::string(context_->name()) + " GL set-up failed; " + hint);
  }

  // Appends a quad a-b-c-d with a grey factor and stripe coordinates (sa at a and d).
  static void Quad(std::vector<SceneVertex>* to, const Vec3& a, const Vec3& b, const Vec3& c,
                   const Vec3& d, double grey, double sa, double sb) {
    const Vec3 p[4] = {a, b, c, d};
    const double s[4] = {sa, sb, sb, sa};
    for (int i = 0; i < 4; ++i) to->push_back({p[i], grey, s[i], 0.5, 0.5});
  }

  void BuildScene() {
    const world::PitchParams& pitch = world_.pitch;
    const double l = pitch.length_m, w = pitch.width_m, h = pitch.wall_height_m;
    const double wall = Grey(camera_, appearance_.wall) * OverheadLight(appearance_, 0.0);
    const double floor = Grey(camera_, appearance_.floor) * OverheadLight(appearance_, 1.0);
    const double vertical = OverheadLight(appearance_, 0.0);
    // texture: texel 0 white (unused), texels 1.. the goal's stripes.
    const double stripes = pitch.goal_width_m / pitch.goal_stripe_m;
    const int n_stripes = static_cast<int>(std::ceil(stripes - 1e-9));
    const int texels = n_stripes + 1;
    std::vector<float> texture(static_cast<std::size_t>(texels), 1.0f);
    for (int i = 0; i < n_stripes; ++i) {
      const bool black = (i % 2 == 0) == appearance_.goal_starts_black;
      texture[i + 1] =
          static_cast<float>(Grey(camera_, black ? appearance_.goal_black : appearance_.goal_blue));
    }
    gl_.ActiveTexture(GL_TEXTURE0);
    gl_.GenTextures(1, &texture_);
    gl_.BindTexture(GL_TEXTURE_1D, texture_);
    gl_.TexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    gl_.TexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    gl_.TexParameteri(GL_TEXTURE_1D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    gl_.TexImage1D(GL_TEXTURE_1D, 0, GL_R32F, texels, 0, GL_RED, GL_FLOAT, texture.data());
    gl_.TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);

    Quad(&plain_, {0, 0, 0}, {l, 0, 0}, {l, w, 0}, {0, w, 0}, floor, 0, 0);
    Quad(&plain_, {0, 0, 0}, {0, w, 0}, {0, w, h}, {0, 0, h}, wall, 0, 0);  // x = 0
    Quad(&plain_, {0, 0, 0}, {l, 0, 0}, {l, 0, h}, {0, 0, h}, wall, 0, 0);  // y = 0
    Quad(&plain_, {0, w, 0}, {l, w, 0}, {l, w, h}, {0, w, h}, wall, 0, 0);  // y = w
    const double g0 = pitch.GoalCentre().y() - 0.5 * pitch.goal_width_m;
    const double g1 = g0 + pitch.goal_width_m;
    const double gh = std::min(pitch.goal_height_m, h);
    Quad(&plain_, {l, 0, 0}, {l, g0, 0}, {l, g0, h}, {l, 0, h}, wall, 0, 0);
    Quad(&plain_, {l, g1, 0}, {l, w, 0}, {l, w, h}, {l, g1, h}, wall, 0, 0);
    if (gh < h) Quad(&plain_, {l, g0, gh}, {l, g1, gh}, {l, g1, h}, {l, g0, h}, wall, 0, 0);
    Quad(&goal_, {l, g0, 0}, {l, g1, 0}, {l, g1, gh}, {l, g0, gh}, vertical, 1.0 / texels,
         (1.0 + stripes) / texels);
    ball_.resize(kBallVertices);
    ball_grey_ = Grey(camera_, appearance_.ball);
    background_ = Grey(camera_, appearance_.background);
    // output regions: plain, goal, ball, each for max_views_ views.
    const int per_view[3] = {static_cast<int>(plain_.size()), static_cast<int>(goal_.size()),
                             kBallVertices};
    int offset = 0;
    for (int i = 0; i < 3; ++i) {
      region_offset_[i] = offset;
      offset += per_view[i] / 4 * kClippedPerQuad * max_views_;
    }
    vertices_.resize(static_cast<std::size_t>(offset));
    gl_.EnableClientState(GL_VERTEX_ARRAY);
    gl_.EnableClientState(GL_COLOR_ARRAY);
    gl_.ClientActiveTexture(GL_TEXTURE0);
    gl_.EnableClientState(GL_TEXTURE_COORD_ARRAY);
    // unit 1: the ball's disc as alpha.
    std::vector<unsigned char> disc(static_cast<std::size_t>(kDiscTexels) * kDiscTexels);
    const double half = 0.5 * kDiscTexels;
    for (int j = 0; j < kDiscTexels; ++j)
      for (int i = 0; i < kDiscTexels; ++i) {
        const double x = i + 0.5 - half, y = j + 0.5 - half;
        disc[static_cast<std::size_t>(j) * kDiscTexels + i] =
            x * x + y * y <= half * half ? 255 : 0;
      }
    gl_.ActiveTexture(GL_TEXTURE1);
    gl_.GenTextures(1, &disc_texture_);
    gl_.BindTexture(GL_TEXTURE_2D, disc_texture_);
    gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    gl_.TexImage2D(GL_TEXTURE_2D, 0, GL_ALPHA, kDiscTexels, kDiscTexels, 0, GL_ALPHA,
                   GL_UNSIGNED_BYTE, disc.data());
    gl_.TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    gl_.ClientActiveTexture(GL_TEXTURE1);
    gl_.EnableClientState(GL_TEXTURE_COORD_ARRAY);
    gl_.ClientActiveTexture(GL_TEXTURE0);
    gl_.ActiveTexture(GL_TEXTURE0);
    gl_.AlphaFunc(GL_GREATER, 0.5f);
    if (gl_.GetError() != GL_NO_ERROR)
      throw RenderUnavailable(std::string(context_->name()) + " texture set-up failed; " +
                              context_->install_hint());
  }

  // Binds the smallest framebuffer with at least rows rows.
  void UseFramebuffer(int rows) noexcept {
    int i = 0;
    while (heights_[i] < rows) ++i;
    if (i != bound_fbo_) gl_.BindFramebuffer(GL_FRAMEBUFFER, fbos_[i]);
    bound_fbo_ = i;
  }

  GlVertex* Region(int i) noexcept { return vertices_.data() + region_offset_[i]; }

  // Points the vertex arrays at base. Each draw starts its arrays at its own region (first
  // vertex 0): Mesa uploads client arrays from the pointer up to the last vertex drawn.
  void PointArraysAt(const GlVertex* base) noexcept {
    const GLsizei stride = sizeof(GlVertex);
    gl_.VertexPointer(4, GL_FLOAT, stride, base->clip);
    gl_.ColorPointer(3, GL_FLOAT, stride, base->grey);
    gl_.TexCoordPointer(1, GL_FLOAT, stride, &base->s);
    gl_.ClientActiveTexture(GL_TEXTURE1);
    gl_.TexCoordPointer(2, GL_FLOAT, stride, base->uv);
    gl_.ClientActiveTexture(GL_TEXTURE0);
  }

  // Draws the plain, goal and ball regions (counts vertices each) with their texture state.
  void DrawRegions(const int counts[3]) noexcept {
    if (counts[0] > 0) {
      PointArraysAt(Region(0));
      gl_.DrawArrays(GL_TRIANGLES, 0, counts[0]);
    }
    if (counts[1] > 0) {
      PointArraysAt(Region(1));
      gl_.Enable(GL_TEXTURE_1D);
      gl_.DrawArrays(GL_TRIANGLES, 0, counts[1]);
      gl_.Disable(GL_TEXTURE_1D);
    }
    if (counts[2] > 0) {
      PointArraysAt(Region(2));
      gl_.ActiveTexture(GL_TEXTURE1);
      gl_.Enable(GL_TEXTURE_2D);
      gl_.Enable(GL_ALPHA_TEST);
      gl_.DrawArrays(GL_TRIANGLES, 0, counts[2]);
      gl_.Disable(GL_ALPHA_TEST);
      gl_.Disable(GL_TEXTURE_2D);
      gl_.ActiveTexture(GL_TEXTURE0);
    }
  }

  // Writes the camera-facing cap of the ball into ball_ as quads; returns the vertex count (0 when
  // the ball is hidden behind or outside the vertical band given by tan_v, or when tan_v < 0 the
  // ball is only culled behind the camera).
  int BuildBall(const CameraPlacement& cam, const Vec2& ball_xy, double tan_v) noexcept {
    BallDisc disc;
    if (!SeeBallDisc(cam, ball_xy, world_.ball.radius_m, optics_.tan_half_h, tan_v, &disc))
      return 0;
    const Vec3& axis = disc.axis;
    const Vec3& e1 = disc.e1;
    const Vec3& e2 = disc.e2;
    const Vec3& disc_centre = disc.disc_centre;
    const double disc_radius = disc.disc_radius;
    const double cap = disc.cap;
    constexpr int kSide = kBallGrid + 1;
    std::array<SceneVertex, kSide * kSide> grid;
    for (int gj = 0; gj < kSide; ++gj) {
      for (int gi = 0; gi < kSide; ++gi) {
        const double u = -1.0 + 2.0 * gi / kBallGrid, v = -1.0 + 2.0 * gj / kBallGrid;
        // shade with the normal of the sphere point seen there (polar angle linear in radius).
        const double rho = std::min(1.0, std::hypot(u, v));
        const double a = rho * cap;
        const double inv = rho > 0.0 ? 1.0 / std::hypot(u, v) : 0.0;
        const Vec3 nrm = std::cos(a) * axis + std::sin(a) * inv * (u * e1 + v * e2);
        grid[gj * kSide + gi] = {disc_centre + disc_radius * (u * e1 + v * e2),
                                 ball_grey_ * OverheadLight(appearance_, nrm.z()), 0.0,
                                 0.5 * (u + 1.0), 0.5 * (v + 1.0)};
      }
    }
    int n = 0;
    for (int gj = 0; gj < kBallGrid; ++gj) {
      for (int gi = 0; gi < kBallGrid; ++gi) {
        const int a = gj * kSide + gi;
        for (int corner : {a, a + 1, a + kSide + 1, a + kSide}) ball_[n++] = grid[corner];
      }
    }
    return n;
  }

  // Clip-space matrix (glFrustum over the horizontal field and +-tan_v, times the view).
  Eigen::Matrix4d ViewProjection(const CameraPlacement& cam, double tan_v) const noexcept {
    const double x = kNear * optics_.tan_half_h, y = kNear * tan_v;
    Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
    p(0, 0) = kNear / x;
    p(1, 1) = kNear / y;
    p(2, 2) = -(kFar + kNear) / (kFar - kNear);
    p(2, 3) = -2.0 * kFar * kNear / (kFar - kNear);
    p(3, 2) = -1.0;
    const double c = std::cos(cam.yaw), s = std::sin(cam.yaw);
    const Vec3 right(s, -c, 0.0), up(0.0, 0.0, 1.0), back(-c, -s, 0.0);
    const Vec3& o = cam.position;
    Eigen::Matrix4d v = Eigen::Matrix4d::Identity();
    v.block<1, 3>(0, 0) = right.transpose();
    v.block<1, 3>(1, 0) = up.transpose();
    v.block<1, 3>(2, 0) = back.transpose();
    v(0, 3) = -right.dot(o);
    v(1, 3) = -up.dot(o);
    v(2, 3) = -back.dot(o);
    return p * v;
  }

  // Transforms quads (4 corners each, a convex polygon) by m, drops those wholly outside one
  // side plane, clips the rest to |y| <= w, maps them into band k of n and writes them to out as
  // triangles (white: grey 1 for coverage); returns the vertex count written (at most
  // kClippedPerQuad per quad). An unclipped quad a-b-c-d gives the triangles a-b-c and a-c-d.
  static int EmitQuads(std::span<const SceneVertex> quads, const Eigen::Matrix4d& m, int k, int n,
                       bool white, GlVertex* out) noexcept {
    const double band_scale = 1.0 / n, band_shift = static_cast<double>(2 * k + 1 - n) / n;
    int count = 0;
    auto put = [&](const ClipVertex& c) {
      GlVertex& g = out[count++];
      g.clip[0] = static_cast<float>(c.c[0]);
      g.clip[1] = static_cast<float>(band_scale * c.c[1] + band_shift * c.c[3]);
      g.clip[2] = static_cast<float>(c.c[2]);
      g.clip[3] = static_cast<float>(c.c[3]);
      const float grey = white ? 1.0f : static_cast<float>(c.grey);
      g.grey[0] = g.grey[1] = g.grey[2] = grey;
      g.s = static_cast<float>(c.s);
      g.uv[0] = static_cast<float>(c.u);
      g.uv[1] = static_cast<float>(c.v);
    };
    for (std::size_t q = 0; q + 3 < quads.size(); q += 4) {
      ClipVertex poly[4];
      bool inside = true, top = true, bottom = true, left = true, right = true;
      for (int i = 0; i < 4; ++i) {
        const SceneVertex& sv = quads[q + i];
        const Eigen::Vector4d c = m * Eigen::Vector4d(sv.p.x(), sv.p.y(), sv.p.z(), 1.0);
        poly[i] = {{c[0], c[1], c[2], c[3]}, sv.grey, sv.s, sv.u, sv.v};
        const bool in_top = c[3] - c[1] >= 0.0, in_bottom = c[3] + c[1] >= 0.0;
        inside = inside && in_top && in_bottom;
        top = top && !in_top;
        bottom = bottom && !in_bottom;
        left = left && c[0] < -c[3];
        right = right && c[0] > c[3];
      }
      if (top || bottom || left || right) continue;
      if (inside) {
        for (int i : {0, 1, 2, 0, 2, 3}) put(poly[i]);
        continue;
      }
      // A quad of one grey (walls, floor, goal: their texture coordinates are affine on the
      // plane) is clipped whole; a shaded one (a ball cell) triangle by triangle, so that its
      // colours interpolate over the same two triangles a-b-c and a-c-d as when unclipped.
      const bool flat = poly[0].grey == poly[1].grey && poly[0].grey == poly[2].grey &&
                        poly[0].grey == poly[3].grey;
      auto clip = [&](const ClipVertex* corners, int n_corners) {
        ClipVertex half[5], clipped[6];
        const int h = ClipPlane(corners, n_corners, 1.0, half);
        const int p = ClipPlane(half, h, -1.0, clipped);
        for (int i = 1; i + 1 < p; ++i) {
          put(clipped[0]);
          put(clipped[i]);
          put(clipped[i + 1]);
        }
      };
      if (flat) {
        clip(poly, 4);
      } else {
        const ClipVertex second[3] = {poly[0], poly[2], poly[3]};
        clip(poly, 3);
        clip(second, 3);
      }
    }
    return count;
  }

  // Draws views_[0..n) into bands of rows, reads them back and sets irradiance_ to the mean
  // unit-light irradiance per pixel over the views.
  void RenderViews(int n, const Lighting& lighting) noexcept override {
    const GlDrawing drawing(*context_);
    const int rows = optics_.rows, cols = optics_.columns;
    const float bg = static_cast<float>(background_);
    gl_.ClearColor(bg, bg, bg, 1.0f);
    // with refine_ > 1 every sample is the centre of the middle one of refine_ x refine_ finer
    // framebuffer pixels: the same point, on a rasteriser grid refine_ times finer
    const int fine_cols = cols * refine_, fine_rows = rows * n * refine_, mid = refine_ / 2;
    UseFramebuffer(fine_rows);
    gl_.Viewport(0, 0, fine_cols, fine_rows);
    // Inside the convex pitch no wall or floor hides another, and the goal and then the ball are
    // drawn after the walls: painter's order is exact, so the depth buffer is only kept when
    // shaded patches need the distance of each sample. Bands never overlap, so drawing every
    // view's walls, then every goal, then every ball keeps each view's order.
    const bool shaded = !lighting.Uniform();
    if (shaded) {
      gl_.Enable(GL_DEPTH_TEST);
      gl_.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    } else {
      gl_.Disable(GL_DEPTH_TEST);
      gl_.Clear(GL_COLOR_BUFFER_BIT);
    }
    int counts[3] = {0, 0, 0};
    for (int k = 0; k < n; ++k) {
      const View& v = views_[k];
      const Eigen::Matrix4d m = ViewProjection(v.camera, optics_.tan_half_v);
      counts[0] += EmitQuads(plain_, m, k, n, false, Region(0) + counts[0]);
      counts[1] += EmitQuads(goal_, m, k, n, false, Region(1) + counts[1]);
      const int ball = v.has_ball ? BuildBall(v.camera, v.ball, optics_.tan_half_v) : 0;
      counts[2] += EmitQuads(std::span(ball_.data(), ball), m, k, n, false, Region(2) + counts[2]);
    }
    DrawRegions(counts);
    gl_.ReadPixels(0, 0, fine_cols, fine_rows, GL_RED, GL_FLOAT, colour_.data());
    if (shaded)
      gl_.ReadPixels(0, 0, fine_cols, fine_rows, GL_DEPTH_COMPONENT, GL_FLOAT, depth_.data());
    std::fill(irradiance_.begin(), irradiance_.end(), 0.0);
    for (int k = 0; k < n; ++k) {
      std::fill(column_sum_.begin(), column_sum_.end(), 0.0);
      const CameraPlacement& cam = views_[k].camera;
      const Vec2 fwd(std::cos(cam.yaw), std::sin(cam.yaw));
      const Vec2 right(fwd.y(), -fwd.x());
      const Vec2 origin = cam.position.head<2>();
      for (int r = 0; r < rows; ++r) {
        const std::size_t line =
            static_cast<std::size_t>((k * rows + r) * refine_ + mid) * fine_cols + mid;
        const float* row = colour_.data() + line;
        const double w = optics_.row_weight[r];
        if (!shaded) {
          for (int c = 0; c < cols; ++c) column_sum_[c] += w * row[c * refine_];
          continue;
        }
        const float* drow = depth_.data() + line;
        for (int c = 0; c < cols; ++c) {
          double f = 1.0;
          const float depth = drow[c * refine_];
          if (depth < 1.0f) {
            const double z = 2.0 * depth - 1.0;
            const double dist = 2.0 * kFar * kNear / ((kFar + kNear) - z * (kFar - kNear));
            f = PatchFactor(lighting, origin + dist * (fwd + optics_.column_tan[c] * right));
          }
          column_sum_[c] += w * f * row[c * refine_];
        }
      }
      for (int c = 0; c < cols; ++c)
        irradiance_[optics_.column_pixel[c]] += optics_.column_weight[c] * column_sum_[c];
    }
    for (double& e : irradiance_) e /= n;
  }

  std::unique_ptr<GlContext> context_;
  const GlApi& gl_;
  int refine_ = 1;                     // framebuffer pixels per sample along each axis (odd)
  int fb_columns_ = 0;                 // framebuffer width, columns x refine_
  std::vector<GLuint> fbos_;           // framebuffers of growing height
  std::vector<GLuint> renderbuffers_;  // colour and depth of each framebuffer
  std::vector<int> heights_;           // rows of each framebuffer
  int bound_fbo_ = 0;
  GLuint texture_ = 0;
  GLuint disc_texture_ = 0;
  int fbo_height_ = 0;
  std::vector<SceneVertex> plain_, goal_, ball_;
  std::vector<GlVertex> vertices_;
  std::array<int, 3> region_offset_{};
  double ball_grey_ = 0.0;
  double background_ = 0.0;
  std::vector<float> colour_, depth_;
  std::vector<double> column_sum_;
};

}  // namespace

std::unique_ptr<LineCamera> MakeGlCamera(std::unique_ptr<GlContext> context, const GlApi& gl,
                                         const CameraParams& camera,
                                         const world::WorldParams& world,
                                         const SceneAppearance& appearance, int refine) {
  const GlExclusive exclusive;  // the set-up and the warm-up frames, which compile the shaders
  return std::make_unique<GlCamera>(std::move(context), gl, camera, world, appearance, refine);
}

}  // namespace evoball::render
