// The PNG filters' Paeth predictor (the PNG specification, section 9.4), shared by the filter
// choice (png.cpp) and the encoder's filtering (stb_backend.cpp). Private to rotviz::image.
#pragma once

#include <cstdlib>

namespace rotviz::image {

// Of the byte to the left (a), above (b) and above-left (c): the one nearest a + b − c.
inline int paeth(int a, int b, int c) {
  const int p = a + b - c;
  const int pa = std::abs(p - a);
  const int pb = std::abs(p - b);
  const int pc = std::abs(p - c);
  return pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
}

}  // namespace rotviz::image
