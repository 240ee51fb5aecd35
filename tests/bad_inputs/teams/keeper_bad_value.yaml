keeper: {script: dive, reaction_delay_s: -1}
