# Goals come in yellow or white.
scene: {goals: green}
