#include "render/point_renderer.h"

#include <catch2/catch.hpp>

#include "core/error.h"
#include "fixtures.h"
#include "ground_truth/sample_mesh.h"
#include "render/color_map.h"

using namespace dfnf;

namespace {

size_t painted(const Canvas& c, Rgb background = {255, 255, 255}) {
  size_t n = 0;
  for (int y = 0; y < c.height(); ++y)
    for (int x = 0; x < c.width(); ++x) {
      const Rgb p = c.get(x, y);
      n += p.r != background.r || p.g != background.g || p.b != background.b;
    }
  return n;
}

}  // namespace

TEST_CASE("a framed sphere fills the middle of the picture and is shaded by its normals", "[render]") {
  const SurfaceSamples s = sample_mesh_by_area(test::make_icosphere(3), {20000, 1});
  const View view = frame_points(s.points, Vec3(0, 0, 1));
  RenderParams params;
  params.width = params.height = 200;
  const Canvas picture = render_points(s.points, s.normals, {}, view, params);
  // A disc of radius ≈ 100/1.05 pixels: about π·95² ≈ 28,000 of 40,000 pixels.
  const double share = painted(picture) / 40000.0;
  CHECK(share > 0.6);
  CHECK(share < 0.8);
  CHECK(picture.get(0, 0).r == 255);  // the corners stay background
  // Facing the light (centre) is brighter than the grazing rim.
  const Rgb centre = picture.get(110, 90), rim = picture.get(100, 8);
  CHECK(centre.r > rim.r);
}

TEST_CASE("per-point colours and the z-buffer: the nearer point wins", "[render]") {
  const Points points{Vec3(0, 0, 0), Vec3(0, 0, 1), Vec3(1, 1, 0), Vec3(-1, -1, 0)};
  const std::vector<Rgb> colors{{255, 0, 0}, {0, 0, 255}, {0, 255, 0}, {0, 255, 0}};
  RenderParams params;
  params.width = params.height = 50;
  params.splat_radius = 3;
  const Canvas c = render_points(points, {}, colors, frame_points(points, Vec3(0, 0, 1)), params);
  const Rgb middle = c.get(25, 25);
  CHECK((middle.b == 255 && middle.r == 0));  // z = 1 is toward the viewer
  REQUIRE_THROWS_AS(render_points(points, Normals(2), {}, frame_points(points), params), Error);
}

TEST_CASE("the heat map runs from blue to red and panels sit side by side", "[render]") {
  const Rgb low = heat_color(0), high = heat_color(1);
  CHECK(low.b > low.r);
  CHECK(high.r > high.b);
  CHECK(heat_color(-3).b == low.b);  // clamped
  Canvas a(30, 20), b(40, 25);
  const Canvas both = side_by_side({a, b}, {"a", "b"});
  CHECK(both.width() == 70);
  CHECK(both.height() > 25);
}
