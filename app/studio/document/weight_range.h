#pragma once
// The range the studio offers for a component's weight in the edited pose: the component dock's
// slider, spin box and table clamp to it, and the Drag tool's weight solve is bounded by it. The
// decomposition's own weights lie in [0, 1] or [-1, 1].
namespace studio {

inline constexpr double kMinWeight = -1.0;
inline constexpr double kMaxWeight = 2.0;

}  // namespace studio
