#include "hidden_surface.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <utility>

namespace rotviz::render {
namespace {

// n·p + d = 0, n of unit length.
struct Plane {
  Eigen::Vector3d n = Eigen::Vector3d::UnitZ();
  double d = 0.0;
  [[nodiscard]] double distance(const Eigen::Vector3d& p) const { return n.dot(p) + d; }
};

// The plane of a polygon by Newell's normal, even when some of its points nearly coincide.
bool planeOf(const std::vector<Eigen::Vector3d>& points, Plane* plane) {
  const Eigen::Vector3d normal = newellNormal(points);
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& a : points) {
    centre += a;
  }
  const double length = normal.norm();
  if (!(length > 0.0) || !std::isfinite(length)) {
    return false;
  }
  plane->n = normal / length;
  plane->d = -plane->n.dot(centre / static_cast<double>(points.size()));
  return true;
}

struct Entry {
  ViewPrimitive primitive;
  Plane plane;        // polygons
  double area = 0.0;  // polygons
};

double areaOf(const std::vector<Eigen::Vector3d>& points) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (std::size_t i = 1; i + 1 < points.size(); ++i) {
    sum += (points[i] - points[0]).cross(points[i + 1] - points[0]);
  }
  return sum.norm() / 2.0;
}

struct Node {
  bool leaf = true;
  Plane plane;
  std::vector<int> polygons;  // on the plane
  std::vector<int> segments;  // on the plane (or in the leaf's cell)
  int front = -1;
  int back = -1;
};

enum class Side { On, Front, Back, Spanning };

class Tree {
 public:
  Tree(std::vector<ViewPrimitive> primitives, bool orthographic, double scale,
       const HidingBudget& budget)
      : orthographic_(orthographic), eps_(1e-9 * std::max(scale, 1e-6)), budget_(budget) {
    std::vector<int> polygons;
    std::vector<int> segments;
    for (ViewPrimitive& p : primitives) {
      Entry entry{std::move(p), Plane{}};
      if (entry.primitive.segment) {
        if (entry.primitive.points.size() == 2 &&
            (entry.primitive.points[1] - entry.primitive.points[0]).norm() > eps_) {
          segments.push_back(add(std::move(entry)));
        }
      } else if (entry.primitive.points.size() >= 3 &&
                 planeOf(entry.primitive.points, &entry.plane)) {
        entry.area = areaOf(entry.primitive.points);
        polygons.push_back(add(std::move(entry)));
      }
    }
    build(std::move(polygons));
    for (std::size_t i = 0; i < segments.size() && !overBudget(); ++i) {
      insertSegment(segments[i]);
    }
  }

  // Whether the work passed the budget (the tree is then incomplete and not to be painted).
  [[nodiscard]] bool overBudget() const {
    return entries_.size() > budget_.pieces || tests_ > budget_.tests;
  }

  std::vector<ViewPrimitive> paint() {
    std::vector<ViewPrimitive> out;
    out.reserve(entries_.size());
    std::vector<std::pair<int, bool>> stack{{0, false}};
    while (!stack.empty()) {
      const auto [k, emit] = stack.back();
      stack.pop_back();
      const Node& node = nodes_[static_cast<std::size_t>(k)];
      if (emit || node.leaf) {
        for (int p : node.polygons) {
          out.push_back(std::move(entries_[static_cast<std::size_t>(p)].primitive));
        }
        for (int s : node.segments) {
          out.push_back(std::move(entries_[static_cast<std::size_t>(s)].primitive));
        }
        continue;
      }
      // The far side first, then what lies on the plane, then the near side.
      const bool eyeInFront = orthographic_ ? node.plane.n.z() >= 0.0 : node.plane.d >= 0.0;
      const int nearChild = eyeInFront ? node.front : node.back;
      const int farChild = eyeInFront ? node.back : node.front;
      stack.emplace_back(nearChild, false);
      stack.emplace_back(k, true);
      stack.emplace_back(farChild, false);
    }
    return out;
  }

 private:
  int add(Entry entry) {
    entries_.push_back(std::move(entry));
    return static_cast<int>(entries_.size() - 1);
  }

  Side side(const Plane& plane, const std::vector<Eigen::Vector3d>& points) const {
    bool front = false;
    bool back = false;
    for (const Eigen::Vector3d& p : points) {
      const double d = plane.distance(p);
      front = front || d > eps_;
      back = back || d < -eps_;
    }
    return front && back ? Side::Spanning : front ? Side::Front : back ? Side::Back : Side::On;
  }

  // The pieces of polygon `index` on each side of the plane (either may be empty).
  void splitPolygon(int index, const Plane& plane, std::vector<int>& front,
                    std::vector<int>& back) {
    const Entry source = entries_[static_cast<std::size_t>(index)];
    const std::vector<Eigen::Vector3d>& points = source.primitive.points;
    const std::vector<std::uint8_t>& inner = source.primitive.inner;
    std::vector<Eigen::Vector3d> f;
    std::vector<Eigen::Vector3d> b;
    // Each piece's edges as in `inner`: the part of an edge of the polygon keeps its mark, the
    // cut is inner.
    std::vector<std::uint8_t> fInner;
    std::vector<std::uint8_t> bInner;
    for (std::size_t i = 0; i < points.size(); ++i) {
      const Eigen::Vector3d& p = points[i];
      const Eigen::Vector3d& q = points[(i + 1) % points.size()];
      const double dp = plane.distance(p);
      const double dq = plane.distance(q);
      const std::uint8_t mark = inner.empty() ? 1 : inner[i];
      if (dp >= -eps_) {
        f.push_back(p);
        fInner.push_back(dq >= -eps_ || dp > eps_ ? mark : 1);
      }
      if (dp <= eps_) {
        b.push_back(p);
        bInner.push_back(dq <= eps_ || dp < -eps_ ? mark : 1);
      }
      if ((dp > eps_ && dq < -eps_) || (dp < -eps_ && dq > eps_)) {
        const Eigen::Vector3d x = p + (q - p) * (dp / (dp - dq));
        f.push_back(x);
        fInner.push_back(dq > eps_ ? mark : 1);
        b.push_back(x);
        bInner.push_back(dq < -eps_ ? mark : 1);
      }
    }
    const auto keep = [&](std::vector<Eigen::Vector3d> piece, std::vector<std::uint8_t> marks,
                          std::vector<int>& into) {
      if (piece.size() >= 3) {
        Entry entry = source;
        entry.primitive.points = std::move(piece);
        entry.primitive.inner = inner.empty() ? std::vector<std::uint8_t>{} : std::move(marks);
        into.push_back(add(std::move(entry)));
      }
    };
    keep(std::move(f), std::move(fInner), front);
    keep(std::move(b), std::move(bInner), back);
  }

  // Of a few candidates — the largest polygon (big faces cut into many pieces otherwise) and
  // some spread over the list (of polygons that may split) — the plane that cuts the fewest
  // polygons and divides the rest most evenly.
  int chooseSplitter(const std::vector<int>& polygons) const {
    const std::size_t count = polygons.size();
    const std::size_t spread = std::min<std::size_t>(count, 5);
    std::vector<int> candidates;
    int largest = polygons[0];
    for (int p : polygons) {
      if (entries_[static_cast<std::size_t>(p)].area >
          entries_[static_cast<std::size_t>(largest)].area) {
        largest = p;
      }
    }
    candidates.push_back(largest);
    for (std::size_t c = 0; c < spread; ++c) {
      candidates.push_back(polygons[c * count / spread]);
    }
    int best = polygons[0];
    long long bestScore = -1;
    for (const int candidate : candidates) {
      const Plane& plane = entries_[static_cast<std::size_t>(candidate)].plane;
      long long front = 0;
      long long back = 0;
      long long spanning = 0;
      for (int p : polygons) {
        switch (side(plane, entries_[static_cast<std::size_t>(p)].primitive.points)) {
          case Side::Front:
            ++front;
            break;
          case Side::Back:
            ++back;
            break;
          case Side::Spanning:
            ++spanning;
            break;
          case Side::On:
            break;
        }
      }
      const long long score = 8 * spanning + std::llabs(front - back);
      if (bestScore < 0 || score < bestScore) {
        bestScore = score;
        best = candidate;
      }
    }
    return best;
  }

  void build(std::vector<int> all) {
    nodes_.emplace_back();
    std::vector<std::pair<int, std::vector<int>>> work;
    work.emplace_back(0, std::move(all));
    while (!work.empty() && !overBudget()) {
      auto [k, polygons] = std::move(work.back());
      work.pop_back();
      if (polygons.empty()) {
        continue;  // a leaf: an empty cell
      }
      // The candidates' scans and the split below: each polygon tested against up to 7 planes.
      tests_ += 7 * polygons.size();
      std::vector<int> candidates;
      for (int p : polygons) {
        if (entries_[static_cast<std::size_t>(p)].primitive.splits) {
          candidates.push_back(p);
        }
      }
      if (candidates.empty()) {
        // A leaf of polygons that split nothing: painted from the farthest to the nearest.
        std::vector<std::pair<double, int>> byDistance;
        for (int p : polygons) {
          const ViewPrimitive& primitive = entries_[static_cast<std::size_t>(p)].primitive;
          if (!std::isnan(primitive.sortDepth)) {
            byDistance.emplace_back(primitive.sortDepth, p);
            continue;
          }
          const std::vector<Eigen::Vector3d>& points = primitive.points;
          Eigen::Vector3d centre = Eigen::Vector3d::Zero();
          for (const Eigen::Vector3d& q : points) {
            centre += q;
          }
          centre /= static_cast<double>(points.size());
          byDistance.emplace_back(orthographic_ ? centre.z() : -centre.norm(), p);
        }
        std::stable_sort(byDistance.begin(), byDistance.end());
        Node& leaf = nodes_[static_cast<std::size_t>(k)];
        for (const auto& [distance, p] : byDistance) {
          leaf.polygons.push_back(p);
        }
        continue;
      }
      const int splitter = chooseSplitter(candidates);
      const Plane plane = entries_[static_cast<std::size_t>(splitter)].plane;

      // The splitter lies on its plane even when it is not quite flat.
      std::vector<int> on = {splitter};
      std::vector<int> front;
      std::vector<int> back;
      for (int p : polygons) {
        if (p == splitter) {
          continue;
        }
        switch (side(plane, entries_[static_cast<std::size_t>(p)].primitive.points)) {
          case Side::On:
            on.push_back(p);
            break;
          case Side::Front:
            front.push_back(p);
            break;
          case Side::Back:
            back.push_back(p);
            break;
          case Side::Spanning:
            splitPolygon(p, plane, front, back);
            break;
        }
      }
      // What lies in one plane is painted as the GL renderer's depth test draws it there: the
      // opaque polygons in the order of their sources (a later one wins at an equal depth), then
      // the translucent ones over them (drawn after the opaque ones) — a disc on a face shows.
      std::stable_sort(on.begin(), on.end(), [&](int a, int b) {
        const ViewPrimitive& pa = entries_[static_cast<std::size_t>(a)].primitive;
        const ViewPrimitive& pb = entries_[static_cast<std::size_t>(b)].primitive;
        const bool ta = pa.color.a < 1.0f;
        const bool tb = pb.color.a < 1.0f;
        return ta != tb ? tb : pa.source < pb.source;
      });
      const int frontNode = static_cast<int>(nodes_.size());
      nodes_.emplace_back();
      const int backNode = static_cast<int>(nodes_.size());
      nodes_.emplace_back();
      Node& node = nodes_[static_cast<std::size_t>(k)];
      node.leaf = false;
      node.plane = plane;
      node.polygons = std::move(on);
      node.front = frontNode;
      node.back = backNode;
      work.emplace_back(backNode, std::move(back));
      work.emplace_back(frontNode, std::move(front));
    }
  }

  void insertSegment(int segment) {
    std::vector<std::pair<int, int>> work{{0, segment}};  // node, segment
    while (!work.empty() && !overBudget()) {
      const auto [k, s] = work.back();
      work.pop_back();
      ++tests_;
      Node& node = nodes_[static_cast<std::size_t>(k)];
      if (node.leaf) {
        node.segments.push_back(s);
        continue;
      }
      const Plane plane = node.plane;
      const int frontNode = node.front;
      const int backNode = node.back;
      const std::vector<Eigen::Vector3d>& points =
          entries_[static_cast<std::size_t>(s)].primitive.points;
      switch (side(plane, points)) {
        case Side::On:
          node.segments.push_back(s);
          break;
        case Side::Front:
          work.emplace_back(frontNode, s);
          break;
        case Side::Back:
          work.emplace_back(backNode, s);
          break;
        case Side::Spanning: {
          const Entry source = entries_[static_cast<std::size_t>(s)];
          const Eigen::Vector3d& a = source.primitive.points[0];
          const Eigen::Vector3d& b = source.primitive.points[1];
          const double da = plane.distance(a);
          const double db = plane.distance(b);
          const Eigen::Vector3d x = a + (b - a) * (da / (da - db));
          Entry head = source;
          head.primitive.points = {a, x};
          head.primitive.endIsEnd = false;
          Entry tail = source;
          tail.primitive.points = {x, b};
          tail.primitive.startIsEnd = false;
          const int firstIndex = add(std::move(head));
          const int secondIndex = add(std::move(tail));
          work.emplace_back(da > 0.0 ? frontNode : backNode, firstIndex);
          work.emplace_back(db > 0.0 ? frontNode : backNode, secondIndex);
          break;
        }
      }
    }
  }

  bool orthographic_;
  double eps_;
  HidingBudget budget_;
  std::uint64_t tests_ = 0;
  std::vector<Entry> entries_;
  std::vector<Node> nodes_;
};

}  // namespace

Eigen::Vector3d newellNormal(const std::vector<Eigen::Vector3d>& points) {
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector3d& a = points[i];
    const Eigen::Vector3d& b = points[(i + 1) % points.size()];
    normal += Eigen::Vector3d((a.y() - b.y()) * (a.z() + b.z()), (a.z() - b.z()) * (a.x() + b.x()),
                              (a.x() - b.x()) * (a.y() + b.y()));
  }
  return normal;
}

Result<std::vector<ViewPrimitive>> paintersOrder(std::vector<ViewPrimitive> primitives,
                                                 bool orthographic, double scale,
                                                 const HidingBudget& budget) {
  if (primitives.empty()) {
    return std::vector<ViewPrimitive>{};
  }
  const std::size_t given = primitives.size();
  Tree tree(std::move(primitives), orthographic, scale, budget);
  if (tree.overBudget()) {
    return Error{"the exact hiding of the vector output would cut the figure's " +
                 std::to_string(given) + " polygons and lines into more than " +
                 std::to_string(budget.pieces) + " pieces or take more than " +
                 std::to_string(budget.tests / 1'000'000) +
                 " million plane tests, its budget (too many crossing objects): draw it as a "
                 "PNG, or with fewer objects"};
  }
  return tree.paint();
}

}  // namespace rotviz::render
