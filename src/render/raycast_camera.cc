// The ray-cast line camera. The GL camera point-samples its framebuffer: each rendered column's
// centre direction at each row's centre elevation (a pinhole ray forward + tan_c right +
// tan_r up). This camera casts exactly those rays. Inside the convex pitch a ray's horizontal
// part leaves through one wall at a distance t (in units of the forward component, so t is also
// the eye depth); the row's height there, camera_height + tan_r t, says floor (below 0), wall or
// goal, or the room above the walls. Rows are uniform in tan, so the rows of each kind are index
// ranges and a column's weighted sum comes from prefix sums of the row weights. The ball is the
// GL camera's impostor: a disc on the plane of the sphere's tangent circle, cut by the same
// 512 x 512 alpha texture (texel centres inside the circle) and shaded by the same per-vertex
// colours of a 3 x 3 grid of quads, each split a-b-c / a-c-d, interpolated linearly on the plane
// (perspective-correct, as the rasteriser does). With shaded patches each sample is scaled by the
// patch factor at its hit point, as the GL camera does from its depth buffer.

#include "render/raycast_camera.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#endif

#include "core/error.h"
#include "render/camera_model.h"
#include "render/view_camera.h"

namespace evoball::render {
namespace {

constexpr double kNear = 0.004;  // m, the GL camera's near plane
constexpr int kBallGrid = 3;     // shading grid of the impostor (cells per side)
constexpr int kBallSide = kBallGrid + 1;
constexpr int kDiscTexels = 512;  // alpha texture of the impostor
constexpr int kCoverageRows = 64;

// A colour as the GL pipeline stores it (single precision).
double AsFloat(double v) { return static_cast<double>(static_cast<float>(v)); }

// A column's horizontal direction against the impostor's axes: the axis component, and the
// e1 and e2 components in disc radii.
struct BallColumn {
  double axis = 0.0, u = 0.0, v = 0.0;
};

// A camera's placement with what every column's ray needs.
struct Eye {
  double c = 1.0, s = 0.0;           // cos and sin of the yaw
  double x = 0.0, y = 0.0, z = 0.0;  // optical centre, m
  // reciprocal distances to the walls x = length, x = 0, y = width, y = 0 (1/m)
  double inv_east = 0.0, inv_west = 0.0, inv_north = 0.0, inv_south = 0.0;
};

// Truncation of a non-negative value below 2^31 (a cvttsd2si, not a libm call).
int Trunc(double v) { return static_cast<int>(v); }

// The impostor of the ball for one view.
struct Impostor {
  bool visible = false;
  Vec3 centre{0.0, 0.0, 0.0};                 // sphere centre
  Vec3 axis{0.0, 0.0, 0.0};                   // unit, sphere centre to camera
  Vec3 e1{0.0, 0.0, 0.0}, e2{0.0, 0.0, 0.0};  // the disc's axes
  double inv_radius = 0.0;                    // 1 / disc radius
  double u0 = 0.0, v0 = 0.0;                  // (camera - disc centre) . e1, e2 in disc radii
  double du = 0.0, dv = 0.0;                  // e1.z, e2.z in disc radii
  double k = 0.0;                             // (disc centre - camera) . axis
  double reach2 = 0.0;  // squared distance (times a margin) within which a column plane meets it
  int row_lo = 0, row_hi = 0;  // rows [row_lo, row_hi) whose rays can meet it (a superset)
  std::array<double, kBallSide * kBallSide> grey{};  // vertex colours, row-major in v
};

// The per-camera constants of the vectorised column kernel (the scene without the ball).
struct ColumnScene {
  int columns = 0;                     // rendered columns (the buffers hold a multiple of 8)
  const double* column_tan = nullptr;  // tan of each column's direction (+ right), padded
  const double* prefix = nullptr;      // prefix[k]: weight of rows 0..k-1 (16 entries or more)
  int prefix_size = 0;                 // rows + 1
  double even_stripe = 0.0, odd_stripe = 0.0;  // grey of the goal's even and odd stripes
  int n_stripes = 0;
  const double* row_weight = nullptr;                // weight of each row
  double goal_lo = 0.0, goal_hi = 0.0;               // goal's y extent, m
  double inv_stripe = 0.0;                           // 1 / stripe width, 1/m
  double wall_h = 0.0, goal_h = 0.0;                 // m
  double row_scale = 0.0, row_offset = 0.0;          // row index = tan row_scale + row_offset
  double rows = 0.0;                                 // row count
  double floor = 0.0, wall = 0.0, background = 0.0;  // greys
};

// The ball for the kernel: its impostor, its rows' products (BallSampleAt) and the columns
// [column_lo, column_hi) whose planes may meet it.
struct ColumnBall {
  const Impostor* imp = nullptr;  // null: no ball in the view
  const double* az_tr = nullptr;
  const double* du_tr = nullptr;
  const double* dv_tr = nullptr;
  int column_lo = 0, column_hi = 0;
};

#if defined(__x86_64__) && defined(__GNUC__)
#define EVOBALL_RAYCAST_AVX512 1

// Eight columns at a time, in GCC's vector extensions (arithmetic, comparisons and selects lane
// by lane, with the scalar code's IEEE operations in its order: the same bits) and AVX-512
// intrinsics for rounding and table look-ups. Row counts are kept as doubles (small integers).
using V8d = double __attribute__((vector_size(64)));
using V8l = long long __attribute__((vector_size(64)));
using V8dUnaligned = double __attribute__((vector_size(64), aligned(8)));

#define EVOBALL_AVX512_INLINE __attribute__((target("avx512f,avx512dq"), always_inline)) inline

EVOBALL_AVX512_INLINE V8d Load(const double* p) noexcept {
  return *reinterpret_cast<const V8dUnaligned*>(p);
}
EVOBALL_AVX512_INLINE void Store(double* p, V8d v) noexcept {
  *reinterpret_cast<V8dUnaligned*>(p) = v;
}
EVOBALL_AVX512_INLINE V8d Splat(double v) noexcept { return V8d{} + v; }
EVOBALL_AVX512_INLINE V8d Select(V8l m, V8d a, V8d b) noexcept { return m ? a : b; }
// Truncation towards zero (cvttpd2qq, as the scalar cast) and back.
EVOBALL_AVX512_INLINE V8l TruncInt(V8d v) noexcept { return __builtin_convertvector(v, V8l); }
EVOBALL_AVX512_INLINE V8d ToDouble(V8l v) noexcept { return __builtin_convertvector(v, V8d); }
EVOBALL_AVX512_INLINE V8d Abs(V8d v) noexcept {
  return reinterpret_cast<V8d>(reinterpret_cast<V8l>(v) & 0x7fffffffffffffffLL);
}
EVOBALL_AVX512_INLINE bool Any(V8l m) noexcept {
  return _mm512_test_epi64_mask(reinterpret_cast<__m512i>(m), reinterpret_cast<__m512i>(m)) != 0;
}
// table[index] per lane: a two-register permute for tables of up to 16 entries, else a gather.
EVOBALL_AVX512_INLINE V8d Lookup(const double* table, int size, V8l index) noexcept {
  if (size <= 16) {
    return reinterpret_cast<V8d>(_mm512_permutex2var_pd(
        reinterpret_cast<__m512d>(Load(table)), reinterpret_cast<__m512i>(index),
        reinterpret_cast<__m512d>(Load(table + 8))));
  }
  return reinterpret_cast<V8d>(_mm512_mask_i64gather_pd(
      _mm512_setzero_pd(), 0xff, reinterpret_cast<__m512i>(index), table, sizeof(double)));
}
// RaycastCamera::RowsBelow lane by lane: i + (q > i) for q in [0, rows] is ceil(q).
EVOBALL_AVX512_INLINE V8d RowsBelowV(const ColumnScene& sc, V8d t) noexcept {
  const V8d q = t * sc.row_scale + sc.row_offset;
  // vmaxpd(q, 0) is q when q > 0, else 0 (also for NaN); vminpd(x, rows) is x when x < rows
  const __m512d pos = _mm512_maskz_max_pd(0xff, reinterpret_cast<__m512d>(q), _mm512_setzero_pd());
  const V8d qc = reinterpret_cast<V8d>(_mm512_maskz_min_pd(0xff, pos, _mm512_set1_pd(sc.rows)));
  return reinterpret_cast<V8d>(_mm512_maskz_roundscale_pd(
      0xff, reinterpret_cast<__m512d>(qc), _MM_FROUND_TO_POS_INF | _MM_FROUND_NO_EXC));
}

// irradiance[p] += weight[2p] sum[2p], then += weight[2p+1] sum[2p+1] (RenderViews' sums for
// two columns per pixel, in its order), eight pixels at a time; pixels a multiple of 8.
__attribute__((target("avx512f,avx512dq"))) void AddColumnPairs(const double* weight,
                                                                const double* sum, int pixels,
                                                                double* irradiance) noexcept {
  const __m512i even = _mm512_set_epi64(14, 12, 10, 8, 6, 4, 2, 0);
  const __m512i odd = _mm512_set_epi64(15, 13, 11, 9, 7, 5, 3, 1);
  for (int p = 0; p < pixels; p += 8) {
    const __m512d w0 = reinterpret_cast<__m512d>(Load(weight + 2 * p));
    const __m512d w1 = reinterpret_cast<__m512d>(Load(weight + 2 * p + 8));
    const __m512d s0 = reinterpret_cast<__m512d>(Load(sum + 2 * p));
    const __m512d s1 = reinterpret_cast<__m512d>(Load(sum + 2 * p + 8));
    const V8d we = reinterpret_cast<V8d>(_mm512_permutex2var_pd(w0, even, w1));
    const V8d wo = reinterpret_cast<V8d>(_mm512_permutex2var_pd(w0, odd, w1));
    const V8d se = reinterpret_cast<V8d>(_mm512_permutex2var_pd(s0, even, s1));
    const V8d so = reinterpret_cast<V8d>(_mm512_permutex2var_pd(s0, odd, s1));
    V8d e = Load(irradiance + p);
    e += we * se;
    e += wo * so;
    Store(irradiance + p, e);
  }
}

// A block of eight columns' sums with the ball's samples added (PlainColumnsScalar's ball loop):
// c the block's first column, dx dy its directions, kb kg kt its row counts and stripe its grey
// above the floor up to kg.
EVOBALL_AVX512_INLINE V8d AddBall(const ColumnScene& sc, const Eye& eye, const ColumnBall& cb,
                                  int c, V8d dx, V8d dy, V8d kb, V8d kg, V8d kt, V8d stripe,
                                  V8d sum) noexcept {
  const Impostor& imp = *cb.imp;
  const double bx = imp.centre.x() - eye.x, by = imp.centre.y() - eye.y;
  const V8d cross = bx * dy - by * dx;
  const V8d along = bx * dx + by * dy;
  const V8d col = V8d{0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0} + c;
  const V8l near = (along > 0.0) & (cross * cross <= imp.reach2 * (dx * dx + dy * dy)) &
                   (col >= cb.column_lo) & (col < cb.column_hi);
  if (!Any(near)) return sum;
  constexpr double kSure = (1.0 - 1.0 / 128.0) * (1.0 - 1.0 / 128.0);
  constexpr double kHalf = 0.5 * kDiscTexels;
  const V8l texel_max = V8l{} + (kDiscTexels - 1), grid_max = V8l{} + (kBallGrid - 1);
  const double* g = imp.grey.data();
  const V8d col_axis = imp.axis.x() * dx + imp.axis.y() * dy;
  const V8d col_u = (imp.e1.x() * dx + imp.e1.y() * dy) * imp.inv_radius;
  const V8d col_v = (imp.e2.x() * dx + imp.e2.y() * dy) * imp.inv_radius;
  for (int r = imp.row_lo; r < imp.row_hi; ++r) {
    const V8d den = -(col_axis + cb.az_tr[r]);
    const V8d s = -imp.k / den;
    const V8d u = imp.u0 + s * (col_u + cb.du_tr[r]);
    const V8d v = imp.v0 + s * (col_v + cb.dv_tr[r]);
    const V8l inside = near & (den > 0.0) & (s >= kNear) & (Abs(u) <= 1.0) & (Abs(v) <= 1.0);
    if (!Any(inside)) continue;
    const V8d uc = Select(inside, u, Splat(0.0)), vc = Select(inside, v, Splat(0.0));
    V8l hit = inside;
    // nearest texel of the alpha disc (BallSampleAt), only near the rim
    const V8l rim = uc * uc + vc * vc > kSure;
    if (Any(rim)) {
      // 0.5 (u + 1) 512 is (u + 1) 256 and ti + 0.5 - 256 is ti - 255.5, exactly (scaling by a
      // power of two, and small integers and halves)
      const V8l ti0 = TruncInt((uc + 1.0) * kHalf);
      const V8l tj0 = TruncInt((vc + 1.0) * kHalf);
      const V8d tx = ToDouble(ti0 < texel_max ? ti0 : texel_max) - (kHalf - 0.5);
      const V8d ty = ToDouble(tj0 < texel_max ? tj0 : texel_max) - (kHalf - 0.5);
      hit &= ~(rim & (tx * tx + ty * ty > kHalf * kHalf));
    }
    // shading (BallSampleAt)
    const V8d gu = (uc + 1.0) * (0.5 * kBallGrid), gv = (vc + 1.0) * (0.5 * kBallGrid);
    const V8l gi0 = TruncInt(gu), gj0 = TruncInt(gv);
    const V8l gi = gi0 < grid_max ? gi0 : grid_max;
    const V8l gj = gj0 < grid_max ? gj0 : grid_max;
    const V8d fu = gu - ToDouble(gi), fv = gv - ToDouble(gj);
    const V8l cell = gj * kBallSide + gi;
    const V8d c00 = Lookup(g, 16, cell), c11 = Lookup(g, 16, cell + (kBallSide + 1));
    const V8d side = Lookup(g, 16, fu >= fv ? cell + 1 : cell + kBallSide);
    const V8d lo = Select(fv < fu, fv, fu);
    const V8d grey = c00 + Abs(fu - fv) * (side - c00) + lo * (c11 - c00);
    // the scene's grey at this row (SceneGrey)
    const double rd = r;
    const V8d wall = Select(rd < kg, stripe, Splat(sc.wall));
    const V8d scene =
        Select(rd < kb, Splat(sc.floor), Select(rd >= kt, Splat(sc.background), wall));
    sum += Select(hit, sc.row_weight[r] * (grey - scene), Splat(0.0));
  }
  return sum;
}

// PlainColumnsScalar's column sums, eight columns at a time, into sum.
__attribute__((target("avx512f,avx512dq"))) void PlainColumnsAvx512(const ColumnScene& sc,
                                                                    const Eye& eye,
                                                                    const ColumnBall& cb,
                                                                    double* sum) noexcept {
  const double ch = eye.z;
  const double floor_t = -ch, top_t = sc.wall_h - ch, goal_t = sc.goal_h - ch;
  const bool goal_lower = sc.goal_h < sc.wall_h;
  const V8l last_stripe = V8l{} + (sc.n_stripes - 1);
  const bool ball = cb.imp != nullptr && cb.column_hi > cb.column_lo;
  for (int c = 0; c < sc.columns; c += 8) {
    const V8d tc = Load(sc.column_tan + c);
    const V8d dx = eye.c + tc * eye.s, dy = eye.s - tc * eye.c;
    const V8d ax = Select(dx > 0.0, dx * eye.inv_east, -dx * eye.inv_west);
    const V8d ay = Select(dy > 0.0, dy * eye.inv_north, -dy * eye.inv_south);
    const V8d m = Select(ax < ay, ay, ax);
    const V8d inv_t = Select(m < 1e-12, Splat(1e-12), m);
    const V8d gy = eye.y + dy / ax;
    const V8l at_goal = (dx > 0.0) & (ax >= ay) & (gy >= sc.goal_lo) & (gy <= sc.goal_hi);
    const V8l phase = TruncInt(Select(at_goal, (gy - sc.goal_lo) * sc.inv_stripe, Splat(0.0)));
    const V8l goal = phase < last_stripe ? phase : last_stripe;
    const V8d kb = RowsBelowV(sc, floor_t * inv_t);
    const V8d kt = RowsBelowV(sc, top_t * inv_t);
    const V8d kg = goal_lower ? Select(at_goal, RowsBelowV(sc, goal_t * inv_t), kt) : kt;
    const V8d wb = Lookup(sc.prefix, sc.prefix_size, TruncInt(kb));
    const V8d wt = Lookup(sc.prefix, sc.prefix_size, TruncInt(kt));
    const V8d wg = Lookup(sc.prefix, sc.prefix_size, TruncInt(kg));
    const V8d sg = Select((goal & 1) == 0, Splat(sc.even_stripe), Splat(sc.odd_stripe));
    const V8d base = sc.floor * wb + sc.background * (1.0 - wt);
    const V8d with_goal = sg * (wg - wb) + sc.wall * (wt - wg);
    const V8d without_goal = sc.wall * (wt - wb);
    V8d s = base + Select(at_goal, with_goal, without_goal);
    if (ball && c + 8 > cb.column_lo && c < cb.column_hi)
      s = AddBall(sc, eye, cb, c, dx, dy, kb, kg, kt, Select(at_goal, sg, Splat(sc.wall)), s);
    Store(sum + c, s);
  }
}
#endif

class RaycastCamera final : public ViewCamera {
 public:
  RaycastCamera(const CameraParams& camera, const world::WorldParams& world,
                const SceneAppearance& appearance, const Vec2& shift, RaycastIsa isa)
      : ViewCamera(camera, world, appearance), vector_(UseAvx512(isa)) {
    const world::PitchParams& pitch = world_.pitch;
    length_ = pitch.length_m;
    width_ = pitch.width_m;
    wall_h_ = pitch.wall_height_m;
    goal_h_ = std::min(pitch.goal_height_m, wall_h_);
    goal_lo_ = pitch.GoalCentre().y() - 0.5 * pitch.goal_width_m;
    goal_hi_ = goal_lo_ + pitch.goal_width_m;
    inv_stripe_ = 1.0 / pitch.goal_stripe_m;
    const double stripes = pitch.goal_width_m / pitch.goal_stripe_m;
    n_stripes_ = static_cast<int>(std::ceil(stripes - 1e-9));
    const double vertical = AsFloat(OverheadLight(appearance_, 0.0));
    stripe_grey_.resize(static_cast<std::size_t>(n_stripes_));
    for (int i = 0; i < n_stripes_; ++i) {
      const bool black = (i % 2 == 0) == appearance_.goal_starts_black;
      const double texel =
          AsFloat(Grey(camera_, black ? appearance_.goal_black : appearance_.goal_blue));
      stripe_grey_[i] = AsFloat(vertical * texel);
    }
    wall_grey_ = AsFloat(Grey(camera_, appearance_.wall) * OverheadLight(appearance_, 0.0));
    floor_grey_ = AsFloat(Grey(camera_, appearance_.floor) * OverheadLight(appearance_, 1.0));
    ball_grey_ = Grey(camera_, appearance_.ball);
    background_ = AsFloat(Grey(camera_, appearance_.background));
    rows_ = optics_.rows;
    EVOBALL_CHECK(rows_ >= 1 && rows_ <= kMaxCameraRows, "ray caster: rows must be in [1, 64]");
    columns_ = optics_.columns;
    prefix_.assign(static_cast<std::size_t>(rows_) + 1, 0.0);
    for (int r = 0; r < rows_; ++r) prefix_[r + 1] = prefix_[r] + optics_.row_weight[r];
    row_scale_ = 0.5 * rows_ / optics_.tan_half_v;
    row_offset_ = 0.5 * (rows_ - 1) - shift.y();
    shift_x_ = shift.x();
    half_h_ = std::atan(optics_.tan_half_h);
    half_v_ = std::atan(optics_.tan_half_v);
    column_tan_ = optics_.column_tan;
    row_tan_ = optics_.row_tan;
    if (shift.x() != 0.0 || shift.y() != 0.0) {
      for (int c = 0; c < columns_; ++c)
        column_tan_[c] = optics_.tan_half_h * (-1.0 + (2.0 * (c + shift.x()) + 1.0) / columns_);
      for (int r = 0; r < rows_; ++r)
        row_tan_[r] = optics_.tan_half_v * (-1.0 + (2.0 * (r + shift.y()) + 1.0) / rows_);
    }
    column_sum_.resize(static_cast<std::size_t>(columns_));
    if (vector_) SetUpVectorKernel();
    double widest = 0.0;
    for (double tc : column_tan_) widest = std::max(widest, std::abs(tc));
    column_stretch_ = std::sqrt(1.0 + widest * widest) * (1.0 + 1e-9);
    grid_inner_ = std::hypot(1.0 / kBallGrid, 1.0 / kBallGrid);
    for (int gj = 0; gj < kBallSide; ++gj) {
      for (int gi = 0; gi < kBallSide; ++gi) {
        const int k = gj * kBallSide + gi;
        grid_u_[k] = -1.0 + 2.0 * gi / kBallGrid;
        grid_v_[k] = -1.0 + 2.0 * gj / kBallGrid;
        grid_len_[k] = std::hypot(grid_u_[k], grid_v_[k]);
        int d = 0;
        while (d < n_grid_radii_ && grid_radii_[d] != grid_len_[k]) ++d;
        if (d == n_grid_radii_) grid_radii_[n_grid_radii_++] = grid_len_[k];
        grid_radius_index_[k] = d;
      }
    }
  }

  // Whether the camera runs the vectorised kernel for isa (kAuto: when this machine can).
  static bool UseAvx512(RaycastIsa isa) noexcept {
    if (isa == RaycastIsa::kAuto) isa = RaycastIsa::kAvx512;
    return isa == RaycastIsa::kAvx512 && RaycastIsaSupported(RaycastIsa::kAvx512);
  }

  // The vectorised kernel's padded copies, buffers and scene.
  void SetUpVectorKernel() {
    const auto padded = static_cast<std::size_t>((columns_ + 7) / 8 * 8);
    padded_tan_.assign(padded, column_tan_.back());
    std::copy(column_tan_.begin(), column_tan_.end(), padded_tan_.begin());
    padded_prefix_.assign(std::max<std::size_t>(16, prefix_.size()), prefix_.back());
    std::copy(prefix_.begin(), prefix_.end(), padded_prefix_.begin());
    column_sum_.resize(padded);
    scene_.columns = columns_;
    scene_.column_tan = padded_tan_.data();
    scene_.prefix = padded_prefix_.data();
    scene_.prefix_size = static_cast<int>(prefix_.size());
    // the stripes alternate (the constructor), so a stripe's grey is its parity's
    scene_.even_stripe = stripe_grey_[0];
    scene_.odd_stripe = n_stripes_ > 1 ? stripe_grey_[1] : stripe_grey_[0];
    scene_.n_stripes = n_stripes_;
    scene_.row_weight = optics_.row_weight.data();
    scene_.goal_lo = goal_lo_;
    scene_.goal_hi = goal_hi_;
    scene_.inv_stripe = inv_stripe_;
    scene_.wall_h = wall_h_;
    scene_.goal_h = goal_h_;
    scene_.row_scale = row_scale_;
    scene_.row_offset = row_offset_;
    scene_.rows = rows_;
    scene_.floor = floor_grey_;
    scene_.wall = wall_grey_;
    scene_.background = background_;
    pairs_ = camera_.oversample == 2 && optics_.pixels % 8 == 0;
    for (int c = 0; c < columns_ && pairs_; ++c) pairs_ = optics_.column_pixel[c] == c / 2;
  }

  void Coverage(const Pose2& robot, const Vec2* ball, SceneObject object, double half_height_deg,
                std::vector<double>* out) noexcept override {
    out->assign(static_cast<std::size_t>(optics_.pixels), 0.0);
    if (object == SceneObject::kBall && ball == nullptr) return;
    const double tan_v = std::tan(DegToRad(std::clamp(half_height_deg, 0.1, 80.0)));
    std::array<double, kCoverageRows> row_tan{};
    for (int r = 0; r < kCoverageRows; ++r)
      row_tan[r] = tan_v * (-1.0 + (2.0 * r + 1.0) / kCoverageRows);
    const CameraPlacement cam = PlaceCamera(world_.robot, robot);
    Impostor imp;
    if (object == SceneObject::kBall) {
      imp = MakeImpostor(cam, *ball, -1.0);
      if (!imp.visible) return;
    }
    const Eye eye = EyeOf(cam);
    const double cx = eye.x, cy = eye.y, ch = eye.z;
    const int per_pixel = camera_.oversample;
    for (int col = 0; col < columns_; ++col) {
      const double tc = column_tan_[col];
      const double dx = eye.c + tc * eye.s, dy = eye.s - tc * eye.c;
      bool hit = false;
      if (object == SceneObject::kGoal) {
        double inv_t = 0.0;
        const Exit e = ExitOf(eye, dx, dy, &inv_t);
        if (e.goal >= 0) {
          for (int r = 0; r < kCoverageRows && !hit; ++r) {
            const double z = ch + row_tan[r] / inv_t;
            hit = z >= 0.0 && z <= goal_h_;
          }
        }
      } else if (ColumnMeetsBall(imp, cx, cy, dx, dy)) {
        const BallColumn bc = BallColumnOf(imp, dx, dy);
        for (int r = 0; r < kCoverageRows && !hit; ++r) {
          double unused = 0.0, grey = 0.0;
          hit = BallSample(imp, bc, row_tan[r], &unused, &grey);
        }
      }
      if (hit) (*out)[optics_.column_pixel[col]] += 1.0 / per_pixel;
    }
  }

  const char* name() const noexcept override { return "raycast"; }

 protected:
  void RenderViews(int n, const Lighting& lighting) noexcept override {
    std::fill(irradiance_.begin(), irradiance_.end(), 0.0);
    const bool shaded = !lighting.Uniform();
    for (int k = 0; k < n; ++k) {
      const View& v = views_[k];
      const Impostor imp =
          v.has_ball ? MakeImpostor(v.camera, v.ball, optics_.tan_half_v) : Impostor{};
      if (shaded) {
        ShadedColumns(v.camera, imp, lighting);
      } else {
        PlainColumns(v.camera, imp);
      }
#ifdef EVOBALL_RAYCAST_AVX512
      if (pairs_) {
        AddColumnPairs(optics_.column_weight.data(), column_sum_.data(), optics_.pixels,
                       irradiance_.data());
        continue;
      }
#endif
      for (int col = 0; col < columns_; ++col)
        irradiance_[optics_.column_pixel[col]] += optics_.column_weight[col] * column_sum_[col];
    }
    if (n > 1)
      for (double& e : irradiance_) e /= n;
  }

 private:
  // Where a column's horizontal ray leaves the pitch: the goal stripe hit (-1 when the ray
  // leaves elsewhere); its depth t comes as 1 / t.
  struct Exit {
    int goal = -1;
  };

  Eye EyeOf(const CameraPlacement& cam) const noexcept {
    Eye e;
    e.c = cam.cos_yaw;
    e.s = cam.sin_yaw;
    e.x = cam.position.x();
    e.y = cam.position.y();
    e.z = cam.position.z();
    constexpr double kMin = 1e-9;
    e.inv_east = 1.0 / std::max(length_ - e.x, kMin);
    e.inv_west = 1.0 / std::max(e.x, kMin);
    e.inv_north = 1.0 / std::max(width_ - e.y, kMin);
    e.inv_south = 1.0 / std::max(e.y, kMin);
    return e;
  }

  // Where the horizontal ray (dx, dy) from the eye leaves the pitch; *inv_t is 1 / t.
  Exit ExitOf(const Eye& eye, double dx, double dy, double* inv_t) const noexcept {
    const double ax = dx > 0.0 ? dx * eye.inv_east : -dx * eye.inv_west;  // 1 / t to x walls
    const double ay = dy > 0.0 ? dy * eye.inv_north : -dy * eye.inv_south;
    Exit e;
    *inv_t = std::max(std::max(ax, ay), 1e-12);
    if (dx > 0.0 && ax >= ay) {
      const double y = eye.y + dy / ax;
      if (y >= goal_lo_ && y <= goal_hi_)
        e.goal = std::min(Trunc((y - goal_lo_) * inv_stripe_), n_stripes_ - 1);
    }
    return e;
  }

  // Rows whose tan is below tan_limit (a count in [0, rows]).
  int RowsBelow(double tan_limit) const noexcept {
    const double q = tan_limit * row_scale_ + row_offset_;
    if (!(q > 0.0)) return 0;
    if (q >= rows_) return rows_;
    const int i = Trunc(q);
    return i + (q > i ? 1 : 0);
  }

  // The scene (without the ball) at a row of a column: the grey of its sample and its kind.
  double SceneGrey(const Exit& e, int r, int below_floor, int below_goal,
                   int below_top) const noexcept {
    const double wall = e.goal >= 0 && r < below_goal ? stripe_grey_[e.goal] : wall_grey_;
    return r < below_floor ? floor_grey_ : r >= below_top ? background_ : wall;
  }

  // column_sum_ for one view without shaded patches.
  void PlainColumns(const CameraPlacement& cam, const Impostor& imp) noexcept {
#ifdef EVOBALL_RAYCAST_AVX512
    if (vector_) {
      const Eye eye = EyeOf(cam);
      ColumnBall ball;
      if (imp.visible) {
        RowProducts(imp);
        ball = {&imp, row_az_.data(), row_du_.data(), row_dv_.data(), 0, columns_};
        ColumnsNearBall(eye, imp, &ball);
      }
      PlainColumnsAvx512(scene_, eye, ball, column_sum_.data());
      return;
    }
#endif
    PlainColumnsScalar(cam, imp);
  }

  // row_az_, row_du_, row_dv_: the impostor's products axis.z tr, du tr and dv tr of every row
  // (BallSampleAt), the same for every column of the view.
  void RowProducts(const Impostor& imp) noexcept {
    for (int r = 0; r < rows_; ++r) {
      row_az_[r] = imp.axis.z() * row_tan_[r];
      row_du_[r] = imp.du * row_tan_[r];
      row_dv_[r] = imp.dv * row_tan_[r];
    }
  }

  // column_sum_ for one view without shaded patches, one column at a time.
  void PlainColumnsScalar(const CameraPlacement& cam, const Impostor& imp) noexcept {
    const Eye eye = EyeOf(cam);
    const double cx = eye.x, cy = eye.y, ch = eye.z;
    const double* w = prefix_.data();
    const double* az_tr = row_az_.data();
    const double* du_tr = row_du_.data();
    const double* dv_tr = row_dv_.data();
    if (imp.visible) RowProducts(imp);
    for (int col = 0; col < columns_; ++col) {
      const double tc = column_tan_[col];
      const double dx = eye.c + tc * eye.s, dy = eye.s - tc * eye.c;
      double inv_t = 0.0;
      const Exit e = ExitOf(eye, dx, dy, &inv_t);
      const int kb = RowsBelow(-ch * inv_t);
      const int kt = RowsBelow((wall_h_ - ch) * inv_t);
      double sum = floor_grey_ * w[kb] + background_ * (1.0 - w[kt]);
      int kg = kt;
      if (e.goal >= 0) {
        kg = goal_h_ < wall_h_ ? RowsBelow((goal_h_ - ch) * inv_t) : kt;
        sum += stripe_grey_[e.goal] * (w[kg] - w[kb]) + wall_grey_ * (w[kt] - w[kg]);
      } else {
        sum += wall_grey_ * (w[kt] - w[kb]);
      }
      if (imp.visible && ColumnMeetsBall(imp, cx, cy, dx, dy)) {
        const BallColumn bc = BallColumnOf(imp, dx, dy);
        for (int r = imp.row_lo; r < imp.row_hi; ++r) {
          double depth = 0.0, grey = 0.0;
          if (BallSampleAt(imp, bc, az_tr[r], du_tr[r], dv_tr[r], &depth, &grey))
            sum += optics_.row_weight[r] * (grey - SceneGrey(e, r, kb, kg, kt));
        }
      }
      column_sum_[col] = sum;
    }
  }

  // Bounds the columns whose planes can meet the impostor (ColumnMeetsBall: within the angle
  // asin(reach / d) of the ball's direction), with a margin of two columns; all columns when the
  // ball is beside or behind the camera.
  void ColumnsNearBall(const Eye& eye, const Impostor& imp, ColumnBall* ball) const noexcept {
    const double bx = imp.centre.x() - eye.x, by = imp.centre.y() - eye.y;
    const double ahead = bx * eye.c + by * eye.s;
    const double right = bx * eye.s - by * eye.c;  // along +tan_c
    const double d2 = bx * bx + by * by;
    if (!(ahead > 0.0) || !(d2 > 2.0 * imp.reach2)) return;
    const double t0 = right / ahead;
    const double ta = std::sqrt(imp.reach2 / (d2 - imp.reach2));
    const double lo_den = 1.0 + t0 * ta, hi_den = 1.0 - t0 * ta;
    const double to_column = 0.5 * columns_ / optics_.tan_half_h;
    const double centre = 0.5 * columns_ - 0.5;
    const double margin = 2.0 + std::abs(shift_x_);  // columns
    if (lo_den > 0.1) {
      const double c = ((t0 - ta) / lo_den) * to_column + centre - margin;
      if (c > 0.0) ball->column_lo = c < columns_ ? static_cast<int>(c) : columns_;
    }
    if (hi_den > 0.1) {
      const double c = ((t0 + ta) / hi_den) * to_column + centre + margin + 1.0;
      if (c < columns_) ball->column_hi = c > 0.0 ? static_cast<int>(c) : 0;
    }
    if (ball->column_hi < ball->column_lo) ball->column_hi = ball->column_lo;
  }

  // column_sum_ for one view with shaded patches: every sample scaled by the patch factor at
  // its hit point (1 for the room above the walls).
  void ShadedColumns(const CameraPlacement& cam, const Impostor& imp,
                     const Lighting& lighting) noexcept {
    const Eye eye = EyeOf(cam);
    const Vec2 origin = cam.position.head<2>();
    const double cx = eye.x, cy = eye.y, ch = eye.z;
    for (int col = 0; col < columns_; ++col) {
      const double tc = column_tan_[col];
      const double dx = eye.c + tc * eye.s, dy = eye.s - tc * eye.c;
      const Vec2 dir(dx, dy);
      double inv_t = 0.0;
      const Exit e = ExitOf(eye, dx, dy, &inv_t);
      const int kb = RowsBelow(-ch * inv_t);
      const int kt = RowsBelow((wall_h_ - ch) * inv_t);
      const int kg = e.goal >= 0 && goal_h_ < wall_h_ ? RowsBelow((goal_h_ - ch) * inv_t) : kt;
      const double wall_factor = kt > kb ? PatchFactor(lighting, origin + dir / inv_t) : 1.0;
      const bool ball = imp.visible && ColumnMeetsBall(imp, cx, cy, dx, dy);
      const BallColumn bc = ball ? BallColumnOf(imp, dx, dy) : BallColumn{};
      double sum = 0.0;
      for (int r = 0; r < rows_; ++r) {
        const double tr = row_tan_[r];
        double depth = 0.0, grey = 0.0, f = 1.0;
        if (ball && r >= imp.row_lo && r < imp.row_hi && BallSample(imp, bc, tr, &depth, &grey)) {
          f = PatchFactor(lighting, origin + depth * dir);
        } else {
          grey = SceneGrey(e, r, kb, kg, kt);
          if (r < kb) {
            f = PatchFactor(lighting, origin + (ch / -tr) * dir);
          } else if (r < kt) {
            f = wall_factor;
          }
        }
        sum += optics_.row_weight[r] * (f * grey);
      }
      column_sum_[col] = sum;
    }
  }

  // The GL camera's ball impostor for a camera (invisible when culled; tan_v < 0: culled only
  // behind the camera).
  Impostor MakeImpostor(const CameraPlacement& cam, const Vec2& ball_xy,
                        double tan_v) const noexcept {
    Impostor imp;
    BallDisc disc;
    const double half_v = tan_v < 0.0                   ? 0.0
                          : tan_v == optics_.tan_half_v ? half_v_
                                                        : std::atan(tan_v);
    if (!SeeBallDiscAngles(cam, ball_xy, world_.ball.radius_m, optics_.tan_half_h, half_h_, tan_v,
                           half_v, &disc))
      return imp;
    const Vec3& axis = disc.axis;
    const Vec3& e1 = disc.e1;
    const Vec3& e2 = disc.e2;
    const double cap = disc.cap;
    // shade with the normal of the sphere point seen at each grid vertex (polar angle linear in
    // the radius, clamped at the rim). On the 3 x 3 grid the radii take two values (the four
    // inner vertices, and the rest at or beyond the rim): two sines and cosines serve all 16.
    static_assert(kBallGrid == 3);
    const double cos_in = std::cos(grid_inner_ * cap), sin_in = std::sin(grid_inner_ * cap);
    const double cos_rim = std::cos(cap), sin_rim = std::sin(cap);
    // sa / len once per distinct vertex radius (the same quotients as per vertex)
    std::array<double, kBallSide * kBallSide> ratio{};
    for (int d = 0; d < n_grid_radii_; ++d)
      ratio[d] = (grid_radii_[d] >= 1.0 ? sin_rim : sin_in) / grid_radii_[d];
    for (int gj = 0; gj < kBallSide; ++gj) {
      for (int gi = 0; gi < kBallSide; ++gi) {
        const int k = gj * kBallSide + gi;
        const double ca = grid_len_[k] >= 1.0 ? cos_rim : cos_in;
        const double nz = ca * axis.z() + ratio[grid_radius_index_[k]] *
                                              (grid_u_[k] * e1.z() + grid_v_[k] * e2.z());
        imp.grey[k] = AsFloat(ball_grey_ * OverheadLight(appearance_, nz));
      }
    }
    imp.visible = true;
    imp.centre = disc.centre;
    imp.axis = axis;
    imp.e1 = e1;
    imp.e2 = e2;
    imp.inv_radius = 1.0 / disc.disc_radius;
    const Vec3 q = cam.position - disc.disc_centre;
    imp.u0 = q.dot(e1) * imp.inv_radius;
    imp.v0 = q.dot(e2) * imp.inv_radius;
    imp.du = e1.z() * imp.inv_radius;
    imp.dv = e2.z() * imp.inv_radius;
    imp.k = -q.dot(axis);
    // the alpha disc reaches past the tangent circle by at most a texel's half-diagonal, and the
    // circle lies inside the sphere's silhouette cone: a column plane farther than r (with a
    // margin) from the centre misses it.
    const double reach = 1.01 * world_.ball.radius_m;
    imp.reach2 = reach * reach;
    RowsNearBall(cam, disc, &imp);
    return imp;
  }

  // Bounds the rows whose rays can meet the impostor. Its kept texels lie within 1/362 of the
  // disc's radius beyond the tangent circle, so inside the cone about the ball's direction of
  // half-angle a, sin a = 1.02 r / d; a ray within a of that direction has an elevation within a
  // of the direction's elevation e, and a row of tan tr in a column of tan tc has the elevation
  // atan(tr / sqrt(1 + tc^2)). Rows outside those bounds (with a margin) cannot hit.
  void RowsNearBall(const CameraPlacement& cam, const BallDisc& disc,
                    Impostor* imp) const noexcept {
    imp->row_lo = 0;
    imp->row_hi = rows_;
    const Vec3 rel = disc.centre - cam.position;
    // not std::hypot (a slow call): the bounds carry a margin of 1e-3 in tan, so an ulp in h
    // cannot move a row that the ball reaches out of them
    const double h = std::sqrt(rel.x() * rel.x() + rel.y() * rel.y());
    const double d2 = rel.squaredNorm();
    const double r = 1.02 * world_.ball.radius_m;
    if (!(h > 1e-9) || !(d2 > 4.0 * r * r)) return;
    const double te = rel.z() / h;
    const double ta = r / std::sqrt(d2 - r * r);
    constexpr double kMargin = 1e-3;
    const double top_den = 1.0 - te * ta, bot_den = 1.0 + te * ta;
    if (top_den > 0.1) {
      const double top = (te + ta) / top_den;
      const double limit = (top > 0.0 ? top * column_stretch_ : top) + kMargin;
      while (imp->row_hi > 0 && row_tan_[imp->row_hi - 1] > limit) --imp->row_hi;
    }
    if (bot_den > 0.1) {
      const double bot = (te - ta) / bot_den;
      const double limit = (bot < 0.0 ? bot * column_stretch_ : bot) - kMargin;
      while (imp->row_lo < imp->row_hi && row_tan_[imp->row_lo] < limit) ++imp->row_lo;
    }
  }

  // Whether the vertical plane of a column (horizontal direction dx, dy) passes near the ball.
  static bool ColumnMeetsBall(const Impostor& imp, double cx, double cy, double dx,
                              double dy) noexcept {
    const double cross = (imp.centre.x() - cx) * dy - (imp.centre.y() - cy) * dx;
    const double along = (imp.centre.x() - cx) * dx + (imp.centre.y() - cy) * dy;
    return along > 0.0 && cross * cross <= imp.reach2 * (dx * dx + dy * dy);
  }

  // The impostor along the ray (dx, dy, tr) from the camera: false when the ray misses the disc
  // (outside the quad, a clear texel, or nearer than the near plane); else its eye depth and grey.
  static BallColumn BallColumnOf(const Impostor& imp, double dx, double dy) noexcept {
    return {imp.axis.x() * dx + imp.axis.y() * dy,
            (imp.e1.x() * dx + imp.e1.y() * dy) * imp.inv_radius,
            (imp.e2.x() * dx + imp.e2.y() * dy) * imp.inv_radius};
  }

  static bool BallSample(const Impostor& imp, const BallColumn& col, double tr, double* depth,
                         double* grey) noexcept {
    return BallSampleAt(imp, col, imp.axis.z() * tr, imp.du * tr, imp.dv * tr, depth, grey);
  }

  // BallSample with the row's products axis.z tr, du tr and dv tr given (the same for every
  // column of a view).
  static bool BallSampleAt(const Impostor& imp, const BallColumn& col, double az_tr, double du_tr,
                           double dv_tr, double* depth, double* grey) noexcept {
    const double den = -(col.axis + az_tr);
    if (!(den > 0.0)) return false;
    const double s = -imp.k / den;
    if (!(s >= kNear)) return false;
    const double u = imp.u0 + s * (col.u + du_tr);
    const double v = imp.v0 + s * (col.v + dv_tr);
    if (!(std::abs(u) <= 1.0 && std::abs(v) <= 1.0)) return false;
    // nearest texel of the alpha disc: kept when its centre is inside the circle (surely so well
    // inside it: a texel's centre is within 1/362 of the radius from any of its points).
    constexpr double kSure = (1.0 - 1.0 / 128.0) * (1.0 - 1.0 / 128.0);
    if (u * u + v * v > kSure) {
      const int ti = std::min(Trunc(0.5 * (u + 1.0) * kDiscTexels), kDiscTexels - 1);
      const int tj = std::min(Trunc(0.5 * (v + 1.0) * kDiscTexels), kDiscTexels - 1);
      constexpr double kHalf = 0.5 * kDiscTexels;
      const double x = ti + 0.5 - kHalf, y = tj + 0.5 - kHalf;
      if (x * x + y * y > kHalf * kHalf) return false;
    }
    // shading: the grid cell and its triangle a-b-c (below the diagonal) or a-c-d; both are
    // c00 + |fu - fv| (c10 or c01 - c00) + min(fu, fv) (c11 - c00).
    const double gu = (u + 1.0) * (0.5 * kBallGrid), gv = (v + 1.0) * (0.5 * kBallGrid);
    const int gi = std::min(Trunc(gu), kBallGrid - 1);
    const int gj = std::min(Trunc(gv), kBallGrid - 1);
    const double fu = gu - gi, fv = gv - gj;
    const double* g = imp.grey.data() + gj * kBallSide + gi;
    const double c00 = g[0], c11 = g[kBallSide + 1];
    const double side = fu >= fv ? g[1] : g[kBallSide];
    *grey = c00 + std::abs(fu - fv) * (side - c00) + std::min(fu, fv) * (c11 - c00);
    *depth = s;
    return true;
  }

  double length_ = 0.0, width_ = 0.0, wall_h_ = 0.0, goal_h_ = 0.0;
  double goal_lo_ = 0.0, goal_hi_ = 0.0, inv_stripe_ = 0.0;
  int n_stripes_ = 0;
  std::vector<double> stripe_grey_;
  double wall_grey_ = 0.0, floor_grey_ = 0.0, ball_grey_ = 0.0, background_ = 0.0;
  int rows_ = 0, columns_ = 0;
  std::vector<double> prefix_;  // prefix_[k]: weight of rows 0..k-1
  double row_scale_ = 0.0, row_offset_ = 0.0;
  std::vector<double> column_tan_, row_tan_;  // sample directions (optics_, shifted)
  std::vector<double> column_sum_;
  std::array<double, kMaxCameraRows> row_az_{}, row_du_{},
      row_dv_{};  // a view's row products (BallSampleAt)
  // the vectorised kernel's copies (column directions padded to a multiple of 8, row weight
  // prefixes to 16 entries) and scene
  bool vector_ = false;  // whether PlainColumns runs the vectorised kernel
  bool pairs_ = false;   // whether RenderViews adds the columns with AddColumnPairs
  std::vector<double> padded_tan_, padded_prefix_;
  ColumnScene scene_;  // the kernel's view of the scene (pointers into this camera)
  double half_h_ = 0.0, half_v_ = 0.0;  // atan(tan_half_h), atan(tan_half_v), rad
  double shift_x_ = 0.0;                // sample shift along the row, rendered columns
  double column_stretch_ = 1.0;         // sqrt(1 + tc^2) of the widest column, a little over
  double grid_inner_ = 0.0;             // radius of the impostor grid's inner vertices (disc radii)
  std::array<double, kBallSide * kBallSide> grid_len_{};           // radius of each grid vertex
  std::array<double, kBallSide * kBallSide> grid_u_{}, grid_v_{};  // each vertex's (u, v)
  std::array<double, kBallSide * kBallSide> grid_radii_{};         // the distinct vertex radii
  int n_grid_radii_ = 0;
  std::array<int, kBallSide * kBallSide> grid_radius_index_{};  // each vertex's in grid_radii_
};

}  // namespace

bool RaycastIsaSupported(RaycastIsa isa) noexcept {
  switch (isa) {
    case RaycastIsa::kAuto:
    case RaycastIsa::kBaseline:
      return true;
#ifdef EVOBALL_RAYCAST_AVX512
    case RaycastIsa::kAvx512:
      return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq");
#endif
    default:
      return false;
  }
}

std::unique_ptr<LineCamera> MakeRaycastCamera(const CameraParams& camera,
                                              const world::WorldParams& world,
                                              const SceneAppearance& appearance,
                                              const Vec2& sample_shift, RaycastIsa isa) {
  return std::make_unique<RaycastCamera>(camera, world, appearance, sample_shift, isa);
}

}  // namespace evoball::render
