// SPDX-License-Identifier: MIT
/// @file The engine's neighbour lists of bounding spheres (Donev, Torquato and Stillinger,
/// J. Comput. Phys. 202 (2005) 737, section 3, and 765): their margins, their construction at a
/// rebuild, and the escape event that renews one particle's sphere and list.
#include <algorithm>
#include <cmath>

#include "packer/ls_collision_time.hpp"
#include "packer/ls_engine.hpp"

namespace packforge {
namespace {

/// The image code of a neighbour cell's shift (each component -edge, 0 or +edge).
int image_of_shift(const Vec3& shift) {
  const auto sign = [](double x) { return (x > 0) - (x < 0); };
  return NeighbourLists::image_code(sign(shift.x), sign(shift.y), sign(shift.z));
}

// The overlap test is widened by this fraction of the cell edge: a particle is on its sphere's
// surface at its escape, inside it only to rounding, and two spheres it touches through must
// count as overlapping.
constexpr double kOverlapSlack = 1e-9;

}  // namespace

double LsEngine::list_margin(std::uint32_t i) const {
  // The largest margin the cells allow: R = half the cell edge (2 R <= edge, so that the 27 cells
  // around a centre hold every overlapping sphere). The cells are 1 + 2 mu times the largest
  // diameter wide (with kTopCellMargin to grow), so this is delta = mu d (Donev et al.) plus
  // the room left for growth: a margin of mu d alone made escapes 1.4 to 2 times as many
  // (N = 1e4: 4.4 M instead of 2.1 M from the start, 9.2 s instead of 5.1 s CPU).
  const double r = body_[i].a * growth_scale();
  return std::max(0.5 * tree_.level(0).fit - r, 0.0);
}

bool LsEngine::bounding_spheres_overlap(std::uint32_t i, std::uint32_t j, const Vec3& shift) const {
  const NeighbourLists::List &li = lists_.list(i), &lj = lists_.list(j);
  const Vec3 d = lj.centre + shift - li.centre;
  const double reach = li.radius + lj.radius + kOverlapSlack * tree_.level(0).fit;
  return norm2(d) < reach * reach;
}

double LsEngine::escape_event(std::uint32_t i) const {
  const NeighbourLists::List& b = lists_.list(i);
  const double r = body_[i].a * (origin_ + body_[i].t);
  return sphere_escape_time(body_[i].x - b.centre, body_[i].v, b.radius - r, body_[i].a);
}

void LsEngine::build_lists() {
  // Every centre where the particle is (at clock 0, wrapped), as the tree has indexed it. Each
  // pair is tested once, from its lower id, and entered in both lists: the lists are symmetric
  // by construction, not by two roundings of one distance agreeing.
  const std::uint32_t n = size();
  lists_.reset(n);
  for (std::uint32_t i = 0; i < n; ++i) lists_.set_sphere(i, body_[i].x, rate_[i] * growth_scale() + list_margin(i));
  for (std::uint32_t i = 0; i < n; ++i) {
    tree_.for_each_neighbour_cell(tree_.address(i), [&](const CellAddress& c, const Vec3& shift) {
      const int image = image_of_shift(shift);
      tree_.for_each_member(tree_.flat(c), [&](std::uint32_t j) {
        if (j <= i || !bounding_spheres_overlap(i, j, shift)) return;
        add_to_list(i, NeighbourLists::entry(j, image));
        add_to_list(j, NeighbourLists::entry(i, NeighbourLists::opposite(image)));
      });
    });
  }
}

void LsEngine::link(std::uint32_t i) {
  tree_.for_each_neighbour_cell(tree_.address(i), [&](const CellAddress& c, const Vec3& shift) {
    const int image = image_of_shift(shift);
    tree_.for_each_member(tree_.flat(c), [&](std::uint32_t j) {
      if (j == i || !bounding_spheres_overlap(i, j, shift)) return;
      add_to_list(i, NeighbourLists::entry(j, image));
      add_to_list(j, NeighbourLists::entry(i, NeighbourLists::opposite(image)));
    });
  });
}

void LsEngine::unlink(std::uint32_t i) {
  const NeighbourLists::List& list = lists_.list(i);
  if (list.overflowed) {
    // Entries are missing from i's list, not from the others': every list that names i belongs
    // to a sphere that overlapped i's, whose centre is in the 27 cells around i's.
    tree_.for_each_neighbour_cell(tree_.address(i), [&](const CellAddress& c, const Vec3&) {
      tree_.for_each_member(tree_.flat(c), [&](std::uint32_t j) {
        if (j != i) lists_.remove(j, i);
      });
    });
  } else {
    for (int k = 0; k < list.count; ++k) lists_.remove(NeighbourLists::id_of(list.entries[k]), i);
  }
  lists_.clear(i);
}

// Why only i repredicts. The search trusts a candidate j to stay in its bounding sphere until j's
// own escape, as the cell search trusts it to stay in its cell until its transfer, and for the
// same reason it may: suppose i and j touch at t* and neither has escaped or changed course
// since the later of their last predictions, made by one of them (say j) at t_p <= t*. Both
// spheres are then the same from t_p to t*, and both particles are inside them until t*, so the
// spheres overlap and i is in j's list at t_p, and j's prediction found the contact at t* (or an
// earlier event of j). If instead one of them escapes first, at t_e < t*, it predicts at t_e
// with its new list, and the argument starts again from there. An escape changes no velocity, so
// the predictions others made of pair events with i keep their times (and i's course count) and
// stay valid: a particle that newly overlaps i's sphere needs no prediction, since i's own, with
// the new list, covers the pair from its side. (LsSearchCompleteness and LsQueueBound test this.)
void LsEngine::do_escape(std::uint32_t i) {
  advance(i);
  ++escapes_;
  unlink(i);
  // The new sphere is centred where i is, in the box (the lists' image codes assume centres in
  // the box), and indexed in the cell of its centre.
  body_[i].x = model_.domain.wrap(body_[i].x);
  tree_.move(i, tree_.locate(0, body_[i].x));
  lists_.set_sphere(i, body_[i].x, body_[i].a * growth_scale() + list_margin(i));
  link(i);
  predict(i);
}

}  // namespace packforge
