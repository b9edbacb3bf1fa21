// The table of drag-reaction treatments (docs/coupling.md 5.4).
#include "coupling/exchange/reaction.hpp"

namespace proppant::coupling::exchange {

namespace {
constexpr DragReactionInfo kReactions[] = {
    {"implicit", DragReaction::Implicit,
     "fluid first, the grains' drag as an implicit friction per cell (stable for any bed); conserves momentum"},
    {"explicit", DragReaction::Explicit,
     "grains first, their drag impulse spread on the fluid; unstable above a drag stiffness of 2"},
};
}  // namespace

std::span<const DragReactionInfo> drag_reactions() { return kReactions; }

const DragReactionInfo* find_drag_reaction(std::string_view name) {
  for (const auto& r : kReactions)
    if (r.name == name) return &r;
  return nullptr;
}

}  // namespace proppant::coupling::exchange
