// The "eye light" preview (SmallVCM): each pixel shows |cos| between the
// first surface's normal and the view ray, tinted by its albedo; emitters
// show their emission. No light transport: it checks a scene in a second.
#pragma once

#include "image/image.h"
#include "render/render_context.h"

namespace ps {

Image render_eye_light(const RenderContext& ctx);

}  // namespace ps
