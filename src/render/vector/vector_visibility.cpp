#include "vector_visibility.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "hidden_surface.hpp"

namespace rotviz::render {
namespace {

// The parts of `points` where n·x + d >= −eps (`in`) and <= eps (`out`); either may come out
// with fewer than three points, which is none. A polygon with no point more than eps beyond
// one side is wholly on the other: one within eps of the plane is `in` only. (Split into both,
// a sliver on a plane was copied at each occluder whose side plane it lay on, and the copies
// doubled from one occluder to the next: millions of pieces from a few hundred.)
void splitBy(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& n, double d,
             double eps, std::vector<Eigen::Vector3d>& in, std::vector<Eigen::Vector3d>& out) {
  in.clear();
  out.clear();
  bool above = false;
  bool below = false;
  for (const Eigen::Vector3d& p : points) {
    const double dp = n.dot(p) + d;
    above = above || dp > eps;
    below = below || dp < -eps;
  }
  if (!below || !above) {
    (below ? out : in) = points;
    return;
  }
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector3d& p = points[i];
    const Eigen::Vector3d& q = points[(i + 1) % points.size()];
    const double dp = n.dot(p) + d;
    const double dq = n.dot(q) + d;
    if (dp >= -eps) {
      in.push_back(p);
    }
    if (dp <= eps) {
      out.push_back(p);
    }
    if ((dp > eps && dq < -eps) || (dp < -eps && dq > eps)) {
      const Eigen::Vector3d x = p + (q - p) * (dp / (dp - dq));
      in.push_back(x);
      out.push_back(x);
    }
  }
  if (in.size() < 3) {
    in.clear();
  }
  if (out.size() < 3) {
    out.clear();
  }
}

}  // namespace

double polygonArea(const std::vector<Eigen::Vector3d>& points) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (std::size_t i = 1; i + 1 < points.size(); ++i) {
    sum += (points[i] - points[0]).cross(points[i + 1] - points[0]);
  }
  return sum.norm() / 2.0;
}

OcclusionIndex::OcclusionIndex(bool orthographic,
                               std::function<Eigen::Vector2d(const Eigen::Vector3d&)> toScreen)
    : orthographic_(orthographic), toScreen_(std::move(toScreen)) {}

void OcclusionIndex::add(const std::vector<Eigen::Vector3d>& points, int source, bool body) {
  if (points.size() < 3) {
    return;
  }
  Occluder o;
  o.source = source;
  o.body = body;
  o.nearest = -std::numeric_limits<double>::infinity();
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  std::vector<Eigen::Vector2d> seen;
  for (const Eigen::Vector3d& p : points) {
    centre += p;
    seen.push_back(toScreen_(p));
    o.box.extend(seen.back());
    o.nearest = std::max(o.nearest, p.z());
  }
  centre /= static_cast<double>(points.size());
  o.centre = centre;
  // Convex as seen, and not edge on: every turn the same way.
  double turns = 0.0;
  for (std::size_t i = 0; i < seen.size(); ++i) {
    const Eigen::Vector2d u = seen[(i + 1) % seen.size()] - seen[i];
    const Eigen::Vector2d w = seen[(i + 2) % seen.size()] - seen[(i + 1) % seen.size()];
    const double turn = u.x() * w.y() - u.y() * w.x();
    if (std::abs(turn) < 1e-12) {
      continue;
    }
    if (turns != 0.0 && (turn > 0.0) != (turns > 0.0)) {
      return;
    }
    turns += turn;
  }
  if (std::abs(turns) < 1e-6) {
    return;
  }
  // Newell's normal, turned to the eye.
  Eigen::Vector3d normal = newellNormal(points);
  if (!(normal.norm() > 0.0)) {
    return;
  }
  normal.normalize();
  double d = -normal.dot(centre);
  const bool eyeInFront = orthographic_ ? normal.z() >= 0.0 : d >= 0.0;
  if (!eyeInFront) {
    normal = -normal;
    d = -d;
  }
  o.facing = HalfSpace{normal, d};
  // The sight lines through each edge, the polygon's inside kept.
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector3d& a = points[i];
    const Eigen::Vector3d& b = points[(i + 1) % points.size()];
    Eigen::Vector3d n = orthographic_ ? Eigen::Vector3d((b - a).cross(Eigen::Vector3d::UnitZ()))
                                      : Eigen::Vector3d(a.cross(b));
    if (!(n.norm() > 0.0)) {
      continue;
    }
    n.normalize();
    double e = orthographic_ ? -n.dot(a) : 0.0;
    if (n.dot(centre) + e < 0.0) {
      n = -n;
      e = -e;
    }
    o.outline.push_back(HalfSpace{n, e});
  }
  occluders_.push_back(std::move(o));
  indexed_ = false;
}

void OcclusionIndex::index() const {
  Eigen::AlignedBox2d all;
  for (const Occluder& o : occluders_) {
    all.extend(o.box);
  }
  cells_.clear();
  seenStamp_.assign(occluders_.size(), 0);
  indexed_ = true;
  if (all.isEmpty()) {
    grid_ = Eigen::AlignedBox2i(Eigen::Vector2i(0, 0), Eigen::Vector2i(0, 0));
    cells_.resize(1);
    return;
  }
  // At most 128 cells a side, each at least kCell pixels.
  const Eigen::Vector2d extent = all.sizes();
  cellSize_ =
      Eigen::Vector2d(std::max(kCell, extent.x() / 128.0), std::max(kCell, extent.y() / 128.0));
  origin_ = all.min();
  const Eigen::Vector2i count((extent.array() / cellSize_.array()).floor().cast<int>() + 1);
  grid_ = Eigen::AlignedBox2i(Eigen::Vector2i(0, 0), count - Eigen::Vector2i(1, 1));
  cells_.resize(static_cast<std::size_t>(count.x()) * count.y());
  for (std::size_t k = 0; k < occluders_.size(); ++k) {
    const Eigen::AlignedBox2i c = cellsOf(occluders_[k].box);
    for (int y = c.min().y(); y <= c.max().y(); ++y) {
      for (int x = c.min().x(); x <= c.max().x(); ++x) {
        cells_[static_cast<std::size_t>(y) * (grid_.max().x() + 1) + x].push_back(
            static_cast<int>(k));
      }
    }
  }
}

Eigen::AlignedBox2i OcclusionIndex::cellsOf(const Eigen::AlignedBox2d& box) const {
  const auto cell = [&](const Eigen::Vector2d& p) {
    const Eigen::Vector2d c = ((p - origin_).array() / cellSize_.array()).floor();
    return Eigen::Vector2i(
        static_cast<int>(std::clamp(c.x(), 0.0, static_cast<double>(grid_.max().x()))),
        static_cast<int>(std::clamp(c.y(), 0.0, static_cast<double>(grid_.max().y()))));
  };
  return Eigen::AlignedBox2i(cell(box.min()), cell(box.max()));
}

std::vector<int> OcclusionIndex::candidates(const Eigen::AlignedBox2d& box) const {
  if (!indexed_) {
    index();
  }
  std::vector<int> out;
  if (occluders_.empty()) {
    return out;
  }
  if (++stamp_ == 0) {
    std::fill(seenStamp_.begin(), seenStamp_.end(), 0);
    stamp_ = 1;
  }
  const Eigen::AlignedBox2i c = cellsOf(box);
  for (int y = c.min().y(); y <= c.max().y(); ++y) {
    for (int x = c.min().x(); x <= c.max().x(); ++x) {
      const std::vector<int>& cell =
          cells_[static_cast<std::size_t>(y) * (grid_.max().x() + 1) + x];
      tests_ += cell.size();
      for (const int k : cell) {
        if (seenStamp_[static_cast<std::size_t>(k)] != stamp_) {
          seenStamp_[static_cast<std::size_t>(k)] = stamp_;
          if (occluders_[static_cast<std::size_t>(k)].box.intersects(box)) {
            out.push_back(k);
          }
        }
      }
    }
  }
  return out;
}

void OcclusionIndex::cut(const std::vector<Eigen::Vector3d>& polygon, int ownSource,
                         bool bodiesOnly, double tolerance, std::vector<Hidden>* hidden,
                         std::vector<std::vector<Eigen::Vector3d>>* seen) const {
  if (overBudget()) {
    seen->push_back(polygon);
    return;
  }
  Eigen::AlignedBox2d box;
  double farthest = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3d& p : polygon) {
    box.extend(toScreen_(p));
    farthest = std::min(farthest, p.z());
  }
  std::vector<int> near;
  for (const int k : candidates(box)) {
    const Occluder& o = occluders_[static_cast<std::size_t>(k)];
    if (o.source != ownSource && (o.body || !bodiesOnly) && o.nearest > farthest) {
      near.push_back(k);
    }
  }
  // The nearer first, so that a part two occluders hide goes to the one in front.
  std::sort(near.begin(), near.end(), [&](int a, int b) {
    return occluders_[static_cast<std::size_t>(a)].nearest >
           occluders_[static_cast<std::size_t>(b)].nearest;
  });
  // Each piece with its box as seen, made once: a piece meets many occluders' boxes.
  struct Piece {
    std::vector<Eigen::Vector3d> points;
    Eigen::AlignedBox2d box;
  };
  const auto boxed = [&](std::vector<Eigen::Vector3d> points) {
    Piece piece{std::move(points), Eigen::AlignedBox2d()};
    for (const Eigen::Vector3d& p : piece.points) {
      piece.box.extend(toScreen_(p));
    }
    return piece;
  };
  std::vector<Piece> pieces{Piece{polygon, box}};
  std::vector<Piece> next;
  std::vector<Eigen::Vector3d> in;
  std::vector<Eigen::Vector3d> out;
  for (const int k : near) {
    if (overBudget()) {
      break;
    }
    const Occluder& o = occluders_[static_cast<std::size_t>(k)];
    tests_ += pieces.size() * (o.outline.size() + 1);
    next.clear();
    for (Piece& piece : pieces) {
      if (!piece.box.intersects(o.box)) {
        next.push_back(std::move(piece));
        continue;
      }
      // Behind the plane, and inside each sight plane of the outline: what it hides. The
      // pieces cut off on the way stand for the piece only when something is hidden; else the
      // piece goes on whole.
      std::vector<Eigen::Vector3d> inside = piece.points;
      std::vector<std::vector<Eigen::Vector3d>> cutOff;
      const auto keepInside = [&](const Eigen::Vector3d& n, double d) {
        splitBy(inside, n, d, eps_, in, out);
        if (!out.empty() && !in.empty()) {
          cutOff.push_back(out);
        }
        inside.swap(in);
        return !inside.empty();
      };
      bool any = keepInside(-o.facing.n, -o.facing.d - tolerance - 2.0 * eps_);
      for (std::size_t h = 0; any && h < o.outline.size(); ++h) {
        any = keepInside(o.outline[h].n, o.outline[h].d);
      }
      if (any) {
        pieces_ += cutOff.size() + 1;
        for (std::vector<Eigen::Vector3d>& part : cutOff) {
          next.push_back(boxed(std::move(part)));
        }
        hidden->push_back(Hidden{std::move(inside), k});
      } else {
        next.push_back(std::move(piece));
      }
    }
    pieces.swap(next);
  }
  for (Piece& piece : pieces) {
    seen->push_back(std::move(piece.points));
  }
}

double OcclusionIndex::liftOnto(std::vector<Eigen::Vector3d>& points, int by, double lift) const {
  const Occluder& o = occluders_[static_cast<std::size_t>(by)];
  const HalfSpace& plane = o.facing;
  for (Eigen::Vector3d& q : points) {
    if (orthographic_) {
      if (std::abs(plane.n.z()) > 1e-12) {
        q.z() = -(plane.d + plane.n.x() * q.x() + plane.n.y() * q.y()) / plane.n.z() + lift;
      }
    } else {
      const double along = plane.n.dot(q);
      if (std::abs(along) > 1e-12) {
        q *= -plane.d / along;
        q *= 1.0 - lift / std::max(q.norm(), lift * 2.0);
      }
    }
  }
  return orthographic_ ? o.centre.z() + lift : -(o.centre.norm() - lift);
}

}  // namespace rotviz::render
