# The agent goalkeeper's automaton (policy `agent`), in the kicker's format: states with the
# option (child machine) each runs, letters from the keeper's symboliser, one initial state,
# final states and a partial transition function (a letter with no transition leaves the
# state unchanged). The symboliser's letters are explained in docs/design.md (The agent
# keeper) and its thresholds in keeper_params.yaml.
states:
  - {id: s0, name: position on the bisector, option: position}
  - {id: s1, name: track the shot, option: track}
  - {id: s2, name: block, option: block}
  - {id: s3, name: dive, option: dive}
  - {id: s4, name: recover, option: recover}
  - {id: s5, name: play over, option: done}
letters:
  - {id: k1, meaning: the ball is seen}
  - {id: k2, meaning: the ball is lost}
  - {id: k3, meaning: the ball moves toward the goal}
  - {id: k4, meaning: the predicted crossing is within standing reach}
  - {id: k5, meaning: the crossing is out of standing reach and the ball arrives within a dive's time}
  - {id: k6, meaning: the dive is over}
  - {id: k7, meaning: standing again}
  - {id: k8, meaning: the referee decided the play}
initial: s0
final: [s5]
transitions:
  - [s0, k3, s1]
  - [s0, k4, s2]
  - [s0, k5, s3]
  - [s0, k8, s5]
  - [s1, k4, s2]
  - [s1, k5, s3]
  - [s1, k2, s0]
  - [s1, k8, s5]
  - [s2, k5, s3]
  - [s2, k8, s5]
  - [s3, k6, s4]
  - [s3, k8, s5]
  - [s4, k7, s0]
  - [s4, k8, s5]
