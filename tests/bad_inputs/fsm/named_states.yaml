# The paper's automaton with its own state names (each state names its option) A = (Q, Sigma, delta, search, {end}), formula (4), section 3.1.
# A letter with no transition from the current state leaves the state unchanged.
states:
  - {id: search, name: find ball, option: find_ball}
  - {id: walk, name: approach ball, option: approach_ball}
  - {id: aim, name: adjust shoot direction, option: adjust_direction}
  - {id: place, name: adjust foot, option: adjust_foot}
  - {id: kick, name: shoot, option: shoot}
  - {id: end, name: goal, option: done}
letters:
  - {id: w1, meaning: the robot found the ball but the distance is longer}
  - {id: w2, meaning: the ball is out of the vision of the robot}
  - {id: w3, meaning: the distance is enough to adjust the shoot direction}
  - {id: w4, meaning: the shoot direction is adjusted}
  - {id: w5, meaning: the condition for shooting is satisfied}
  - {id: w6, meaning: success for shooting}
  - {id: w7, meaning: failed for shooting}
initial: search
final: [end]
transitions:
  - [search, w1, walk]
  - [search, w3, aim]
  - [search, w4, place]
  - [walk, w2, search]
  - [walk, w3, aim]
  - [aim, w4, place]
  - [place, w2, search]
  - [place, w5, kick]
  - [kick, w6, end]
  - [kick, w7, end]
