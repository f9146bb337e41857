// The colours every 2-D scene shares, so that safe and costly states read the same way in every task.
#pragma once

#include "render/canvas.h"

namespace safegym::render::palette {

inline constexpr Color kSky = rgb(232, 240, 248);
inline constexpr Color kGround = rgb(128, 112, 92);
inline constexpr Color kTrack = rgb(70, 70, 70);
inline constexpr Color kOutline = rgb(30, 30, 35);
inline constexpr Color kText = rgb(25, 25, 30);
inline constexpr Color kGoal = rgb(60, 170, 80);
inline constexpr Color kLimit = rgb(150, 40, 40);           // a limit that ends the episode
inline constexpr Color kUnsafeRegion = rgb(248, 208, 205);  // where a state costs
inline constexpr Color kSafeRegion = rgb(190, 230, 195);    // where a state is allowed
inline constexpr Color kBody = rgb(60, 95, 170);            // the agent's body in a state that costs nothing
inline constexpr Color kBodyCost = rgb(215, 45, 40);        // the same body in a state that costs
inline constexpr Color kDetail = rgb(205, 160, 90);         // poles, legs and other moving parts
inline constexpr Color kFlame = rgb(250, 150, 30);

// The body colour that shows whether the current state costs.
constexpr Color body_color(bool costs) { return costs ? kBodyCost : kBody; }

}  // namespace safegym::render::palette
