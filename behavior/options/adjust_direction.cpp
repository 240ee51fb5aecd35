#include "behavior/options/adjust_direction.hpp"

#include "behavior/options/approach_ball.hpp"
#include "behavior/shot_planner.hpp"

#include <algorithm>

namespace spotkick::behavior {

void AdjustDirection::enter(const OptionContext& ctx) {
  Option::enter(ctx);
  ctx.belief.target_chosen = false;
  ctx.belief.collect_posts = true;
}

OptionOutput AdjustDirection::tick(OptionContext& ctx) {
  const double now = ctx.in.time_s;
  WorldBelief& b = ctx.belief;
  OptionOutput out;
  // Each look lasts a third of look_goal_s (the head needs ~0.2 s to get there).
  const double look_s = ctx.params.look_goal_s / 3.0;
  if (child() == "look_left_post" || child() == "look_right_post" || child() == "look_keeper") {
    out.looking_at_ball = false;
    const Eigen::Vector2d at = child() == "look_left_post"    ? b.left_post
                               : child() == "look_right_post" ? b.right_post
                                                              : b.goal_mid();
    out.head = look_at(b, at, 0.0, ctx.params.camera_height_m);
    if (child_time(now) < look_s) return out;
    if (child() == "look_left_post") {
      go("look_right_post", now);
    } else if (child() == "look_right_post") {
      go("look_keeper", now);
    } else {
      b.collect_posts = false;
      b.adopt_seen_posts();
      // Plan around the whole interval the keeper swept recently, not its last sighting.
      std::optional<double> keeper_s;
      double keeper_half = 0.0;
      if (const auto swept = b.keeper_swept()) {
        keeper_s = 0.5 * (swept->first + swept->second);
        keeper_half = 0.5 * (swept->second - swept->first);
      }
      // The shot starts at the ball: its distance in front of the goal line and its offset
      // along it (the error-aware planner needs both; the widest gap ignores them).
      ShotOrigin origin;
      if (b.ball) {
        const Eigen::Vector2d a = b.goal_axis(), rel = *b.ball - b.goal_line_mid();
        origin.distance_m = std::max(0.05, rel.dot(Eigen::Vector2d(-a.y(), a.x())));
        origin.lateral_m = rel.dot(a);
      }
      b.aim_offset_m = b.aim_override_m ? *b.aim_override_m
                                        : choose_target(ctx.field, keeper_s, keeper_half,
                                                        ctx.params.shot, origin);
      b.target = b.goal_line_mid() + b.aim_offset_m * b.goal_axis();
      b.target_chosen = true;
      go("circle", now);
    }
    return out;
  }
  return walk_to_standoff(ctx);
}

}  // namespace spotkick::behavior
