#pragma once
// The selectable treatments of the drag's reaction on the fluid (docs/coupling.md 5.4): how
// the fluid side of the particle drag enters the LBM step. One table for the case loader, the
// assembly, `proppant check` and --help.
#include <span>
#include <string_view>

namespace proppant::coupling::exchange {

enum class DragReaction {
  Implicit,  // per-cell friction taken implicitly by the collision, the fluid stepped first
  Explicit,  // the drag impulse of the step spread as a force density for the next fluid step
};

struct DragReactionInfo {
  std::string_view name;     // [coupling] reaction = "..."
  DragReaction scheme;
  std::string_view summary;  // one line for --help
};

std::span<const DragReactionInfo> drag_reactions();
const DragReactionInfo* find_drag_reaction(std::string_view name);  // nullptr if unknown

}  // namespace proppant::coupling::exchange
