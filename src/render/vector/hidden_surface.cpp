#include "hidden_surface.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <tuple>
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
  // Its box as seen (x/−z, y/−z in perspective; x, y in orthographic views), for the groups.
  Eigen::AlignedBox2d seen;
};

double areaOf(const std::vector<Eigen::Vector3d>& points) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (std::size_t i = 1; i + 1 < points.size(); ++i) {
    sum += (points[i] - points[0]).cross(points[i + 1] - points[0]);
  }
  return sum.norm() / 2.0;
}

// A node is a split (a plane, what lies on it, the two sides), a group (cells seen apart,
// painted one after another in any order) or a leaf (a cell with nothing left to split).
struct Node {
  bool leaf = true;
  Plane plane;
  std::vector<int> polygons;  // on the plane (or in the leaf's cell)
  std::vector<int> segments;  // on the plane (or in the leaf's cell)
  int front = -1;
  int back = -1;
  std::vector<int> groups;  // a group's cells
};

enum class Side { On, Front, Back, Spanning };

// What is still to be ordered in a cell: its polygons and segments, and the node it becomes.
struct Cell {
  int node = 0;
  std::vector<int> polygons;
  std::vector<int> segments;
  // The count of primitives when the cell's last ancestor looked for groups in it.
  std::size_t looked = 0;
};

// Groups are looked for in a cell of at least this many primitives, and again only once the
// cell has at most half as many as where they were last looked for (the search sorts them).
constexpr std::size_t kGroupsFrom = 8;

class Tree {
 public:
  Tree(std::vector<ViewPrimitive> primitives, bool orthographic, double scale,
       const HidingBudget& budget, double apart)
      : orthographic_(orthographic),
        eps_(1e-9 * std::max(scale, 1e-6)),
        apart_(apart),
        budget_(budget) {
    Cell all;
    for (ViewPrimitive& p : primitives) {
      Entry entry{std::move(p), Plane{}, 0.0, {}};
      if (entry.primitive.segment) {
        if (entry.primitive.points.size() == 2 &&
            (entry.primitive.points[1] - entry.primitive.points[0]).norm() > eps_) {
          all.segments.push_back(add(std::move(entry)));
        }
      } else if (entry.primitive.points.size() >= 3 &&
                 planeOf(entry.primitive.points, &entry.plane)) {
        entry.area = areaOf(entry.primitive.points);
        all.polygons.push_back(add(std::move(entry)));
      }
    }
    all.looked = std::numeric_limits<std::size_t>::max();
    build(std::move(all));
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
      if (!node.groups.empty()) {
        for (auto g = node.groups.rbegin(); g != node.groups.rend(); ++g) {
          stack.emplace_back(*g, false);
        }
        continue;
      }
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
    entry.seen = seenBox(entry.primitive.points);
    entries_.push_back(std::move(entry));
    return static_cast<int>(entries_.size() - 1);
  }

  [[nodiscard]] const Entry& at(int index) const {
    return entries_[static_cast<std::size_t>(index)];
  }

  // The box of `points` as seen; all the plane where a point lies at or behind the eye.
  [[nodiscard]] Eigen::AlignedBox2d seenBox(const std::vector<Eigen::Vector3d>& points) const {
    Eigen::AlignedBox2d box;
    for (const Eigen::Vector3d& q : points) {
      if (orthographic_) {
        box.extend(q.head<2>());
      } else if (q.z() < -eps_) {
        box.extend(Eigen::Vector2d(q.x() / -q.z(), q.y() / -q.z()));
      } else {
        const double far = std::numeric_limits<double>::max();
        return Eigen::AlignedBox2d(Eigen::Vector2d(-far, -far), Eigen::Vector2d(far, far));
      }
    }
    return box;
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

  // The cell's primitives in the groups that are seen apart, by cuts along x and y between
  // their boxes (recursively, each group cut again the other way); one group when there are no
  // such cuts. Primitives of one unit are kept together. The groups come in the order of their
  // boxes, so that the result is deterministic.
  std::vector<Cell> seenApart(const Cell& cell) {
    // The cell's primitives, polygons then segments, and the item each belongs to: a unit's
    // primitives make one item, each other primitive one of its own.
    std::vector<int> all = cell.polygons;
    all.insert(all.end(), cell.segments.begin(), cell.segments.end());
    std::vector<std::uint32_t> itemOf(all.size());
    std::vector<Eigen::AlignedBox2d> boxes;
    boxes.reserve(all.size());
    std::vector<std::pair<int, std::uint32_t>> units;  // (unit, position in `all`)
    for (std::uint32_t i = 0; i < all.size(); ++i) {
      const Entry& entry = at(all[i]);
      if (entry.primitive.unit >= 0) {
        units.emplace_back(entry.primitive.unit, i);
      } else {
        itemOf[i] = static_cast<std::uint32_t>(boxes.size());
        boxes.push_back(entry.seen);
      }
    }
    std::sort(units.begin(), units.end());
    for (std::size_t u = 0; u < units.size(); ++u) {
      if (u == 0 || units[u].first != units[u - 1].first) {
        boxes.emplace_back();
      }
      itemOf[units[u].second] = static_cast<std::uint32_t>(boxes.size() - 1);
      boxes.back().extend(at(all[units[u].second]).seen);
    }
    tests_ += all.size();

    // The groups of items, each a run of `order`: cut along one axis where no box reaches
    // across, then each part along the other, until neither axis cuts.
    std::vector<std::uint32_t> order(boxes.size());
    for (std::uint32_t i = 0; i < order.size(); ++i) {
      order[i] = i;
    }
    std::vector<std::pair<std::size_t, std::size_t>> groups;  // [begin, end) of `order`
    // (a run of `order` still to cut, the axis to cut it along, whether the other axis has just
    // failed to cut it)
    std::vector<std::tuple<std::size_t, std::size_t, int, bool>> work{{0, order.size(), 0, false}};
    std::vector<std::size_t> cuts;
    while (!work.empty()) {
      // Not a structured binding: the sort's lambda below captures the axis (clang 15).
      const std::size_t begin = std::get<0>(work.back());
      const std::size_t end = std::get<1>(work.back());
      const int axis = std::get<2>(work.back());
      const bool otherFailed = std::get<3>(work.back());
      work.pop_back();
      const auto first = order.begin() + static_cast<std::ptrdiff_t>(begin);
      const auto last = order.begin() + static_cast<std::ptrdiff_t>(end);
      std::sort(first, last, [&](std::uint32_t a, std::uint32_t b) {
        const double ma = boxes[a].min()[axis];
        const double mb = boxes[b].min()[axis];
        return ma != mb ? ma < mb : a < b;
      });
      cuts.clear();
      double reach = boxes[order[begin]].max()[axis];
      for (std::size_t i = begin + 1; i < end; ++i) {
        if (boxes[order[i]].min()[axis] > reach + apart_) {
          cuts.push_back(i);
        }
        reach = std::max(reach, boxes[order[i]].max()[axis]);
      }
      if (cuts.empty()) {
        if (otherFailed || end - begin == 1) {
          groups.emplace_back(begin, end);
        } else {
          work.emplace_back(begin, end, 1 - axis, true);
        }
        continue;
      }
      // Pushed last to first, so that the groups come out in the order of the cuts.
      cuts.push_back(end);
      for (std::size_t c = cuts.size(); c-- > 0;) {
        work.emplace_back(c == 0 ? begin : cuts[c - 1], cuts[c], 1 - axis, false);
      }
    }
    if (groups.size() == 1) {
      return {};
    }
    std::vector<std::uint32_t> groupOf(boxes.size());
    for (std::uint32_t g = 0; g < groups.size(); ++g) {
      for (std::size_t i = groups[g].first; i < groups[g].second; ++i) {
        groupOf[order[i]] = g;
      }
    }
    std::vector<Cell> out(groups.size());
    for (std::size_t i = 0; i < all.size(); ++i) {
      Cell& into = out[groupOf[itemOf[i]]];
      (i < cell.polygons.size() ? into.polygons : into.segments).push_back(all[i]);
    }
    for (Cell& c : out) {
      c.looked = c.polygons.size() + c.segments.size();
    }
    return out;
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

  // The two pieces of segment `index` on each side of the plane it spans.
  void splitSegment(int index, const Plane& plane, std::vector<int>& front,
                    std::vector<int>& back) {
    const Entry source = entries_[static_cast<std::size_t>(index)];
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
    const int first = add(std::move(head));
    const int second = add(std::move(tail));
    (da > 0.0 ? front : back).push_back(first);
    (db > 0.0 ? front : back).push_back(second);
  }

  // Sorts `items` (but `splitter`) by their side of `plane` into `on` and the two sides' lists,
  // cutting those that span it with `split`.
  void sortBySide(const std::vector<int>& items, const Plane& plane, int splitter,
                  std::vector<int>& on, std::vector<int>& front, std::vector<int>& back,
                  void (Tree::*split)(int, const Plane&, std::vector<int>&, std::vector<int>&)) {
    for (const int p : items) {
      if (p == splitter) {
        continue;
      }
      switch (side(plane, at(p).primitive.points)) {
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
          (this->*split)(p, plane, front, back);
          break;
      }
    }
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
      if (at(p).area > at(largest).area) {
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
      const Plane& plane = at(candidate).plane;
      long long front = 0;
      long long back = 0;
      long long spanning = 0;
      for (int p : polygons) {
        switch (side(plane, at(p).primitive.points)) {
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

  // A leaf of polygons that split nothing: painted from the farthest to the nearest, then its
  // segments.
  void makeLeaf(Cell cell) {
    std::vector<std::pair<double, int>> byDistance;
    for (int p : cell.polygons) {
      const ViewPrimitive& primitive = at(p).primitive;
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
    Node& leaf = nodes_[static_cast<std::size_t>(cell.node)];
    for (const auto& [distance, p] : byDistance) {
      leaf.polygons.push_back(p);
    }
    leaf.segments = std::move(cell.segments);
  }

  void build(Cell all) {
    nodes_.emplace_back();
    std::vector<Cell> work;
    work.push_back(std::move(all));
    while (!work.empty() && !overBudget()) {
      Cell cell = std::move(work.back());
      work.pop_back();
      const std::size_t count = cell.polygons.size() + cell.segments.size();
      if (apart_ >= 0.0 && count >= kGroupsFrom && 2 * count <= cell.looked &&
          !cell.polygons.empty()) {
        std::vector<Cell> groups = seenApart(cell);
        if (!groups.empty()) {
          for (Cell& group : groups) {
            group.node = static_cast<int>(nodes_.size());
            nodes_[static_cast<std::size_t>(cell.node)].groups.push_back(group.node);
            nodes_.emplace_back();
          }
          nodes_[static_cast<std::size_t>(cell.node)].leaf = false;
          for (auto g = groups.rbegin(); g != groups.rend(); ++g) {
            work.push_back(std::move(*g));
          }
          continue;
        }
        cell.looked = count;
      }
      std::vector<int> candidates;
      for (int p : cell.polygons) {
        if (at(p).primitive.splits) {
          candidates.push_back(p);
        }
      }
      if (candidates.empty()) {
        tests_ += cell.segments.size();
        makeLeaf(std::move(cell));
        continue;
      }
      // The candidates' scans and the split below: each polygon tested against up to 7 planes.
      tests_ += 7 * cell.polygons.size() + cell.segments.size();
      const int splitter = chooseSplitter(candidates);
      const Plane plane = at(splitter).plane;

      // The splitter lies on its plane even when it is not quite flat.
      std::vector<int> on = {splitter};
      Cell front{static_cast<int>(nodes_.size()), {}, {}, cell.looked};
      Cell back{static_cast<int>(nodes_.size() + 1), {}, {}, cell.looked};
      sortBySide(cell.polygons, plane, splitter, on, front.polygons, back.polygons,
                 &Tree::splitPolygon);
      std::vector<int> onSegments;
      sortBySide(cell.segments, plane, -1, onSegments, front.segments, back.segments,
                 &Tree::splitSegment);
      // What lies in one plane is painted as the GL renderer's depth test draws it there: the
      // opaque polygons in the order of their sources (a later one wins at an equal depth), then
      // the translucent ones over them (drawn after the opaque ones) — a disc on a face shows.
      std::stable_sort(on.begin(), on.end(), [&](int a, int b) {
        const ViewPrimitive& pa = at(a).primitive;
        const ViewPrimitive& pb = at(b).primitive;
        const bool ta = pa.color.a < 1.0f;
        const bool tb = pb.color.a < 1.0f;
        return ta != tb ? tb : pa.source < pb.source;
      });
      nodes_.emplace_back();
      nodes_.emplace_back();
      Node& node = nodes_[static_cast<std::size_t>(cell.node)];
      node.leaf = false;
      node.plane = plane;
      node.polygons = std::move(on);
      node.segments = std::move(onSegments);
      node.front = front.node;
      node.back = back.node;
      work.push_back(std::move(back));
      work.push_back(std::move(front));
    }
  }

  bool orthographic_;
  double eps_;
  double apart_;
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
                                                 const HidingBudget& budget, double apart) {
  if (primitives.empty()) {
    return std::vector<ViewPrimitive>{};
  }
  const std::size_t given = primitives.size();
  Tree tree(std::move(primitives), orthographic, scale, budget, apart);
  if (tree.overBudget()) {
    return overBudgetError("cut the figure's " + std::to_string(given) + " polygons and lines",
                           budget);
  }
  return tree.paint();
}

Error overBudgetError(const std::string& what, const HidingBudget& budget) {
  return Error{"the exact hiding of the vector output would " + what + " into more than " +
               std::to_string(budget.pieces) + " pieces or take more than " +
               std::to_string(budget.tests / 1'000'000) +
               " million plane tests, past its budget (too many crossing objects): draw it as a "
               "PNG, or with fewer objects"};
}

}  // namespace rotviz::render
