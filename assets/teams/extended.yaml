# As paper, with the extended automaton (recovery transitions the paper lacks: ball lost or
# far again while adjusting; assets/behavior/README.md).
name: extended
behavior: ../behavior/extended.yaml
kicker: {params: ../behavior/params.yaml, profile: kidsize}
keeper: {script: dive, reaction_delay_s: 0.20, reaction_jitter_s: 0.05, dive_speed_mps: 1.2}
