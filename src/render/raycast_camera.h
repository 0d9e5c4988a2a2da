#pragma once
/// @file Internal to render/: the ray-cast line camera (camera.renderer: raycast). It samples the
/// same rays as the GL camera (each rendered column's centre at each row's centre) and shades them
/// as the GL camera's rasteriser does, but computes them analytically: per column a 2-D ray
/// against the four walls gives the wall, the goal stripe and the rows of floor, wall and room
/// above, summed with prefix sums of the row weights; rays near the ball meet its impostor disc
/// (the 512-texel alpha disc, shaded over the same 3 x 3 grid of triangles). No GL context.

#include <cstdint>
#include <memory>

#include "render/line_camera.h"
#include "world/params.h"

namespace evoball::render {

/// The instruction set of the ray caster's column loop (chosen at run time). Both give the same
/// bits: the same IEEE operations in the same order, no fused multiply-adds, no libm calls.
enum class RaycastIsa : std::uint8_t {
  kAuto = 0,      ///< kAvx512 when this machine runs it, else kBaseline
  kBaseline = 1,  ///< one column at a time, the build's baseline instructions
  kAvx512 = 2,    ///< eight columns at a time in AVX-512F and DQ (x86-64 only)
};

/// True when this machine (and build) runs isa.
bool RaycastIsaSupported(RaycastIsa isa) noexcept;

/// A ray-cast camera (parameters validated by the caller); never throws RenderUnavailable.
/// sample_shift moves every sample by that many rendered columns (x) and rows (y, + up): 0 for
/// the camera itself; tests use shifts of a fraction of a pixel to bound how far a disagreement
/// with the GL camera's snapped vertices (1/256 pixel) reaches. isa picks the column loop's
/// instruction set (tests compare them; it must be supported).
std::unique_ptr<LineCamera> MakeRaycastCamera(const CameraParams& camera,
                                              const world::WorldParams& world,
                                              const SceneAppearance& appearance,
                                              const Vec2& sample_shift = Vec2(0.0, 0.0),
                                              RaycastIsa isa = RaycastIsa::kAuto);

}  // namespace evoball::render
