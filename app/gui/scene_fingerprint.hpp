// A 64-bit fingerprint of everything a render::Scene draws (FNV-1a over its fields), so the window
// loop can skip redrawing a 3-D view that has not changed since the last frame.
#pragma once

#include <cstdint>

#include "render/scene.hpp"

namespace riemlab::gui {

std::uint64_t scene_fingerprint(const render::Scene& scene);

}  // namespace riemlab::gui
