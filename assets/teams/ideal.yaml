# As paper, with the ideal robot profile: a kick without execution error, no falls, exact
# foot placement (assets/profiles/ideal.yaml). Its keeper is paper's, so against paper
# only the kicker's body differs (measured: no better against the scripted dive; README).
name: ideal
behavior: ../behavior/paper.yaml
kicker: {params: ../behavior/params.yaml, profile: ideal}
keeper: {script: dive, reaction_delay_s: 0.20, reaction_jitter_s: 0.05, dive_speed_mps: 1.2}
