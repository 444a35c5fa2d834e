// Reading pixels back (private to rotviz::render): from GL's bottom-up, premultiplied,
// supersampled buffers into straight-alpha images, and the rectangles worth reading. GL-free.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "rotviz/image/image.hpp"

namespace rotviz::render {

// Rows of a read-back rectangle (GL order: bottom-up, `ss`×`ss` samples per output pixel,
// premultiplied) into `target` at (x, y), top-down, supersamples averaged (premultiplied, so edges
// blend right), then straight alpha: colour divided by coverage, so a transparent background has no
// dark fringe.
void toStraightAlpha(const std::uint8_t* readback, int gw, int gh, int ss, image::Image& target,
                     int x0, int y0);
// Whole-pixel rectangles inside the image covering the boxes, overlapping ones merged (fewer,
// larger reads).
std::vector<Eigen::AlignedBox2i> mergeRects(const std::vector<Eigen::AlignedBox2d>& boxes,
                                            int width, int height);

}  // namespace rotviz::render
