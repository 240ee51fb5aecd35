"""A keeper that mirrors the ball's y along its line, against the paper's kicker.
Run from the repository root: PYTHONPATH=build/release/python python3 examples/python/mirror_keeper.py"""
import spotkick

def mirror(obs):  # the ball's y, within the keeper's reach
    reach = obs["reach_y_m"]
    return {"target_y": max(-reach, min(reach, obs["ball_position_m"][1]))}

scenario = spotkick.load_scenario("assets/scenarios/keeper_static_centre.yaml", camera={"model": "ideal"})
for seed in range(5):
    r = spotkick.Episode(scenario, seed, keeper=mirror).run()
    print(f"seed {seed}: {r['outcome']:8} crossing {r['crossing']} keeper at shot {r['keeper_at_shot']}")
