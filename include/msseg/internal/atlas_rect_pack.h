// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// stb_rect_pack (Debian: libstb-dev), the skyline bottom-left rectangle packer, compiled into
// each translation unit that includes this header (STBRP_STATIC), so that the header-only
// library needs no extra link. A translation unit that also compiles stb_rect_pack's
// implementation itself must include this header first.
#ifndef MSSEG_INTERNAL_ATLAS_RECT_PACK_H
#define MSSEG_INTERNAL_ATLAS_RECT_PACK_H

#ifndef STB_INCLUDE_STB_RECT_PACK_H
#define STBRP_STATIC
#define STB_RECT_PACK_IMPLEMENTATION
#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#endif
#include <stb/stb_rect_pack.h>
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif
#endif

#include <cstddef>
#include <vector>

namespace msseg {
namespace internal {

/// packs rectangles of `widths` x `heights` (texels) into a `side` x `side` bin; on success
/// returns true and their lower-left corners in `x`, `y`.
inline bool pack_rectangles(int side, const std::vector<int> &widths,
                            const std::vector<int> &heights, std::vector<int> &x,
                            std::vector<int> &y) {
  if (side <= 0)
    return false;
  stbrp_context context;
  std::vector<stbrp_node> nodes(static_cast<std::size_t>(side));
  stbrp_init_target(&context, side, side, nodes.data(), side);
  std::vector<stbrp_rect> rects(widths.size());
  for (std::size_t i = 0; i < rects.size(); ++i) {
    rects[i].id = int(i);
    rects[i].w = widths[i];
    rects[i].h = heights[i];
  }
  if (!stbrp_pack_rects(&context, rects.data(), int(rects.size())))
    return false;
  x.resize(rects.size());
  y.resize(rects.size());
  for (const stbrp_rect &r : rects) {
    x[std::size_t(r.id)] = r.x;
    y[std::size_t(r.id)] = r.y;
  }
  return true;
}

} // namespace internal
} // namespace msseg

#endif
