// Limits every layer holds to alike.
#pragma once

namespace rotviz {

// The largest side of an image any backend draws (OSMesa's and llvmpipe's limit), in pixels; a
// context may report less, which the renderer checks. Scene files, the flags, the layout's
// measuring, the web page and glTF and the PNG reader all hold to it.
inline constexpr int kMaxImageSide = 16384;

}  // namespace rotviz
