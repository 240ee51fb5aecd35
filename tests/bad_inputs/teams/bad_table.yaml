keeper: {script: sway}
behavior: ../fsm/unknown_state.yaml
