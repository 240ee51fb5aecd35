// The referee on scripted ball trajectories. Every expected edge comes from the default
// scenario's numbers (goal line, goal width and height, ball radius, touch lines) and the
// default RefereeParams, so the tests follow the rules, not the implementation's output.
#include "sim/episode/referee.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

namespace spotkick::sim {
namespace {

constexpr double kEps = 1e-3;  // 1 mm either side of an edge

using Velocity = std::function<Eigen::Vector3d(double t)>;
using Touch = std::function<bool(const Eigen::Vector3d& p)>;

Scenario defaults() { return parse_scenario("name: t\n", "t.yaml", "."); }

struct Trial {
  Referee ref;
  std::vector<BallObservation> seen;  // every observation fed, in order
};

// Feeds the referee a ball that rests on the spot at height Z and then moves with
// VELOCITY(t), integrated every DT s (observation i at t = i * DT), until it decides or
// T_END passes. TOUCH(p) says the keeper touches the ball at p.
Trial play(const Scenario& s, const Velocity& velocity, double z, double dt = 0.002,
           double t_end = 30.0, const Touch& touch = {}) {
  Trial run{Referee(s), {}};
  Eigen::Vector3d p(s.ball.spot.x(), s.ball.spot.y(), z);
  for (long i = 0; i * dt <= t_end && !run.ref.outcome(); ++i) {
    BallObservation obs;
    obs.time_s = i * dt;
    obs.velocity = velocity(obs.time_s);
    p += obs.velocity * dt;
    obs.position = p;
    obs.keeper_contact = touch && touch(p);
    obs.keeper_xy = Eigen::Vector2d(s.goal_line_x() - 0.1, 0.001 * i);  // a moving keeper
    run.ref.observe(obs);
    run.seen.push_back(obs);
  }
  return run;
}

// Straight and level from the spot from T0 on, VX along x, aimed so that the centre
// crosses the goal line at y = Y.
Velocity shot_through(const Scenario& s, double y, double vx = 3.0, double t0 = 0.5) {
  const double run = s.goal_line_x() - s.ball.spot.x();
  const Eigen::Vector3d v(vx, (y - s.ball.spot.y()) * vx / run, 0.0);
  return [=](double t) { return t >= t0 ? v : Eigen::Vector3d::Zero(); };
}

// Time of the first observation fed that satisfies PRED (the moment a rule must fire).
double first_time(const Trial& r, const std::function<bool(const BallObservation&)>& pred) {
  for (const BallObservation& o : r.seen)
    if (pred(o)) return o.time_s;
  ADD_FAILURE() << "no observation satisfies the predicate";
  return -1.0;
}

Outcome outcome_of(const Trial& r) {
  EXPECT_TRUE(r.ref.outcome().has_value());
  return r.ref.outcome().value_or(Outcome::error);
}

TEST(Referee, StraightShotIntoTheGoalIsAGoalWithItsCrossingPoint) {
  const Scenario s = defaults();
  const Trial r = play(s, shot_through(s, 0.15), 0.07);
  EXPECT_EQ(outcome_of(r), Outcome::goal);
  EXPECT_FALSE(r.ref.record().keeper_touched);
  ASSERT_TRUE(r.ref.record().crossing.has_value());
  EXPECT_NEAR(r.ref.record().crossing->x(), 0.15, 1e-9);
  EXPECT_NEAR(r.ref.record().crossing->y(), 0.07, 1e-9);
  // In play at the first observation more than in_play_m from the spot; the keeper is
  // recorded where it stood then (it moves every observation).
  const RefereeParams params;
  const double in_play = first_time(r, [&](const BallObservation& o) {
    return (o.position.head<2>() - s.ball.spot).norm() > params.in_play_m;
  });
  ASSERT_TRUE(r.ref.record().time_to_shot_s.has_value());
  EXPECT_DOUBLE_EQ(*r.ref.record().time_to_shot_s, in_play);
  ASSERT_TRUE(r.ref.record().keeper_at_shot.has_value());
  EXPECT_NEAR(r.ref.record().keeper_at_shot->y(), 0.001 * std::lround(in_play / 0.002), 1e-12);
  EXPECT_NEAR(r.ref.record().shot_speed_mps, shot_through(s, 0.15)(1.0).norm(), 1e-12);
}

// The crossing point is (y, z) of the centre, interpolated between observations: with
// 15 cm between observations it is still exact for a straight shot.
TEST(Referee, CrossingPointIsYThenZInterpolatedBetweenObservations) {
  const Scenario s = defaults();
  for (const double dt : {0.002, 0.05}) {
    const Trial r = play(s, shot_through(s, -0.8), 0.35, dt);
    EXPECT_EQ(outcome_of(r), Outcome::goal) << dt;
    ASSERT_TRUE(r.ref.record().crossing.has_value());
    EXPECT_NEAR(r.ref.record().crossing->x(), -0.8, 1e-9) << dt;  // y
    EXPECT_NEAR(r.ref.record().crossing->y(), 0.35, 1e-9) << dt;  // z
  }
}

// Between the posts the whole ball must fit: |y| + r <= width / 2, on either side.
TEST(Referee, PostEdgesBothSides) {
  const Scenario s = defaults();
  const double half = 0.5 * s.goal.width_m, r = s.ball.radius_m;
  for (const double side : {1.0, -1.0}) {
    const auto outcome = [&](double y) {
      return outcome_of(play(s, shot_through(s, side * y), r));
    };
    EXPECT_EQ(outcome(half - r - kEps), Outcome::goal) << side;  // just inside
    EXPECT_EQ(outcome(half - r + kEps), Outcome::miss) << side;  // edge just over the post line
    EXPECT_EQ(outcome(half - 0.5 * r), Outcome::miss) << side;   // centre inside, edge not
    EXPECT_EQ(outcome(half + r), Outcome::miss) << side;         // centre outside
    EXPECT_EQ(outcome(half + 1.0), Outcome::miss) << side;       // far wide
  }
}

// Under the bar likewise: z + r <= height. Off centre (y = 0.4) so that y and z differ.
TEST(Referee, BarEdgeCountsTheBallRadius) {
  const Scenario s = defaults();
  const double h = s.goal.height_m, r = s.ball.radius_m;
  const auto outcome = [&](double z) { return outcome_of(play(s, shot_through(s, 0.4), z)); };
  EXPECT_EQ(outcome(h - r - kEps), Outcome::goal);
  EXPECT_EQ(outcome(h - r + kEps), Outcome::miss);
  EXPECT_EQ(outcome(h - 0.5 * r), Outcome::miss);  // centre under the bar, top of the ball not
  EXPECT_EQ(outcome(h + 0.3), Outcome::miss);
}

// y and z are not interchangeable: a low shot just inside a post (y + r close to the
// width, beyond the height) is a goal, a centred shot whose top is over the bar is not.
TEST(Referee, PostAndBarChecksUseYAndZRespectively) {
  const Scenario s = defaults();
  const double half = 0.5 * s.goal.width_m, h = s.goal.height_m, r = s.ball.radius_m;
  ASSERT_GT(half - r - kEps + r, h);  // the first shot would miss if y were checked against h
  EXPECT_EQ(outcome_of(play(s, shot_through(s, half - r - kEps), r)), Outcome::goal);
  EXPECT_EQ(outcome_of(play(s, shot_through(s, -(half - r - kEps)), r)), Outcome::goal);
  ASSERT_LT(h - 0.5 * r + r, half);  // the second would score if z were checked against half
  EXPECT_EQ(outcome_of(play(s, shot_through(s, 0.0), h - 0.5 * r)), Outcome::miss);
}

// The goal is given when the whole ball is beyond the line (x >= line + r), not when the
// centre crosses it.
TEST(Referee, GoalIsDecidedWhenTheWholeBallIsOverTheLine) {
  const Scenario s = defaults();
  const double line = s.goal_line_x(), r = s.ball.radius_m;
  const Trial run = play(s, shot_through(s, 0.2), r);
  EXPECT_EQ(outcome_of(run), Outcome::goal);
  ASSERT_TRUE(run.ref.decided_at().has_value());
  EXPECT_DOUBLE_EQ(*run.ref.decided_at(), first_time(run, [&](const BallObservation& o) {
    return o.position.x() >= line + r;
  }));
  // Once decided nothing changes it, not even the ball coming back out over a touch line.
  Referee ref = run.ref;
  BallObservation late;
  late.time_s = *ref.decided_at() + 0.1;
  late.position = Eigen::Vector3d(0.0, 0.5 * s.field.width_m + 1.0, r);
  late.velocity = Eigen::Vector3d(0, 5, 0);
  late.keeper_contact = true;
  ref.observe(late);
  EXPECT_EQ(*ref.outcome(), Outcome::goal);
  EXPECT_DOUBLE_EQ(*ref.decided_at(), *run.ref.decided_at());
  EXPECT_FALSE(ref.record().keeper_touched);
}

// The keeper claws the ball back when its centre, not the whole ball, is over the line.
TEST(Referee, BallClawedBackFromOnTheLineIsASaveNotAGoal) {
  const Scenario s = defaults();
  const double line = s.goal_line_x(), r = s.ball.radius_m;
  const double t0 = 0.5, t_turn = t0 + (line + 0.5 * r - s.ball.spot.x()) / 3.0;
  const Velocity v = [=](double t) {
    if (t < t0) return Eigen::Vector3d::Zero().eval();
    if (t < t_turn) return Eigen::Vector3d(3.0, 0, 0);
    if (t < t_turn + 0.5) return Eigen::Vector3d(-1.0, 0, 0);
    return Eigen::Vector3d::Zero().eval();
  };
  const Trial run =
      play(s, v, r, 0.002, 30.0, [&](const Eigen::Vector3d& p) { return p.x() > line; });
  double max_x = 0;
  for (const BallObservation& o : run.seen) max_x = std::max(max_x, o.position.x());
  ASSERT_GT(max_x, line);      // the centre crossed
  ASSERT_LT(max_x, line + r);  // the whole ball never did
  EXPECT_EQ(outcome_of(run), Outcome::save);
  EXPECT_TRUE(run.ref.record().keeper_touched);
}

TEST(Referee, TouchedByTheKeeperThenInIsAGoal) {
  const Scenario s = defaults();
  const double line = s.goal_line_x();
  const Touch at_keeper = [&](const Eigen::Vector3d& p) {
    return p.x() > line - 0.3 && p.x() < line - 0.2;
  };
  const Trial in = play(s, shot_through(s, 0.5), 0.07, 0.002, 30.0, at_keeper);
  EXPECT_EQ(outcome_of(in), Outcome::goal);
  EXPECT_TRUE(in.ref.record().keeper_touched);
  // Touched and then wide of the post: kept out by the keeper, a save.
  const Trial wide =
      play(s, shot_through(s, 0.5 * s.goal.width_m + 0.3), 0.07, 0.002, 30.0, at_keeper);
  EXPECT_EQ(outcome_of(wide), Outcome::save);
  EXPECT_TRUE(wide.ref.record().keeper_touched);
}

TEST(Referee, WideShotIsAMissAndHighShotIsAMiss) {
  const Scenario s = defaults();
  EXPECT_EQ(outcome_of(play(s, shot_through(s, 1.5), 0.07)), Outcome::miss);
  EXPECT_EQ(outcome_of(play(s, shot_through(s, 0.0), 1.5)), Outcome::miss);  // over the bar
}

// Rolling from the spot at V0 decelerating at A: speed v0 - a (t - t0) until it is 0.
Velocity rolling(double v0, double a, double t0 = 0.5) {
  return [=](double t) {
    return Eigen::Vector3d(t < t0 ? 0.0 : std::max(0.0, v0 - a * (t - t0)), 0, 0);
  };
}

// Stopped = under stop_speed for stop_time: a miss, or a save after a keeper touch, decided
// stop_time after the first slow observation.
TEST(Referee, BallStoppingShortIsAMissAndAfterKeeperTouchASave) {
  const Scenario s = defaults();
  const RefereeParams params;
  // v^2 / (2 a) = 1 m < 1.5 m: stops short of the line.
  const Trial miss = play(s, rolling(2.0, 2.0), s.ball.radius_m);
  EXPECT_EQ(outcome_of(miss), Outcome::miss);
  const double slow = first_time(miss, [&](const BallObservation& o) {
    return o.time_s > 0.5 && o.velocity.norm() < params.stop_speed_mps;
  });
  ASSERT_TRUE(miss.ref.decided_at().has_value());
  EXPECT_GE(*miss.ref.decided_at(), slow + params.stop_time_s - 1e-9);
  EXPECT_LE(*miss.ref.decided_at(), slow + params.stop_time_s + 0.002 + 1e-9);
  // 9 / 6.2 = 1.45 m: passes the keeper at x 4.3..4.4, stops before the line.
  const Trial save = play(s, rolling(3.0, 3.1), s.ball.radius_m, 0.002, 30.0,
                          [](const Eigen::Vector3d& p) { return p.x() > 4.3 && p.x() < 4.4; });
  EXPECT_EQ(outcome_of(save), Outcome::save);
  EXPECT_TRUE(save.ref.record().keeper_touched);
}

// Slow spells shorter than stop_time, broken by rolling, do not add up to a stop (under the
// one-touch rule, where a stop anywhere ends the trial: this ball rolls back from the spot).
TEST(Referee, ShortSlowSpellsDoNotAddUpToAStop) {
  const Scenario s = parse_scenario("referee: {one_touch: true}\n", "t.yaml", ".");
  const RefereeParams params;
  const double t0 = 0.5, period = 0.9, fast = 0.2;  // 0.7 s slow spells < stop_time
  ASSERT_LT(period - fast, params.stop_time_s);
  const double last_burst_end = t0 + 5 * period + fast;
  const Velocity v = [=](double t) {
    const bool burst = t >= t0 && t < last_burst_end && std::fmod(t - t0, period) < fast;
    return Eigen::Vector3d(t < t0 ? 0.0 : burst ? -0.5 : -0.3 * params.stop_speed_mps, 0, 0);
  };
  const Trial run = play(s, v, s.ball.radius_m);
  EXPECT_EQ(outcome_of(run), Outcome::miss);
  ASSERT_TRUE(run.ref.decided_at().has_value());
  EXPECT_NEAR(*run.ref.decided_at(), last_burst_end + params.stop_time_s, 0.0041);
}

// Waiting on the spot before the kick is not "stopped": only a ball in play can stop.
TEST(Referee, BallRestingOnTheSpotBeforeTheShotIsNotAMiss) {
  const Scenario s = defaults();
  const RefereeParams params;
  const double t0 = 3.0 * params.stop_time_s;
  const Trial r = play(s, shot_through(s, 0.3, 3.0, t0), s.ball.radius_m);
  EXPECT_EQ(outcome_of(r), Outcome::goal);
  EXPECT_GT(*r.ref.decided_at(), t0);
}

// Out when the whole ball is over a touch line (|y| >= width / 2 + r), on either side, or
// over the far goal line (x <= -length / 2 - r).
TEST(Referee, LeavingOverEitherTouchLineOrTheFarGoalLineIsOut) {
  const Scenario s = defaults();
  const double touch = 0.5 * s.field.width_m, far = -0.5 * s.field.length_m, r = s.ball.radius_m;
  for (const double side : {1.0, -1.0}) {
    const Trial run = play(
        s, [=](double t) { return Eigen::Vector3d(0, t < 0.5 ? 0 : side * 3.0, 0); }, r);
    EXPECT_EQ(outcome_of(run), Outcome::out) << side;
    ASSERT_TRUE(run.ref.decided_at().has_value());
    EXPECT_DOUBLE_EQ(*run.ref.decided_at(), first_time(run, [&](const BallObservation& o) {
      return std::abs(o.position.y()) >= touch + r;
    })) << side;
  }
  const Trial back = play(
      s, [](double t) { return Eigen::Vector3d(t < 0.5 ? 0 : -3.0, 0, 0); }, r);
  EXPECT_EQ(outcome_of(back), Outcome::out);
  EXPECT_DOUBLE_EQ(*back.ref.decided_at(), first_time(back, [&](const BallObservation& o) {
    return o.position.x() <= far - r;
  }));
}

TEST(Referee, NoShotIsATimeoutAtTheLimit) {
  const Scenario s = parse_scenario("time_limit_s: 2\n", "t.yaml", ".");
  ASSERT_DOUBLE_EQ(s.time_limit_s, 2.0);
  const Trial r = play(
      s, [](double) { return Eigen::Vector3d::Zero(); }, s.ball.radius_m);
  EXPECT_EQ(outcome_of(r), Outcome::timeout);
  EXPECT_NEAR(*r.ref.decided_at(), s.time_limit_s, 1e-9);
  EXPECT_FALSE(r.ref.record().time_to_shot_s.has_value());
}

// A ball still creeping (faster than stop_speed) at the limit is a timeout, not a miss.
TEST(Referee, BallStillRollingAtTheLimitIsATimeout) {
  const Scenario s = parse_scenario("time_limit_s: 5\n", "t.yaml", ".");
  const RefereeParams params;
  const Trial r = play(
      s, [&](double) { return Eigen::Vector3d(0, -1.5 * params.stop_speed_mps, 0); },
      s.ball.radius_m);
  EXPECT_EQ(outcome_of(r), Outcome::timeout);
  EXPECT_NEAR(*r.ref.decided_at(), s.time_limit_s, 1e-9);
  EXPECT_TRUE(r.ref.record().time_to_shot_s.has_value());  // it was in play
}

// Shot speed is the peak within shot_speed_window_s of the ball coming into play; a later,
// faster roll does not count.
TEST(Referee, ShotSpeedIsThePeakInTheWindowAfterTheShot) {
  const Scenario s = parse_scenario("time_limit_s: 3\n", "t.yaml", ".");
  const RefereeParams params;
  const double t0 = 0.5;
  const Velocity v = [&](double t) {
    if (t < t0) return Eigen::Vector3d::Zero().eval();
    if (t < t0 + 0.5 * params.shot_speed_window_s) return Eigen::Vector3d(-2.0, 0, 0);
    if (t < t0 + 2.0 * params.shot_speed_window_s) return Eigen::Vector3d(-2.5, 0, 0);
    return Eigen::Vector3d(-0.5, 4.0, 0);  // faster, much later
  };
  const Trial r = play(s, v, s.ball.radius_m, 0.002, 1.5);
  EXPECT_FALSE(r.ref.outcome().has_value());
  EXPECT_DOUBLE_EQ(r.ref.record().shot_speed_mps, 2.5);
}

// One observation of a ball at rest at P (no keeper), with the kicker's state.
BallObservation at_rest(double t, const Eigen::Vector3d& p, bool kicker_finished = false) {
  BallObservation o;
  o.time_s = t;
  o.position = p;
  o.kicker_finished = kicker_finished;
  return o;
}

// Rolls the ball from the spot straight at the goal over DISTANCE (at 1 m/s, then at rest
// there), observing every 2 ms until T_END; returns the referee.
Referee roll_and_rest(const Scenario& s, double distance, double t_end) {
  Referee ref(s);
  const Eigen::Vector3d start(s.ball.spot.x(), s.ball.spot.y(), s.ball.radius_m);
  for (long i = 0; i * 0.002 <= t_end && !ref.outcome(); ++i) {
    const double t = i * 0.002, travelled = std::clamp(t - 0.5, 0.0, distance);
    BallObservation o = at_rest(t, start + Eigen::Vector3d(travelled, 0, 0));
    if (t > 0.5 && travelled < distance) o.velocity = Eigen::Vector3d(1.0, 0, 0);
    ref.observe(o);
  }
  return ref;
}

// The HL referee's rule: a ball at rest ends the trial only when it is entirely inside the
// goal area (x - r past the area's front line, |y| + r inside its width).
TEST(Referee, ABallAtRestEndsTheTrialOnlyEntirelyInsideTheGoalArea) {
  const Scenario s = defaults();
  const double r = s.ball.radius_m;
  const double to_area = (s.goal_line_x() - s.field.goal_area_depth_m) - s.ball.spot.x();
  const Referee inside = roll_and_rest(s, to_area + r + kEps, 5.0);
  EXPECT_EQ(inside.outcome(), Outcome::miss);
  const Referee outside = roll_and_rest(s, to_area + r - kEps, 5.0);
  EXPECT_FALSE(outside.outcome().has_value());
  EXPECT_TRUE(outside.ball_dead());  // the kicker is told the shot failed
  // Under the one-touch rule the same ball ends the trial.
  const Scenario one = parse_scenario("referee: {one_touch: true}\n", "t.yaml", ".");
  EXPECT_EQ(roll_and_rest(one, to_area + r - kEps, 5.0).outcome(), Outcome::miss);
}

// Outside the goal area the ball stays in play: a second touch may score; the trial ends
// as a miss there only once the kicker has ended its play.
TEST(Referee, TheKickerMayPlayABallAtRestAgainAndTheTrialEndsWhenItIsDone) {
  const Scenario s = defaults();
  const Eigen::Vector3d rest(s.ball.spot.x() + 0.2, 0.0, s.ball.radius_m);
  Referee again(s);
  double t = 0.0;
  // First touch: 0.2 m forward, then at rest for 3 s (dead, undecided).
  BallObservation kick = at_rest(t, Eigen::Vector3d(s.ball.spot.x(), 0, s.ball.radius_m));
  kick.kicker_contact = true;
  again.observe(kick);
  for (; t < 3.0; t += 0.002) again.observe(at_rest(t + 0.002, rest));
  ASSERT_FALSE(again.outcome().has_value());
  ASSERT_TRUE(again.ball_dead());
  // Second touch: straight into the goal at 3 m/s.
  Eigen::Vector3d p = rest;
  for (int i = 0; !again.outcome() && i < 2000; ++i) {
    t += 0.002;
    BallObservation o = at_rest(t, p);
    o.velocity = Eigen::Vector3d(3.0, 0, 0);
    o.kicker_contact = i < 3;  // one contact spanning three steps
    again.observe(o);
    EXPECT_FALSE(again.ball_dead());
    p.x() += 3.0 * 0.002;
  }
  EXPECT_EQ(again.outcome(), Outcome::goal);
  EXPECT_EQ(again.record().touches, 2);

  // The same rest, and the kicker ends its play: a miss at that observation.
  Referee done(s);
  done.observe(kick);
  for (t = 0.002; t < 3.0; t += 0.002) done.observe(at_rest(t, rest));
  ASSERT_FALSE(done.outcome().has_value());
  done.observe(at_rest(3.1, rest, true));
  EXPECT_EQ(done.outcome(), Outcome::miss);
  EXPECT_DOUBLE_EQ(*done.decided_at(), 3.1);
  EXPECT_EQ(done.record().touches, 1);
}

// Contacts closer than kTouchGapS are one touch; further apart, two.
TEST(Referee, TouchesAreContactSpellsApart) {
  const Scenario s = defaults();
  Referee ref(s);
  const Eigen::Vector3d p(s.ball.spot.x(), 0, s.ball.radius_m);
  const auto contact = [&](double t) {
    BallObservation o = at_rest(t, p);
    o.kicker_contact = true;
    ref.observe(o);
  };
  contact(0.10);
  contact(0.10 + 0.5 * kTouchGapS);  // the same touch
  contact(0.10 + 0.5 * kTouchGapS + 1.5 * kTouchGapS);
  EXPECT_EQ(ref.record().touches, 2);
}

// The keeper leaving its line (forward, by more than kKeeperOffLineM) before the ball is in
// play is a penalty, recorded; along the line, or after the kick, it is not.
TEST(Referee, AKeeperOffItsLineBeforeTheKickIsRecorded) {
  const Scenario s = defaults();
  const double line = s.goal_line_x() - 0.1;
  const auto run = [&](double forward_before, double forward_after) {
    Referee ref(s);
    Eigen::Vector3d p(s.ball.spot.x(), 0, s.ball.radius_m);
    for (int i = 0; i <= 1000; ++i) {
      const double t = i * 0.002;
      BallObservation o = at_rest(t, p);
      const bool kicked = t > 1.0;
      if (kicked) {
        o.velocity = Eigen::Vector3d(3, 0, 0);
        p.x() += 3 * 0.002;
      }
      // Walks out before the kick; comes out once the ball has moved 10 cm.
      const bool moved = p.x() - s.ball.spot.x() > 0.10;
      const double forward = moved ? forward_after : forward_before * std::min(t, 1.0);
      o.keeper_xy = Eigen::Vector2d(line - forward, 0.3 * t);
      ref.observe(o);
    }
    return ref.record().keeper_penalty;
  };
  EXPECT_TRUE(run(kKeeperOffLineM + 0.02, 0.0));
  EXPECT_FALSE(run(kKeeperOffLineM - 0.02, 0.0));
  EXPECT_FALSE(run(0.0, 1.0));  // after the ball is in play it may come out
}

}  // namespace
}  // namespace spotkick::sim
