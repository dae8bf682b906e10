#include "render/eyelight.h"

namespace ps {

Image render_eye_light(const RenderContext& ctx) {
  Image image(ctx.width, ctx.height);
  for (int y = 0; y < ctx.height; ++y) {
    for (int x = 0; x < ctx.width; ++x) {
      Ray ray = camera_ray(ctx.camera, ctx.width, ctx.height, Real(x) + Real(0.5), Real(y) + Real(0.5));
      Hit hit;
      Rgb c;
      if (ctx.bvh.intersect(ray, &hit)) {
        const Material& m = ctx.scene.material(hit.triangle);
        double cos = abs_dot(hit.ng, ray.d);
        if (m.is_emitter()) c = m.emission;
        else if (m.kind == MaterialKind::Glass) c = Rgb(0.6, 0.8, 1.0) * cos;  // a visible tint for glass
        else c = m.albedo * cos;
      }
      float* px = image.pixel(x, y);
      px[0] = float(c.r);
      px[1] = float(c.g);
      px[2] = float(c.b);
    }
  }
  return image;
}

}  // namespace ps
