# The paper's automaton (paper.yaml) plus recovery transitions it lacks:
#   q2 --w2--> q0  the ball is lost while adjusting the shoot direction
#   q2 --w1--> q1  the ball is far again (it rolled away) while adjusting the direction
#   q3 --w1--> q1  the ball is far again while adjusting the foot
#   q4 --w7--> q0  the shot failed and the ball lies still outside the goal area, in play
#                  (the referee's signal): find it and play it again; the paper's table
#                  ends there (q4 --w7--> q5), its robot takes one touch
states:
  - {id: q0, name: find ball, option: find_ball}
  - {id: q1, name: approach ball, option: approach_ball}
  - {id: q2, name: adjust shoot direction, option: adjust_direction}
  - {id: q3, name: adjust foot, option: adjust_foot}
  - {id: q4, name: shoot, option: shoot}
  - {id: q5, name: goal, option: done}
letters:
  - {id: w1, meaning: the robot found the ball but the distance is longer}
  - {id: w2, meaning: the ball is out of the vision of the robot}
  - {id: w3, meaning: the distance is enough to adjust the shoot direction}
  - {id: w4, meaning: the shoot direction is adjusted}
  - {id: w5, meaning: the condition for shooting is satisfied}
  - {id: w6, meaning: success for shooting}
  - {id: w7, meaning: failed for shooting}
initial: q0
final: [q5]
transitions:
  - [q0, w1, q1]
  - [q0, w3, q2]
  - [q0, w4, q3]
  - [q1, w2, q0]
  - [q1, w3, q2]
  - [q2, w4, q3]
  - [q3, w2, q0]
  - [q3, w5, q4]
  - [q4, w6, q5]
  - [q4, w7, q0]
  - [q2, w2, q0]
  - [q2, w1, q1]
  - [q3, w1, q1]
