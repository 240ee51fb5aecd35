keeper: {policy: sway, script: dive}
